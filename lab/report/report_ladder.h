// The paper report's sections on the departures: the ladder from `paper` to `hexafly` (its
// two studies run with --ladder; otherwise the changes are listed with their kind and what
// each answers), and the choices every model makes where the paper is silent.
#pragma once

#include <filesystem>
#include <sstream>

#include "lab/report/report_experiments.h"

namespace hexafly {

/// Runs the ladders into root/study_ladder_{learn,track} when opt.ladder; writes the section.
/// Returns the number of runs that blew up.
int ladderSection(std::ostringstream& html, const PaperReportOptions& opt, const std::filesystem::path& root,
                  ProgressSink& progress);

/// The models' choices where the paper is silent (models.h), as a table.
void silentSection(std::ostringstream& html);

}  // namespace hexafly
