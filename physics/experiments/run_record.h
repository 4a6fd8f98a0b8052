// What every run of every experiment reports, and the one summary writer. A summary.json has
// a common block (experiment, seed, status, blow-up, timing, settings: every registered
// parameter's value) followed by the experiment's own results. The one blow-up policy: a run
// whose simulation blows up stops there, writes everything it has with status "blew_up", the
// step, time and message, and the program exits with status 3. Long runs (walk, learn,
// track, generalize) first try recover(): the robot is put back where it last stood healthy
// and the run goes on, each recovery recorded; only blow-ups that keep coming end the run.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "experiments/experiment_spec.h"
#include "io/output_dir.h"

namespace hexafly {

struct SimulationBlowUp;
class Simulation;

/// A blow-up a long run recovered from.
struct Recovery {
    std::int64_t step = 0;
    double timeS = 0;
    std::string reason;
    std::string action;  ///< what was done: rolled back to a checkpoint, or the robot rebuilt
};

/// Recoveries as summary.json and checkpoints hold them, and back (CheckpointError when malformed).
nlohmann::ordered_json recoveriesJson(const std::vector<Recovery>& list);
std::vector<Recovery> recoveriesFromJson(const nlohmann::json& j);

struct RunRecord {
    /// A run gives up after this many blow-ups within kRecoveryWindowS of simulated time.
    static constexpr int kMaxRecoveriesInWindow = 3;
    static constexpr double kRecoveryWindowS = 10.0;

    bool blewUp = false;
    std::int64_t blowUpStep = 0;
    double blowUpTimeS = 0;
    std::string message;  ///< what stopped the run early
    double simTimeS = 0;  ///< simulated seconds run
    double wallTimeS = 0;
    nlohmann::ordered_json results = nlohmann::ordered_json::object();  ///< the experiment's own fields
    /// Scalar results in a fixed order: the columns of study.csv (NaN: not measured).
    std::vector<std::pair<std::string, double>> metrics;
    std::string summaryFile;

    std::vector<Recovery> recoveries;

    void markBlowUp(const SimulationBlowUp& e, double timeS);
    /// After a blow-up of sim: records it and recovers, or, when the recoveries keep failing,
    /// marks the run blown up. True: the run goes on. Recovering is rollback() when given and
    /// it can (it returns what it did, e.g. went back to the last checkpoint), otherwise
    /// Simulation::recoverFromBlowUp (the robot rebuilt where it last stood healthy).
    bool recover(Simulation& sim, const SimulationBlowUp& e,
                 const std::function<std::optional<std::string>()>& rollback = {});
    /// One step of a long run under that policy. Skip: nothing new to record (rolled back to a
    /// step already recorded, or a step that failed inside ODE never happened); Stop: the run
    /// has blown up for good. `recorded` is the last step the caller recorded.
    enum class Step { Record, Skip, Stop };
    Step step(Simulation& sim, std::int64_t& recorded,
              const std::function<std::optional<std::string>(const SimulationBlowUp&)>& rollback);
    void metric(const std::string& name, double v) { metrics.emplace_back(name, v); }
    /// A metric by name (NaN when absent).
    double value(const std::string& name) const;
    const char* status() const { return blewUp ? "blew_up" : "ok"; }
};

/// Writes out/summary.json atomically: the common block, then record.results. Sets record.summaryFile.
void writeSummary(const ExperimentSpec& spec, RunRecord& record, OutputDir& out);

/// Wall-clock seconds since a steady_clock start (for RunRecord::wallTimeS).
double secondsSince(std::int64_t steadyStartNs);
std::int64_t steadyNowNs();

}  // namespace hexafly
