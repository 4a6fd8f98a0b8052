#include "lab/registry/registry.h"

#include <cmath>
#include <stdexcept>

#include "core/params/param.h"
#include "lab/registry/models.h"
#include "lab/registry/registry_builders.h"
#include "physics/arena_obstacles.h"

namespace hexafly {

using nlohmann::json;
using namespace params_detail;

namespace {

constexpr std::uint32_t kSampled = kTimed | kindBit(ExperimentKind::Gaits);
constexpr std::uint32_t kStartPhases = kTimed | kindBit(ExperimentKind::Walk);
constexpr std::uint32_t kCpgOnly = kindBit(ExperimentKind::Cpg);

// seed, duration, step, sampling, cycles, robot.
void addRunParams(std::vector<ExperimentParam>& r) {
    auto add = [&](ExperimentParam p) { r.push_back(std::move(p)); };
    using T = ParamType;

    add(plain<std::uint64_t>(
        range(info("seed", "seed", "", T::Integer, "seed of the random initial states and of the Motor Map"), 0, 9e15),
        kAllKinds, [](auto& s) -> auto& { return s.seed; }));
    add(plain<double>(
        range(info("duration_s", "duration", "s", T::Real, "simulated time"), 0, 1e6, true), kTimed,
        [](auto& s) -> auto& { return s.durationS; }));
    add(plain<double>(
        range(info("dt_s", "dt", "s", T::Real,
                   "time step: the physics step (the controller ticks with it); cpg: the controller tick"),
              0, 0.02, true),
        kAllKinds, [](auto& s) -> auto& { return s.sim.world.dt; }));
    add(plain<double>(
        range(info("checkpoint_s", "checkpoint", "s", T::Real,
                   "simulated time between checkpoints (the state a blow-up rolls back to and "
                   "--resume continues from); 0: none"),
              0, 1e6),
        kLearningKinds | kindBit(ExperimentKind::Walk), [](auto& s) -> auto& { return s.checkpointS; }));
    add(plain<double>(
        range(info("record_hz", "record", "Hz", T::Real,
                   "frames per simulated second of the run's recording (NAME.hxrec, opened by the workbench); "
                   "0: none"),
              0, 1000),
        kLearningKinds | kindBit(ExperimentKind::Walk), [](auto& s) -> auto& { return s.recordHz; }));
    add(plain<double>(
        range(info("sample_s", "sample", "s", T::Real, "interval between time-series CSV rows, >= dt_s"), 0, 1000,
              true),
        kSampled, [](auto& s) -> auto& { return s.sampleDtS; }));
    add(plain<int>(
        range(info("cycles", "cycles", "", T::Integer, "stepping cycles measured per gait, after one settling cycle"),
              1, 1e5),
        kindBit(ExperimentKind::Gaits), [](auto& s) -> auto& { return s.cycles; }));
    {
        ParamInfo p = info("robot", "robot", "", T::Text, "robot description (URDF)");
        p.isFile = true;
        add(plain<std::string>(
            p, kRobotKinds, [](auto& s) -> auto& { return s.sim.robotFile; }));
    }
}

// Arena: --arena SIZE switches the walls on (the size is applied before the walls flag).
void addArenaParams(std::vector<ExperimentParam>& r) {
    auto add = [&](ExperimentParam p) { r.push_back(std::move(p)); };
    using T = ParamType;
    add({range(info("arena.size_mm", "arena", "mm", T::Real, "side of the square arena; --arena also raises its walls"),
               5, 1e4),
         kRobotKinds, [](const ExperimentSpec& s) { return json(s.sim.arena.size); },
         [](ExperimentSpec& s, const json& v) {
             s.sim.arena.size = v.get<double>();
             s.sim.arena.walls = true;
         }});
    add(plain<bool>(
        info("arena.walls", "", "", T::Bool, "a walled square arena (false: an open floor)"), kRobotKinds,
        [](auto& s) -> auto& { return s.sim.arena.walls; }));
    add(plain<double>(
        range(info("arena.wall_height_mm", "", "mm", T::Real, "height of the arena's walls"), 0.1, 100), kRobotKinds,
        [](auto& s) -> auto& { return s.sim.arena.wallHeight; }));
    {
        ParamInfo p = info("arena.obstacles", "", "mm", T::Json,
                           "boxes on the floor: [{x_mm, y_mm, size_x_mm, size_y_mm, height_mm (3)}, ...]");
        p.check = [](const json& v) { obstaclesOf(v); };
        add({p, kRobotKinds, [](const ExperimentSpec& s) { return obstaclesJson(s.sim.arena.obstacles); },
             [](ExperimentSpec& s, const json& v) { s.sim.arena.obstacles = obstaclesOf(v); }});
    }
}

// Controller. The gait preset is applied before the phases, so phases override it.
void addControllerParams(std::vector<ExperimentParam>& r) {
    auto add = [&](ExperimentParam p) { r.push_back(std::move(p)); };
    using T = ParamType;
    {
        ParamInfo p = choices(info("controller.gait", "gait", "", T::Choice,
                                   "start gait of Table 5.1: G1 = 270,180, G2 = 240,120, G3 (tripod) = 180,0"),
                              {"G1", "G2", "G3"});
        p.nullable = true;
        p.nullMeaning = "phases given";
        add({p, kStartPhases, [](const ExperimentSpec& s) { return s.gait ? json(gaitName(*s.gait)) : json(nullptr); },
             [](ExperimentSpec& s, const json& v) {
                 s.gait = v.is_null() ? std::nullopt : parseGait(v.get<std::string>());
                 if (s.gait)
                     s.sim.controller.phases = gaitPhases(*s.gait);
             }});
    }
    {
        ParamInfo p = range(info("controller.phases_deg", "phases", "deg", T::Reals,
                                 "start lags of L2 and L3 behind L1 (R2, R3 in antiphase); overrides the gait"),
                            0, 360, false, true);
        p.count = 2;
        add({p, kStartPhases,
             [](const ExperimentSpec& s) {
                 return json{s.sim.controller.phases.phi2, s.sim.controller.phases.phi3};
             },
             [](ExperimentSpec& s, const json& v) {
                 const PhasePair p2{v[0].get<double>(), v[1].get<double>()};
                 const PhasePair now = s.sim.controller.phases;
                 if (p2.phi2 != now.phi2 || p2.phi3 != now.phi3 || !s.gait)
                     s.gait.reset();
                 s.sim.controller.phases = p2;
             }});
    }
    add(plain<double>(
        range(info("controller.step_period_s", "period", "s", T::Real, "stepping period"), 0.3, 10), kAllKinds,
        [](auto& s) -> auto& { return s.sim.controller.stepPeriodS; }));
    {
        ParamInfo p = range(info("controller.k", "k", "", T::Real,
                                 "coupling gain of the command network (below the bound k_min it runs with a warning)"),
                            0.1, 20);
        p.nullable = true;
        p.nullMeaning = "1.3 x k_min";
        add({p, kAllKinds,
             [](const ExperimentSpec& s) { return s.sim.controller.k ? json(*s.sim.controller.k) : json(nullptr); },
             [](ExperimentSpec& s, const json& v) {
                 s.sim.controller.k = v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
             }});
    }
    add({choices(info("controller.phase_sign", "phase-sign", "", T::Choice,
                      "read phases as lags behind L1 or, as Eq. 5.6 literally does, as leads"),
                 {"lag", "lead"}),
         kCpgOnly, [](const ExperimentSpec& s) { return json(s.sim.controller.phaseSign < 0 ? "lag" : "lead"); },
         [](ExperimentSpec& s, const json& v) { s.sim.controller.phaseSign = v == "lag" ? -1 : +1; }});
    add(enumChoice<CellOutput>(
        info("controller.output", "output", "", T::Choice, "cell output function (pwl: the original CNN's)"),
        {"tanh", "pwl"}, kCpgOnly, [](auto& s) -> auto& { return s.sim.controller.cell.output; }));
}

// The model comes first: applyParams lays its values under everything else given.
ExperimentParam modelParam() {
    std::vector<std::string> names;
    for (const Model& m : models())
        names.push_back(m.name);
    ParamInfo p = choices(info("model", "model", "", ParamType::Choice,
                               "a named set of parameter values applied before the others (a scenario's and "
                               "the command line's override it): hexafly, the program's defaults; paper, the "
                               "Motor Map and protocol as printed; gait_line, the baseline that needs no learning "
                               "(hexafly --headless models lists their values)"),
                          names);
    return plain<std::string>(
        p, kAllKinds, [](auto& s) -> auto& { return s.model; });
}

std::vector<ExperimentParam> buildRegistry() {
    std::vector<ExperimentParam> r;
    r.push_back(modelParam());
    addRunParams(r);
    addArenaParams(r);
    addControllerParams(r);
    addDesignParams(r);
    addPhysicsParams(r);
    addLearningParams(r);
    ParamInfo p =
        range(info("landscape.step_deg", "step", "deg", ParamType::Real, "grid spacing of the landscape, divides 360"),
              0, 180, true);
    r.push_back(plain<double>(
        p, kindBit(ExperimentKind::Landscape), [](auto& s) -> auto& { return s.landscapeStepDeg; }));
    return r;
}

}  // namespace

const std::vector<ExperimentParam>& experimentParams() {
    static const std::vector<ExperimentParam> r = buildRegistry();
    return r;
}

const ExperimentParam* findExperimentParam(const std::string& name) {
    for (const ExperimentParam& p : experimentParams())
        if (p.info.name == name || (!p.info.cli.empty() && p.info.cli == name))
            return &p;
    return nullptr;
}

const ParamInfo& paramInfo(const std::string& name) {
    for (const ExperimentParam& p : experimentParams())
        if (p.info.name == name)
            return p.info;
    throw std::logic_error("no registered parameter '" + name + "'");
}

bool paramAppliesTo(const ExperimentParam& p, ExperimentKind k) {
    return (p.appliesTo & kindBit(k)) != 0;
}

std::map<std::string, json> withModel(const std::map<std::string, json>& values, ExperimentKind kind) {
    const auto it = values.find("model");
    if (it == values.end())
        return values;
    checkParamValue(paramInfo("model"), it->second);
    std::map<std::string, json> all = values;
    for (const ModelValue& v : findModel(it->second.get<std::string>())->values) {
        const ExperimentParam* p = findExperimentParam(v.param);
        if (!p)
            throw std::logic_error("model value of an unknown parameter '" + v.param + "'");
        if (paramAppliesTo(*p, kind))
            all.emplace(v.param, v.value);  // (what was given stays)
    }
    return all;
}

void applyParams(ExperimentSpec& spec, const std::map<std::string, json>& given) {
    const std::map<std::string, json> values = withModel(given, spec.kind);
    for (const auto& [name, v] : values) {
        const ExperimentParam* p = findExperimentParam(name);
        if (!p || p->info.name != name)
            throw ParamError(name, "unknown parameter");
        if (!paramAppliesTo(*p, spec.kind))
            throw ParamError(name, std::string("does not apply to experiment '") + experimentName(spec.kind) + "'");
        checkParamValue(p->info, v);
    }
    for (const ExperimentParam& p : experimentParams()) {
        const auto it = values.find(p.info.name);
        if (it == values.end())
            continue;
        try {
            p.set(spec, it->second);
        } catch (const ParamError&) {
            throw;
        } catch (const std::exception& e) {
            throw ParamError(p.info.name, e.what());
        }
    }
    spec.validate();
}

nlohmann::ordered_json settingsOf(const ExperimentSpec& spec) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const ExperimentParam& p : experimentParams())
        if (paramAppliesTo(p, spec.kind))
            j[p.info.name] = p.get(spec);
    return j;
}

}  // namespace hexafly
