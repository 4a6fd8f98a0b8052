// The one blow-up policy of long runs (walk, learn, track, generalize): after a blow-up the
// run first recovers (rolled back to its last checkpoint when it has one, otherwise the robot
// put back where it last stood healthy) and goes on, each recovery in its summary; only
// blow-ups that keep coming end the run (status "blew_up", lab/runners/run_summary.h).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "lab/runners/run_summary.h"

namespace hexafly {

struct SimulationBlowUp;
class Simulation;

/// A run gives up after this many blow-ups within kRecoveryWindowS of simulated time.
inline constexpr int kMaxRecoveriesInWindow = 3;
inline constexpr double kRecoveryWindowS = 10.0;

/// After a blow-up of sim: records it in run and recovers, or, when the recoveries keep
/// failing, marks the run blown up. True: the run goes on. Recovering is rollback() when given
/// and it can (it returns what it did, e.g. went back to the last checkpoint), otherwise
/// Simulation::recoverFromBlowUp (the robot rebuilt where it last stood healthy).
bool recoverRun(RunSummary& run, Simulation& sim, const SimulationBlowUp& e,
                const std::function<std::optional<std::string>()>& rollback = {});

/// One step of a long run under that policy. Skip: nothing new to record (rolled back to a
/// step already recorded, or a step that failed inside ODE never happened); Stop: the run has
/// blown up for good. `recorded` is the last step the caller recorded. An empty `rollback`
/// (a caller with no checkpoint, as the speed-control environment) rebuilds the robot.
enum class RunStep { Record, Skip, Stop };
RunStep stepRecovering(RunSummary& run, Simulation& sim, std::int64_t& recorded,
                       const std::function<std::optional<std::string>(const SimulationBlowUp&)>& rollback);

}  // namespace hexafly
