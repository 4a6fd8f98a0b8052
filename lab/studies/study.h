// Studies: one experiment run for every seed x combination of varied parameter values, on a
// pool of threads (each run single-threaded, so results do not depend on the thread count).
// Writes study.csv (a row per run, in run order), summary.json (statistics per condition) and
// every run's own folder under runs/. A shard I/N runs only the runs k with k mod N = I - 1 and
// records itself in shard.json; merge_results.h joins shard folders.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/progress.h"
#include "lab/runners/landscape_experiment.h"
#include "lab/runners/run_experiment.h"

namespace hexafly {

struct StudyFactor {
    std::string column;  ///< the name as given (study.csv column, condition key)
    /// The registered parameter it sets; empty for a ladder (study --ladder), whose every value
    /// is an object of {dotted name: value} (rung k: the base and the first k changes).
    std::string param;
    std::vector<nlohmann::json> values;
    std::vector<std::string> texts;  ///< the values as written (study.csv cells)
    bool isLadder() const { return param.empty(); }
    /// The parameters level l sets, by dotted name.
    std::map<std::string, nlohmann::json> valuesAt(std::size_t l) const;
};

/// Seeds as study --seeds writes them: "1-20", "3,5,9", "1-5,11" (at most 100000, each once,
/// each in [0, 999999999999]). Throws std::invalid_argument, its message starting with `what`.
std::vector<std::uint64_t> parseSeedList(const std::string& text, const std::string& what = "seeds");

/// A factor as study --vary NAME=V1,V2,... writes it: `param` a registered parameter (found by
/// its dotted name), `column` the name it is shown by, `valuesText` its values as the command
/// line writes them, separated by ',' (by ';' for lists, structured values and choices spelt
/// with a comma). Throws ParamError naming the parameter.
StudyFactor parseStudyFactor(const std::string& column, const std::string& param, const std::string& valuesText);

/// A ladder of changes, as study --ladder NAME=V ... gives them: a factor "rung" whose level 0
/// is the base ("0 base") and level k adds change k to level k - 1 ("k NAME=V"). Each change
/// is {dotted name, value, the text as written, the experiments whose runs it changes}.
struct LadderChange {
    std::string param;
    nlohmann::json value;
    std::string text;
    std::uint32_t kinds = kAllKinds;
};
StudyFactor ladderFactor(const std::vector<LadderChange>& changes);
/// The built-in ladder (--ladder paper-to-hexafly): every departure from the paper's model to
/// hexafly's, in order (lab/registry/models.h).
std::vector<LadderChange> paperToHexaflyChanges();

struct StudyDefinition {
    ExperimentKind kind = ExperimentKind::Learn;
    std::map<std::string, nlohmann::json> base;  ///< parameters shared by every run
    std::vector<std::uint64_t> seeds;
    std::vector<StudyFactor> factors;  ///< every combination of their values is a condition
    /// A finished study whose learned maps the runs act with (study --maps-from DIR): each run
    /// takes the map of that study's run of the same seed and the same values of the factors
    /// both vary (mapLearnedFor). Empty: each test learns its own map first.
    std::string mapsFrom;

    std::size_t conditionCount() const;
    std::size_t runCount() const { return conditionCount() * seeds.size(); }
    /// The values of condition c's factors (mixed radix, the last factor fastest).
    std::vector<std::size_t> levels(std::size_t c) const;
    /// The spec of run k (condition k / seeds, seed k % seeds). Throws ParamError.
    ExperimentSpec runSpec(std::size_t k) const;
    /// runs/<factor=value_...|base>/seed-<seed>
    std::filesystem::path runFolder(std::size_t k) const;
    /// Everything that defines the study (shards of one study have equal definitions).
    nlohmann::ordered_json toJson() const;
    static StudyDefinition fromJson(const nlohmann::json& j);
};

/// A study whose maps another study cannot take: the message names the folder or file.
struct StudyMapsError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

/// The map run k of def acts with, from def.mapsFrom (study_maps.cpp): an absolute path, or
/// nullopt when that run learned none (a controller without a map). Throws StudyMapsError
/// (not a study, no such run, not finished, varies another factor).
std::optional<std::string> mapLearnedFor(const StudyDefinition& def, std::size_t k);

/// One row of study.csv.
struct StudyRow {
    std::size_t run = 0;
    std::string status;                                      ///< ok, blew_up or failed
    std::vector<std::pair<std::string, std::string>> cells;  ///< metric name -> exact text ("" = NaN)
};

struct StudyResult {
    std::vector<StudyRow> rows;  ///< in run order (a shard: its own runs)
    double wallTimeS = 0;
};

/// A study folder that cannot be resumed: the message names the file and the problem.
struct StudyResumeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// What a study folder's study.json holds: the definition and the shard it runs.
struct StudyPlan {
    StudyDefinition definition;
    Shard shard;
};

/// study.json, written before any run (study_resume.cpp).
void writeStudyPlan(const StudyDefinition& def, const Shard& shard, const std::filesystem::path& dir);
/// Reads dir/study.json. Throws StudyResumeError.
StudyPlan readStudyPlan(const std::filesystem::path& dir);
/// Removes the temporary files a killed process left under dir (".NAME.tmp-PID").
void removeStaleTemporaries(const std::filesystem::path& dir);
/// row.json in a finished run's folder: its study.csv row, exact texts.
void writeStudyRow(const StudyRow& row, const std::filesystem::path& runDir);
/// The row of run k if its folder has one (the run finished). Throws StudyResumeError.
std::optional<StudyRow> readStudyRow(std::size_t k, const std::filesystem::path& runDir);

/// Called after each run in the run's own folder (e.g. to draw its figures); may be empty.
using RunHook = std::function<void(const ExperimentSpec&, const ExperimentRun&, const std::filesystem::path& dir)>;

/// A study stopped by its caller (runStudy's cancel): the runs under way stopped where they
/// were, as a kill stops them (their checkpoints kept); --resume DIR finishes the study.
struct StudyCancelled : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// resume: runs whose folder holds a row.json are not run again; their rows are read.
/// cancel (may be null): once it holds true, the runs under way stop at their next progress
/// report, no other run starts, and StudyCancelled is thrown.
StudyResult runStudy(const StudyDefinition& def, const std::filesystem::path& dir, int threads, const Shard& shard,
                     ProgressSink& progress, const RunHook& hook = {}, bool resume = false,
                     const std::atomic<bool>* cancel = nullptr);

/// study.csv, summary.json (and shard.json for a shard) from the rows, into dir.
void writeStudyFiles(const StudyDefinition& def, const std::vector<StudyRow>& rows, const std::filesystem::path& dir,
                     const Shard& shard, double wallTimeS);

/// The metric columns of the rows: every name, in order of first appearance in run order.
std::vector<std::string> metricColumns(const std::vector<StudyRow>& rows);

/// ladder.csv beside study.csv (a study whose only factor is a ladder): per rung its in-band
/// count (the runs' in_band metric) with a 95% Clopper-Pearson interval, and against the rung
/// below, paired by seed, the runs it brought into the band and lost, McNemar's exact p, and
/// the median falls. Nothing for other studies.
void writeLadderTable(const StudyDefinition& def, const std::vector<StudyRow>& rows, const std::filesystem::path& file);

}  // namespace hexafly
