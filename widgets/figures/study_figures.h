// Figures of a study folder, drawn from its files (so a merged study draws the same): per
// condition every seed's learning curve with the median and interquartile band over time, and
// a box plot per scalar across conditions. Needs a QApplication.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "lab/studies/study.h"

namespace hexafly {

/// Writes figures/ in dir; returns the files written.
std::vector<std::string> writeStudyFigures(const StudyDefinition& def, const std::filesystem::path& dir);

}  // namespace hexafly
