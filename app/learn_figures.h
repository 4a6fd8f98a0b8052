// Figures of the learn/track experiments in the style of the paper's Figs. 5.4-5.8, drawn by
// the Qwt plot classes the workbench uses and written with QwtPlotRenderer (no display).
#pragma once

#include <string>
#include <vector>

#include "experiments/learning_experiments.h"

namespace hexafly {

/// Writes <name>_*.png into dir; returns the files written. Needs a QApplication.
std::vector<std::string> writeLearnFigures(const LearnResult& r, const LearnExperimentConfig& cfg, const std::string& dir);

}  // namespace hexafly
