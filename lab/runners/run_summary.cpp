#include "lab/runners/run_summary.h"

#include <chrono>
#include <cmath>

#include "core/io/atomic_file.h"
#include "core/io/state_archive.h"
#include "core/params/param.h"
#include "lab/registry/registry.h"
#include "physics/simulation.h"

namespace hexafly {

void RunSummary::markBlowUp(const SimulationBlowUp& e, double timeS) {
    blewUp = true;
    blowUpStep = e.step;
    blowUpTimeS = timeS;
    message = e.what();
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

double RunSummary::value(const std::string& name) const {
    for (const auto& [n, v] : metrics)
        if (n == name)
            return v;
    return std::nan("");
}

void writeSummary(const ExperimentSpec& spec, RunSummary& r, OutputDir& out) {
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
    if (!r.costSeconds.empty() && r.costSimS > 0) {
        auto& c = j["timing"]["cost_ms_per_sim_s"] = nlohmann::ordered_json::object();
        for (const auto& [part, s] : r.costSeconds)
            c[part] = 1e3 * s / r.costSimS;
        j["timing"]["world_steps"] = r.worldSteps;
        j["timing"]["world_steps_solved_again"] = r.worldStepsSolvedAgain;
    }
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

std::vector<std::pair<std::string, double>> runCosts(const StepProfile& p,
                                                     std::vector<std::pair<std::string, double>> more, double wallS) {
    std::vector<std::pair<std::string, double>> c{{"sensors", p.sensorsSeconds},
                                                  {"controller", p.controllerSeconds},
                                                  {"collision", p.collisionSeconds},
                                                  {"world_step", p.worldStepSeconds},
                                                  {"bookkeeping", p.bookkeepingSeconds}};
    c.insert(c.end(), more.begin(), more.end());
    double sum = 0;
    for (const auto& part : c)
        sum += part.second;
    c.emplace_back("other", std::max(0.0, wallS - sum));
    return c;
}

void setRunCosts(RunSummary& r, const StepProfile& physics, std::vector<std::pair<std::string, double>> more,
                 double dt) {
    r.costSeconds = runCosts(physics, std::move(more), r.wallTimeS);
    r.costSimS = double(physics.steps) * dt;
    r.worldSteps = physics.worldSteps;
    r.worldStepsSolvedAgain = physics.boundedResolves;
}

}  // namespace hexafly
