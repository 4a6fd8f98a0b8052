// The map a test learns first (track, generalize or a frozen learn without a map file): one
// learning as the paper has it, or [hexafly's, docs/MODEL.md §2] rounds of
// learning, each continuing the last one's map, until the frozen map holds a held-out
// validation profile.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lab/progress.h"
#include "lab/registry/experiment_spec.h"
#include "lab/runners/learning_experiments.h"

namespace hexafly {

/// The learn spec a frozen run without a map learns its map with (its first round).
ExperimentSpec preLearningSpec(const ExperimentSpec& frozen);

/// Whether the learn run `learn` learns the map `test` would learn first: the same settings as
/// its first round's (but for the recording's rate and a frozen map's gain, which no
/// learning uses). Then a study of such tests may
/// take that learning's maps (study --maps-from) and act exactly as if it had learned them.
bool learnsTheMapOf(const ExperimentSpec& learn, const ExperimentSpec& test);

/// Whether spec's run learns its map first: a test (track, generalize, frozen or still
/// learning) or a frozen learn, without a map file.
bool learnsMapFirst(const ExperimentSpec& spec);

/// Round `round` (>= 2) of the learning: round 1's spec, starting from `mapFile` (the last
/// round's map), with a seed of its own derived from the test's.
ExperimentSpec preLearningRoundSpec(const ExperimentSpec& frozen, int round, const std::string& mapFile);

/// The check after round `round`: `mapFile` frozen on the validation profile
/// (learning.validation_speeds_bl_s, learning.validation_segment_s each), with a seed of its
/// own derived from the test's, the test's robot, reflex and box.
ExperimentSpec validationSpec(const ExperimentSpec& frozen, int round, const std::string& mapFile);

/// A check passes when the mean speed over every segment's last third is within
/// kValidationBandBlS of its target (the tracking test's criterion, docs/MODEL.md §2).
inline constexpr double kValidationBandBlS = 0.05;
bool holdsEverySegment(const std::vector<SegmentResult>& segments);

struct PreLearning {
    std::string mapFile;  ///< the map the test acts with
    /// The last round's learning and spec (none when a resumed run found it finished).
    std::optional<LearnResult> last;
    std::optional<ExperimentSpec> lastSpec;
    std::filesystem::path lastDir;     ///< the folder of the last round
    int rounds = 0;                    ///< rounds learned
    std::vector<bool> checks;          ///< each round's check, in order (none with one round)
    std::optional<RunSummary> blewUp;  ///< a round or a check that blew up: the test does not run
};

/// Learns frozen's map into out (round k >= 2 into out/prelearn-k, its check into
/// out/validation-k). With resume, rounds already finished are taken from their folders.
/// record false: the rounds keep no recording (what they learn does not change).
PreLearning learnMapFirst(const ExperimentSpec& frozen, OutputDir& out, ProgressSink& progress, bool resume,
                          bool record = true);

/// A round or check that blew up (pre.blewUp), as the test's own record: that run's status,
/// message and results, and `blew_up_in`, the folder it ran in relative to the test's
/// ("." for round 1, "prelearn-k", "validation-k"); the test's summary.json says it.
RunSummary blownUpPreLearning(const PreLearning& pre, const std::filesystem::path& testDir);

/// The rounds' record for the test's summary: prelearn_rounds and, with checks,
/// prelearn_validated (whether the map the test acts with passed its check).
/// testDir: the test's folder (prelearn_map is relative to it).
void notePreLearning(const PreLearning& pre, RunSummary& testRecord, const std::filesystem::path& testDir);

}  // namespace hexafly
