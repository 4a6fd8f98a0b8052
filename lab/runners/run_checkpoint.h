// What lets one long run survive a kill: its plan (run.json: the experiment and every
// setting, written before it starts) and its checkpoint (checkpoint_<experiment>.bin: the
// whole state every few simulated seconds, written atomically). `--resume DIR` reads the
// plan and continues from the checkpoint; by determinism the run ends with the files of a
// run that was never interrupted. Formats: docs/FORMATS.md.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/state_archive.h"
#include "lab/registry/experiment_spec.h"

namespace hexafly {

/// A run folder's plan is missing or unusable (exit status 2: nothing was run).
struct RunResumeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Checkpoint {
    nlohmann::json header;  ///< experiment, seed, settings, step, time_s, recoveries, layout
    std::string state;      ///< the saved state (io/state_archive.h)
};

std::filesystem::path checkpointPath(const std::filesystem::path& dir, ExperimentKind kind);
/// A signature of this build's state layout: a checkpoint of another build is refused.
std::string stateLayoutSignature();
/// Writes the checkpoint atomically (a kill leaves the previous one).
void writeCheckpoint(const std::filesystem::path& file, const nlohmann::ordered_json& header, const std::string& state);
/// Reads and checks a checkpoint (format, checksum, layout). Throws CheckpointError naming the file.
Checkpoint readCheckpoint(const std::filesystem::path& file);

/// dir/run.json: {"format": "hexafly-run", "version": 1, "experiment", "settings"}.
void writeRunPlan(const ExperimentSpec& spec, const std::filesystem::path& dir);
bool hasRunPlan(const std::filesystem::path& dir);
/// The spec a run.json describes. Throws RunResumeError naming the file.
ExperimentSpec readRunPlan(const std::filesystem::path& dir);

}  // namespace hexafly
