// The search-space map of Fig. 5.10: the robot's speed over a grid of (phi2, phi3), each
// point measured by the learning protocol (phases imposed, settle one cycle, measure two) on
// a fresh simulation. Points are independent and run in parallel threads; the result does not
// depend on the thread count (each point has its own simulation and seed). A shard I/N
// measures only the points k with k mod N = I - 1 (merge_results.h joins shards).
#pragma once

#include <vector>

#include "lab/runners/run_summary.h"
#include "lab/runners/walking_experiments.h"

namespace hexafly {

/// The I-th of N disjoint slices of a set of runs or points (1 <= index <= count).
struct Shard {
    int index = 1, count = 1;
    bool whole() const { return count == 1; }
    bool owns(std::size_t k) const { return int(k % std::size_t(count)) == index - 1; }
};

struct LandscapePoint {
    double phi2 = 0, phi3 = 0;  ///< deg
    double speedBlS = 0;
    bool upright = true;  ///< stayed upright during settle + measure
    bool blewUp = false;  ///< the point's simulation blew up (speed NaN, counted as fallen)
};

struct LandscapeResult {
    RunSummary run;
    int n = 0;                           ///< points per axis
    std::vector<LandscapePoint> points;  ///< phi2-major order; a shard holds only its own
};

/// resume: the points a killed run measured (kept, one line each, in the hidden part file
/// .landscape_points.csv.part as they finish) are taken from there and only the rest run.
LandscapeResult runLandscapeExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress = {},
                                       int threads = 1, const Shard& shard = {}, bool resume = false);

/// One point (exposed for tests): speed over two cycles after one settling cycle.
LandscapePoint measureLandscapePoint(const SimulationConfig& sim, const PhasePair& p, std::uint64_t seed);

/// landscape.csv's header and rows (points in the given order).
void writeLandscapeCsv(const std::vector<LandscapePoint>& points, const std::filesystem::path& file);
/// Fills run.results and run.metrics from the points (speed range over upright points, falls).
void summariseLandscape(LandscapeResult& r, double stepDeg);
/// shard.json of a landscape shard (what merge checks before joining shards).
void writeLandscapeShardFile(const ExperimentSpec& spec, const Shard& shard, const std::filesystem::path& dir);

}  // namespace hexafly
