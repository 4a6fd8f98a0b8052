// Fig. 5.2 of the paper, measured from the walking robot: the front leg's joint angles over
// two stepping cycles with their ranges, and the hind leg's foot loop in the body frame (x
// forward against z up) with its anterior and posterior extreme positions (AEP, PEP) at
// touch-down and lift-off. Drawn from a gaits.csv (the G1 rows). Needs a QApplication.
#pragma once

#include <filesystem>
#include <string>

#include "lab/report/report_figures.h"

namespace hexafly {

/// Writes fig_5_2_front_joints.png and fig_5_2_hind_loop.png into dir from gaitsCsv's G1 rows.
/// Throws std::runtime_error naming the file when it lacks the columns.
Fig52Numbers writeFig52(const std::filesystem::path& gaitsCsv, const std::filesystem::path& dir);

}  // namespace hexafly
