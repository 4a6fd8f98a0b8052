// Command-line interface of the hexafly program: parsing into plain option structs, with
// every error reported as a message that names the offending option or value.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/cpg_experiment.h"

namespace hexafly::cli {

/// A usage error: bad option or value. main() prints it and exits with status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

enum class Mode { Help, Version, Gui, Headless };

struct Invocation {
    Mode mode = Mode::Gui;
    std::string experiment;                 ///< headless experiment name
    std::optional<std::string> outDir;      ///< --out
    bool quiet = false;                     ///< --quiet: no progress lines
    CpgExperimentConfig cpg;                ///< options of the cpg experiment
};

/// Parses argv (without argv[0]). Throws UsageError.
Invocation parse(const std::vector<std::string>& args);

/// The text printed by --help.
std::string helpText();

/// Parses "PHI2,PHI3" (degrees, each in [0, 360)). Throws UsageError.
PhasePair parsePhases(const std::string& text);

}  // namespace hexafly::cli
