// A landscape measured with several seeds (`study landscape --seeds A-B`): every grid point's
// speed over the seeds (mean, standard deviation, how many seeds stayed upright), and what
// the gaits issue asks of a landscape to learn on: falls anywhere and near the Table 5.1
// gaits, and the speed range of the points that stay upright in every seed.
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/studies/study.h"

namespace hexafly {

struct LandscapeSeedPoint {
    double phi2 = 0, phi3 = 0;  ///< deg
    int seeds = 0;              ///< seeds that measured the point
    int uprightSeeds = 0;       ///< of those, how many stayed upright
    double meanSpeedBlS = 0;    ///< over the upright seeds (NaN if none)
    double sdSpeedBlS = 0;      ///< sample standard deviation over the upright seeds (NaN if < 2)
};

struct LandscapeSeedTable {
    int n = 0;  ///< points per axis
    double stepDeg = 0;
    std::vector<LandscapeSeedPoint> points;  ///< phi2-major, as landscape.csv
};

/// "Near a gait": both phases within this many degrees of the gait's, on the torus.
constexpr double kNearGaitDeg = 30.0;

/// Combines condition c's per-seed landscape.csv files under a study folder. Throws
/// std::runtime_error naming the file when one is missing or does not match the grid.
LandscapeSeedTable combineLandscapeSeeds(const StudyDefinition& def, std::size_t c, const std::filesystem::path& dir);

/// The table as CSV: phi2, phi3, seeds, upright_seeds, speed_mean_bl_s, speed_sd_bl_s.
void writeLandscapeSeedCsv(const LandscapeSeedTable& t, const std::filesystem::path& file);

/// Falls (points not upright in every seed), falls near G1/G2/G3, the upright points' mean
/// speed range, and the per-point standard deviation's median and maximum.
nlohmann::ordered_json landscapeSeedSummary(const LandscapeSeedTable& t);

}  // namespace hexafly
