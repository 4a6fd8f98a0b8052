// The paper report's landscape section: the shape of the speed landscape (its top against G3,
// the share of points faster than G3, a roughness) beside what the paper's figures imply.
#pragma once

#include <cmath>
#include <filesystem>
#include <sstream>

#include "lab/report/report_experiments.h"
#include "lab/runners/landscape_experiment.h"

namespace hexafly {

struct LandscapeShape {
    int points = 0, fallen = 0;
    double g3BlS = std::nan("");  ///< the speed at G3 (180, 0)
    double maxBlS = 0;
    double aboveG3Share = std::nan("");  ///< of the upright points
    /// The RMS of each point's departure from its four neighbours' mean, over the landscape's
    /// SD (0 for a plane, about 1.1 for independent noise); points with a fallen neighbour skipped.
    double roughness = std::nan("");
};

/// Over the upright points of r's grid (stepDeg apart, wrapping round the torus).
LandscapeShape landscapeShape(const LandscapeResult& r, double stepDeg);

/// Draws dir/landscape.png with figures (none: no figure) (with trajectory's phases over it, if given) and writes the
/// section.
void landscapeSection(std::ostringstream& html, const LandscapeResult& r, const ExperimentSpec& spec,
                      const std::filesystem::path& dir, const ReportRun* trajectory, ReportFigures* figures);

}  // namespace hexafly
