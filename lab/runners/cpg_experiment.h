// The `cpg` experiment: the controller alone (no robot), from random initial states, for a
// given duration; records every command cell and joint command, and measures the legs' lags.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/cpg/controller_config.h"
#include "core/io/output_dir.h"

namespace hexafly {

/// Filled from an ExperimentSpec (lab/registry/experiment_spec.h holds the defaults).
struct CpgExperimentConfig {
    ControllerConfig controller;
    double durationS = 0;  ///< s of simulated time
    double dtS = 0;        ///< s, controller tick
    double sampleDtS = 0;  ///< s between CSV rows
    std::uint64_t seed = 0;
};

/// Called now and then with the fraction done and the simulated time (s).
using ProgressFn = std::function<void(double fraction, double simTimeS)>;

struct CpgExperimentResult {
    nlohmann::ordered_json results;  ///< the experiment's summary fields (the caller writes summary.json)
    double simTimeS = 0, wallTimeS = 0;
    std::string csvFile;
    double maxLagErrorDeg = 0;  ///< worst |measured - imposed| over the legs (circular)
    bool lagsMeasured = false;
};

/// Runs the experiment, writing cpg.csv into out (atomically).
/// Throws std::invalid_argument / std::runtime_error with a clear message on bad input.
CpgExperimentResult runCpgExperiment(const CpgExperimentConfig& cfg, OutputDir& out, const ProgressFn& progress = {});

}  // namespace hexafly
