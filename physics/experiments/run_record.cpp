#include "experiments/run_record.h"

#include <chrono>
#include <cmath>

#include "params/param.h"
#include "experiments/experiment_params.h"
#include "io/atomic_file.h"
#include "simulation.h"

namespace hexafly {

void RunRecord::markBlowUp(const SimulationBlowUp& e, double timeS) {
    blewUp = true;
    blowUpStep = e.step;
    blowUpTimeS = timeS;
    message = e.what();
}

bool RunRecord::recover(Simulation& sim, const SimulationBlowUp& e) {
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
    recoveries.push_back({e.step, t, e.what()});
    sim.recoverFromBlowUp();
    return true;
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
    auto& rec = j["recoveries"] = nlohmann::ordered_json::array();
    for (const Recovery& x : r.recoveries)
        rec.push_back({{"step", x.step}, {"time_s", x.timeS}, {"reason", x.reason}});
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
