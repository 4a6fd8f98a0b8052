// Figures of the learn/track experiments in the style of the paper's Figs. 5.4-5.8, drawn by
// the Qwt plot classes the workbench uses and written with QwtPlotRenderer (no display).
#pragma once

#include <string>
#include <vector>

#include <QString>

#include "lab/runners/landscape_experiment.h"
#include "lab/runners/learning_experiments.h"

namespace hexafly {

/// Writes <name>_*.png into dir; returns the files written. Needs a QApplication.
std::vector<std::string> writeLearnFigures(const LearnResult& r, const ExperimentSpec& cfg, const std::string& dir);

/// Writes the speed landscape (Fig. 5.10) as a colour map to file: fallen points grey, the gait
/// presets marked and, when given (equal sizes), a phase trajectory overlaid with the phase
/// box it was confined to (if enabled). Needs a QApplication.
void writeLandscapeFigure(const LandscapeResult& r, double stepDeg, const QString& title, const std::string& file,
                          const std::vector<double>& trajectoryPhi2 = {},
                          const std::vector<double>& trajectoryPhi3 = {}, const PhaseBox& box = {});

}  // namespace hexafly
