// One function runs any experiment spec (whatever started it: the command line, a scenario
// file, a study, the paper report). It writes the run's files and summary.json into `out`
// and returns the common summary with the experiment's detailed result for figures.
#pragma once

#include <filesystem>
#include <optional>

#include "lab/progress.h"
#include "lab/runners/cpg_experiment.h"
#include "lab/runners/landscape_experiment.h"
#include "lab/runners/learning_experiments.h"
#include "lab/runners/prelearning.h"
#include "lab/runners/walking_experiments.h"

namespace hexafly {

struct RunOptions {
    int threads = 1;  ///< landscape's worker threads (results do not depend on it)
    Shard shard;      ///< landscape: the slice of the grid to measure
    /// Continue the run whose folder `out` is from its checkpoints (learn, track, generalize:
    /// checkpoint_<experiment>.bin; landscape: the points measured so far). Otherwise the run
    /// starts afresh and writes its plan, run.json, which it removes once it has finished.
    bool resume = false;
};

/// The experiments a killed run of can be resumed (--resume DIR).
bool isResumableKind(ExperimentKind k);

struct ExperimentRun {
    RunSummary summary;  ///< the main run's (for track/generalize without a map: not the pre-learning's)
    std::optional<CpgExperimentResult> cpg;
    std::optional<GaitsResult> gaits;
    std::optional<WalkResult> walk;
    std::optional<LearnResult> learn;
    std::optional<LearnResult> preLearn;  ///< the map learned first when a frozen run had none
    std::optional<ExperimentSpec> preLearnSpec;
    std::optional<std::filesystem::path> preLearnDir;  ///< its folder (out, or out/prelearn-k)
    /// With learning.prelearn_rounds > 1: the rounds learned, and whether the map passed its check.
    std::optional<int> preLearnRounds;
    std::optional<bool> preLearnValidated;
    std::optional<LandscapeResult> landscape;
};

/// Runs spec into out. A test (track, generalize) without spec.mapFile first learns a map
/// with learn's defaults (same seed, robot, gate and box) into the same folder.
/// Throws on bad input (ParamError, RobotFileError, ...); a blow-up is in the summary, not a throw.
ExperimentRun runExperiment(const ExperimentSpec& spec, OutputDir& out, ProgressSink& progress,
                            const RunOptions& opt = {});

}  // namespace hexafly
