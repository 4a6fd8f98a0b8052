// Command-line interface of the hexafly program. The experiment parameters' options are
// generated from the parameter registry (lab/registry/registry.h): every
// registered parameter is `--set NAME=VALUE`, and those with a short name also `--NAME VALUE`.
// Every error is a UsageError whose message names the option or value.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/registry/experiment_spec.h"
#include "lab/runners/landscape_experiment.h"
#include "app/cli_parsers.h"
#include "lab/studies/study.h"

namespace hexafly::cli {

/// Models: `hexafly --headless models` lists the named models and their values.
enum class Mode { Help, Version, Gui, Headless, Models };
/// What a headless run does: one experiment (from its name or a scenario file), the paper
/// report, a study over seeds and parameters, a merge of shard folders, or the resumption of
/// a study that was stopped (--resume DIR: outDir is DIR).
enum class Command { Experiment, Paper, Study, Merge, Resume, Bench };

struct Invocation {
    Mode mode = Mode::Gui;
    Command command = Command::Experiment;
    ExperimentKind kind = ExperimentKind::Walk;
    std::string label;                             ///< output folder label: experiment or scenario name
    std::optional<std::string> scenarioFile;       ///< the experiment came from FILE.json
    std::map<std::string, nlohmann::json> values;  ///< every parameter given (scenario, then options)
    ExperimentSpec spec;                           ///< forKind(kind) with `values` applied
    std::optional<std::string> outDir;             ///< --out
    bool quiet = false;                            ///< --quiet
    bool overwrite = false;                        ///< --overwrite: replace the results --out holds
    std::optional<int> threads;                    ///< --threads
    Shard shard;                                   ///< --shard I/N
    std::vector<std::uint64_t> seeds;              ///< study: --seeds A-B[,C...]
    std::vector<Vary> vary;                        ///< study: --vary
    std::vector<LadderChange> ladder;              ///< study: --ladder NAME=V ..., in order
    std::optional<std::string> mapsFrom;           ///< study: --maps-from DIR (the maps a finished study learned)
    std::vector<std::string> reportModels;         ///< paper: --model A,B,... (empty: every model)
    bool reportLadder = false;                     ///< paper: --ladder (the ladder from paper to hexafly)
    std::vector<std::string> mergeInputs;          ///< merge: the shard folders
    std::optional<std::string> openPath;           ///< workbench: `hexafly FILE` (recording, result folder, scenario)
    std::vector<std::string> comparePaths;         ///< workbench: `hexafly FILE OTHER...`, compared with FILE
    std::optional<double> atS;                     ///< workbench: --at T, the replay's start time
};

/// Parses argv (without argv[0]). Throws UsageError (also for scenario files that fail).
Invocation parse(const std::vector<std::string>& args);

/// The text printed by --help, generated from the registry and the models.
std::string helpText();
/// Every named model with its values and the choices it makes where the paper is silent.
std::string modelsText();

/// Parses "A-B" or "A,B,C" or "A-B,C" (integers >= 0). Throws UsageError.
std::vector<std::uint64_t> parseSeeds(const std::string& text);
/// Parses "I/N" with 1 <= I <= N <= 10000. Throws UsageError.
Shard parseShard(const std::string& text);

}  // namespace hexafly::cli
