// What every run of every experiment reports, and the one summary writer. A summary.json has
// a common block (experiment, seed, status, blow-up, timing, settings: every registered
// parameter's value) followed by the experiment's own results. A run whose simulation blows
// up stops there, writes everything it has with status "blew_up", the step, time and message,
// and the program exits with status 3; long runs first recover (blow_up_recovery.h).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/output_dir.h"
#include "lab/registry/experiment_spec.h"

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

struct RunSummary {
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
    /// Where the wall time went, seconds by part (collision, world_step, ...), in the order
    /// summary.json's timing block lists them per simulated second; empty: not measured.
    std::vector<std::pair<std::string, double>> costSeconds;
    double costSimS = 0;  ///< the simulated seconds they cover (a resumed run: this process's)
    /// ODE world steps over them, and those solved again bounded (physics.torque_limit_rows).
    std::int64_t worldSteps = 0, worldStepsSolvedAgain = 0;

    void markBlowUp(const SimulationBlowUp& e, double timeS);
    void metric(const std::string& name, double v) { metrics.emplace_back(name, v); }
    /// A metric by name (NaN when absent).
    double value(const std::string& name) const;
    const char* status() const { return blewUp ? "blew_up" : "ok"; }
};

struct StepProfile;
/// RunSummary::costSeconds of a run: the simulation's parts (sensors, controller, collision,
/// world_step, bookkeeping), then the run's own (`more`, e.g. the learning session, the log),
/// then "other": the rest of wallS.
std::vector<std::pair<std::string, double>> runCosts(const StepProfile& physics,
                                                     std::vector<std::pair<std::string, double>> more, double wallS);
/// Sets r's costSeconds (runCosts), costSimS and world step counts from the simulation's profile.
void setRunCosts(RunSummary& r, const StepProfile& physics, std::vector<std::pair<std::string, double>> more,
                 double dt);

/// Writes out/summary.json atomically: the common block, then record.results. Sets record.summaryFile.
void writeSummary(const ExperimentSpec& spec, RunSummary& record, OutputDir& out);

/// Wall-clock seconds since a steady_clock start (for RunSummary::wallTimeS).
double secondsSince(std::int64_t steadyStartNs);
std::int64_t steadyNowNs();

}  // namespace hexafly
