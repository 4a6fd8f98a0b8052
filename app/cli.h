// Command-line interface of the hexafly program: parsing into plain option values, checks of
// which options each experiment takes, and every error reported as a message that names the
// offending option or value.
#pragma once

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "cnn/cell.h"
#include "cpg/gait.h"
#include "learning/motor_map.h"
#include "learning/phase_box.h"

namespace hexafly {
struct CpgExperimentConfig;
struct GaitsExperimentConfig;
struct WalkExperimentConfig;
struct LearnExperimentConfig;
struct LandscapeConfig;
}  // namespace hexafly

namespace hexafly::cli {

/// A usage error: bad option or value. main() prints it and exits with status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

enum class Mode { Help, Version, Gui, Headless };

/// The experiments the program knows, in --help order.
const std::vector<std::string>& experimentNames();

struct Invocation {
    Mode mode = Mode::Gui;
    std::string experiment;                 ///< headless experiment name
    std::set<std::string> given;            ///< options present on the command line
    std::optional<std::string> outDir;      ///< --out
    bool quiet = false;                     ///< --quiet
    std::uint64_t seed = 1;                 ///< --seed
    std::optional<double> durationS;        ///< --duration
    std::optional<int> cycles;              ///< --cycles
    std::optional<Gait> gait;               ///< --gait
    std::optional<PhasePair> phases;        ///< --phases (overrides --gait)
    std::optional<double> k, periodS, dtS, sampleS;
    int phaseSign = -1;                     ///< --phase-sign
    CellOutput output = CellOutput::Tanh;   ///< --output
    std::optional<std::string> robotFile;   ///< --robot
    std::optional<double> arenaSize;        ///< --arena (walls on)
    std::optional<double> targetBlS;        ///< --target
    std::optional<std::vector<double>> profileBlS;  ///< --profile V1,V2,...
    std::optional<std::string> mapFile;     ///< --map
    bool noAvoidance = false;               ///< --no-avoidance
    bool strictImprovement = MotorMapParams{}.strictImprovement;  ///< --gate strict|paper
    std::optional<double> exploreSigmaDeg;  ///< --explore
    std::optional<PhaseBox> phaseBox;       ///< --phase-box
    std::optional<double> stepDeg;          ///< --step (landscape)
    std::optional<int> threads;             ///< --threads (landscape)
    std::optional<std::string> scenarioFile;  ///< --headless FILE.json
};

/// Parses argv (without argv[0]). Throws UsageError.
Invocation parse(const std::vector<std::string>& args);

/// The text printed by --help.
std::string helpText();

/// Parses "PHI2,PHI3" (degrees, each in [0, 360)). Throws UsageError.
PhasePair parsePhases(const std::string& text);

/// Experiment configurations from an invocation (defaults where an option is absent).
CpgExperimentConfig cpgConfig(const Invocation& inv);
GaitsExperimentConfig gaitsConfig(const Invocation& inv);
WalkExperimentConfig walkConfig(const Invocation& inv);
/// learn: the map learns; track: a frozen map (from --map, or the caller learns one first).
LearnExperimentConfig learnConfig(const Invocation& inv);
LandscapeConfig landscapeConfig(const Invocation& inv);

}  // namespace hexafly::cli
