// The search-space map of Fig. 5.10: the robot's speed over a grid of (phi2, phi3), each
// point measured by the learning protocol (phases imposed, settle one cycle, measure two) on
// a fresh simulation. Points are independent and run in parallel threads; the result does not
// depend on the thread count (each point has its own simulation and seed).
#pragma once

#include <vector>

#include "experiments/walking_experiments.h"

namespace hexafly {

struct LandscapeConfig {
    SimulationConfig sim = defaultSimulationConfig();
    double stepDeg = 15.0;      ///< grid spacing, divides 360
    int threads = 1;
    std::uint64_t seed = 1;
};

struct LandscapePoint {
    double phi2 = 0, phi3 = 0;  ///< deg
    double speedBlS = 0;
    bool upright = true;        ///< stayed upright during settle + measure
};

struct LandscapeResult {
    int n = 0;                  ///< points per axis
    std::vector<LandscapePoint> points;  ///< phi2-major order
    double wallS = 0;
    std::string summaryFile;
};

LandscapeResult runLandscapeExperiment(const LandscapeConfig& cfg, OutputDir& out, const ProgressFn& progress = {});

/// One point (exposed for tests): speed over two cycles after one settling cycle.
LandscapePoint measureLandscapePoint(const SimulationConfig& sim, const PhasePair& p, std::uint64_t seed);

}  // namespace hexafly
