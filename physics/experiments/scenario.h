// Scenario files: an experiment described in JSON (robot, arena and obstacles, controller,
// start gait or phases, reference-speed profile, learning schedule, duration, seed), run by
// `hexafly --headless FILE.json` and opened by the workbench. Format: docs/FORMATS.md.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "experiments/learning_experiments.h"
#include "experiments/walking_experiments.h"

namespace hexafly {

/// A bad scenario file: the message names the file and the field.
struct ScenarioError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Scenario {
    std::string file;
    std::string name;
    std::string experiment;        ///< walk, gaits, learn, track, generalize
    SimulationConfig sim;
    std::optional<Gait> gait;
    std::uint64_t seed = 1;
    double durationS = 0;          ///< 0: the experiment's default
    int cycles = 8;                ///< gaits
    ReferenceProfile profile = ReferenceProfile::constant(0.57);
    bool frozen = false;
    std::optional<std::string> mapFile;
    bool strict = MotorMapParams{}.strictImprovement;  ///< learning.strict
    bool avoidance = true;
    PhaseBox phaseBox = LearnExperimentConfig::defaultPhaseBox();  ///< learning.phase_box
};

/// Reads and checks a scenario. Relative paths (robot, map) are resolved against the
/// scenario's folder, then against the resources folder.
Scenario loadScenario(const std::string& file);

/// The learn/track configuration of a scenario.
LearnExperimentConfig learnConfigOf(const Scenario& s);

}  // namespace hexafly
