// The `cpg` experiment: the controller alone (no robot), from random initial states, for a
// given duration; records every command cell and joint command, and measures the legs' lags.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "cpg/controller_config.h"
#include "io/output_dir.h"

namespace hexafly {

struct CpgExperimentConfig {
    ControllerConfig controller;
    std::optional<Gait> gait;   ///< the preset the phases came from, if any (reporting only)
    double durationS = 30.0;    ///< s of simulated time
    double dtS = 0.001;         ///< s, controller tick (the physics step of later experiments)
    double sampleDtS = 0.01;    ///< s between CSV rows
    std::uint64_t seed = 1;
};

/// Called now and then with the fraction done and the simulated time (s).
using ProgressFn = std::function<void(double fraction, double simTimeS)>;

struct CpgExperimentResult {
    std::string summaryFile;
    std::string csvFile;
    double maxLagErrorDeg = 0;  ///< worst |measured - imposed| over the legs (circular)
    bool lagsMeasured = false;
};

/// Runs the experiment, writing summary.json and cpg.csv into out (atomically).
/// Throws std::invalid_argument / std::runtime_error with a clear message on bad input.
CpgExperimentResult runCpgExperiment(const CpgExperimentConfig& cfg, OutputDir& out,
                                     const ProgressFn& progress = {});

}  // namespace hexafly
