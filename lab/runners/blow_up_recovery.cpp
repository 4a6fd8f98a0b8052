#include "lab/runners/blow_up_recovery.h"

#include "physics/simulation.h"

namespace hexafly {

bool recoverRun(RunSummary& run, Simulation& sim, const SimulationBlowUp& e,
                const std::function<std::optional<std::string>()>& rollback) {
    const double t = sim.time();
    int recent = 0;
    for (const Recovery& r : run.recoveries)
        recent += t - r.timeS <= kRecoveryWindowS ? 1 : 0;
    if (recent >= kMaxRecoveriesInWindow) {
        run.markBlowUp(e, t);
        run.message += " (" + std::to_string(recent) + " recoveries in the last " +
                       std::to_string(int(kRecoveryWindowS)) + " s failed)";
        return false;
    }
    const Recovery r{e.step, t, e.what(), ""};
    if (auto done = rollback ? rollback() : std::nullopt) {
        run.recoveries.push_back(r);
        run.recoveries.back().action = *done;
        return true;
    }
    sim.recoverFromBlowUp();
    run.recoveries.push_back(r);
    run.recoveries.back().action = "robot rebuilt at rest where it last stood healthy";
    return true;
}

RunStep stepRecovering(RunSummary& run, Simulation& sim, std::int64_t& recorded,
                       const std::function<std::optional<std::string>(const SimulationBlowUp&)>& rollback) {
    try {
        sim.step();
    } catch (const SimulationBlowUp& e) {
        const std::int64_t before = sim.stepCount();
        std::function<std::optional<std::string>()> undo;  // none given: the robot is rebuilt
        if (rollback)
            undo = [&] { return rollback(e); };
        if (!recoverRun(run, sim, e, undo))
            return RunStep::Stop;
        if (sim.stepCount() < before) {  // rolled back to a step already recorded
            recorded = sim.stepCount();
            return RunStep::Skip;
        }
        if (sim.stepCount() == recorded)
            return RunStep::Skip;  // it failed inside ODE: that step never happened
    }
    return RunStep::Record;
}

}  // namespace hexafly
