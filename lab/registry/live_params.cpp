#include "lab/registry/live_params.h"

#include <functional>
#include <map>
#include <stdexcept>

#include "lab/registry/registry.h"
#include "physics/learning_session.h"
#include "physics/simulation.h"

namespace hexafly {

namespace {

using Apply = std::function<void(const ExperimentSpec& set, Simulation&, LearningSession&)>;

// Each live parameter's value is first written into a copy of the learn spec by the registry's
// own setter; the function then hands the field it set to the running objects.
const std::map<std::string, Apply>& table() {
    static const Apply phases = [](const ExperimentSpec& s, Simulation& sim, LearningSession&) {
        sim.controller().setPhases(s.sim.controller.phases);  // (a gait sets the phases too)
    };
    static const std::map<std::string, Apply> t{
        {"controller.gait", phases},
        {"controller.phases_deg", phases},
        {"controller.step_period_s",
         [](const ExperimentSpec& s, Simulation&, LearningSession& session) {
             session.setStepPeriod(s.sim.controller.stepPeriodS);
         }},
        {"controller.k",
         [](const ExperimentSpec& s, Simulation& sim, LearningSession&) {
             CpgController& c = sim.controller();  // (null: the margin over this robot's bound)
             c.setCouplingGain(configuredCouplingGain(s.sim.controller, c.bound()));
         }},
        {"learning.phase_box",
         [](const ExperimentSpec& s, Simulation&, LearningSession& session) { session.setPhaseBox(s.phaseBox); }},
    };
    return t;
}

}  // namespace

bool paramIsLive(const std::string& name) {
    return table().count(name) != 0;
}

std::vector<std::string> liveParamNames() {
    std::vector<std::string> out;
    for (const ExperimentParam& p : experimentParams())
        if (paramIsLive(p.info.name))
            out.push_back(p.info.name);
    return out;
}

void applyLiveParam(const std::string& name, const nlohmann::json& value, Simulation& sim, LearningSession& session) {
    const auto it = table().find(name);
    if (it == table().end())
        throw std::invalid_argument(name + " applies when the simulation is rebuilt, not live");
    const ExperimentParam* p = findExperimentParam(name);
    checkParamValue(p->info, value);
    ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Learn);
    p->set(s, value);
    it->second(s, sim, session);
}

}  // namespace hexafly
