#include "experiments/run_record.h"

#include <chrono>
#include <cmath>

#include "params/param.h"
#include "experiments/experiment_params.h"
#include "io/atomic_file.h"
#include "io/state_archive.h"
#include "simulation.h"

namespace hexafly {

void RunRecord::markBlowUp(const SimulationBlowUp& e, double timeS) {
    blewUp = true;
    blowUpStep = e.step;
    blowUpTimeS = timeS;
    message = e.what();
}

bool RunRecord::recover(Simulation& sim, const SimulationBlowUp& e,
                        const std::function<std::optional<std::string>()>& rollback) {
    const double t = sim.time();
    int recent = 0;
    for (const Recovery& r : recoveries)
        recent += t - r.timeS <= kRecoveryWindowS ? 1 : 0;
    if (recent >= kMaxRecoveriesInWindow) {
        markBlowUp(e, t);
        message += " (" + std::to_string(recent) + " recoveries in the last " + std::to_string(int(kRecoveryWindowS)) +
                   " s failed)";
        return false;
    }
    const Recovery r{e.step, t, e.what(), ""};
    if (auto done = rollback ? rollback() : std::nullopt) {
        recoveries.push_back(r);
        recoveries.back().action = *done;
        return true;
    }
    sim.recoverFromBlowUp();
    recoveries.push_back(r);
    recoveries.back().action = "robot rebuilt at rest where it last stood healthy";
    return true;
}

RunRecord::Step RunRecord::step(Simulation& sim, std::int64_t& recorded,
                                const std::function<std::optional<std::string>(const SimulationBlowUp&)>& rollback) {
    try {
        sim.step();
    } catch (const SimulationBlowUp& e) {
        const std::int64_t before = sim.stepCount();
        if (!recover(sim, e, [&] { return rollback(e); }))
            return Step::Stop;
        if (sim.stepCount() < before) {  // rolled back to a step already recorded
            recorded = sim.stepCount();
            return Step::Skip;
        }
        if (sim.stepCount() == recorded)
            return Step::Skip;  // it failed inside ODE: that step never happened
    }
    return Step::Record;
}

nlohmann::ordered_json recoveriesJson(const std::vector<Recovery>& list) {
    auto j = nlohmann::ordered_json::array();
    for (const Recovery& x : list)
        j.push_back({{"step", x.step}, {"time_s", x.timeS}, {"reason", x.reason}, {"action", x.action}});
    return j;
}

std::vector<Recovery> recoveriesFromJson(const nlohmann::json& j) {
    std::vector<Recovery> out;
    try {
        for (const auto& x : j)
            out.push_back({x.at("step").get<std::int64_t>(), x.at("time_s").get<double>(),
                           x.at("reason").get<std::string>(), x.at("action").get<std::string>()});
    } catch (const nlohmann::json::exception& e) {
        throw CheckpointError(std::string("malformed recoveries: ") + e.what());
    }
    return out;
}

double RunRecord::value(const std::string& name) const {
    for (const auto& [n, v] : metrics)
        if (n == name)
            return v;
    return std::nan("");
}

void writeSummary(const ExperimentSpec& spec, RunRecord& r, OutputDir& out) {
    nlohmann::ordered_json j;
    j["experiment"] = experimentName(spec.kind);
    j["seed"] = spec.seed;
    j["status"] = r.status();
    if (r.blewUp)
        j["blow_up"] = {{"step", r.blowUpStep}, {"time_s", r.blowUpTimeS}, {"message", r.message}};
    else
        j["blow_up"] = nullptr;
    j["recoveries"] = recoveriesJson(r.recoveries);
    j["timing"] = {{"sim_time_s", r.simTimeS},
                   {"wall_time_s", r.wallTimeS},
                   {"real_time_factor", r.wallTimeS > 0 ? nlohmann::ordered_json(r.simTimeS / r.wallTimeS) : nullptr}};
    j["settings"] = settingsOf(spec);
    for (auto it = r.results.begin(); it != r.results.end(); ++it)
        j[it.key()] = it.value();
    const auto path = out.file("summary.json");
    writeFileAtomically(path, jsonText(j, 2) + "\n");
    r.summaryFile = path.string();
}

std::int64_t steadyNowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

double secondsSince(std::int64_t startNs) {
    return double(steadyNowNs() - startNs) * 1e-9;
}

}  // namespace hexafly
