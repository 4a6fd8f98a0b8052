#include "lab/registry/experiment_spec.h"

#include <cmath>
#include <cstdlib>

#include "core/io/resource_dir.h"
#include "core/learning/speed_learner.h"
#include "core/params/param.h"

namespace hexafly {

std::string defaultRobotFile() {
    return (resourceDir() / "robots" / "drosophila.urdf").string();
}

SimulationConfig learningSimulationConfig() {
    SimulationConfig c;
    c.robotFile = defaultRobotFile();
    c.arena.walls = true;
    c.arena.size = 60.0;
    // The motors' torque bounds only in the steps that reach them: the bounded solution with
    // fewer pivots (physics/torque_limit_rows.h; docs/RESULTS.md, "Fidelity of the faster paths").
    c.world.servo.limitRows = ServoParams::LimitRows::WhenReached;
    return c;
}

SimulationConfig defaultSimulationConfig() {
    return ExperimentSpec::forKind(ExperimentKind::Walk).sim;
}

MotorMapParams ExperimentSpec::defaultMapParams() {
    // The paper's map (input: the speed error; input weights that move with rewarded trials,
    // Eq. 5.12) stepping by the error: its outputs are directions whose full length is Table
    // 5.2's 40 deg, scaled by the error and none within a dead band; the gate as printed
    // (MotorMapParams' default). The tiled map (the phases as input), signed steps, a two-window
    // error, fixed input weights and the strict gate did not pay for themselves on held-out
    // seeds and stay selectable (docs/RESULTS.md, "Departures that left the default";
    // docs/MODEL.md §2).
    MotorMapParams p;
    p.errorScaledSteps = true;
    p.errorScaleBlS = 0.25;
    p.toleranceBlS = 0.025;
    p.stepLengthDeg = 40;  // Table 5.2's exploration bound; docs/MODEL.md §6
    // The search amplitude decays to the paper's a_thr = 0.2 (Eq. 5.11): a search that never
    // decays (learning.search_floor=0.8) did not pay for itself on held-out seeds.
    return p;
}

PhaseBox ExperimentSpec::g1PhaseBox() {
    // Around G1 on the previous robot's landscape, where speed fell monotonically with phi3;
    // on the current one it no longer holds the slow regions (docs/RESULTS.md, "Departures that left the default").
    PhaseBox b;
    b.enabled = true;
    b.phi2 = {225.0, 345.0};
    b.phi3 = {135.0, 285.0};
    return b;
}

ExperimentSpec ExperimentSpec::forKind(ExperimentKind kind) {
    ExperimentSpec s;
    s.kind = kind;
    s.sim = learningSimulationConfig();
    if (!isLearningKind(kind)) {  // long headless walks run on an open floor, without avoidance
        s.sim.arena.walls = false;
        s.sim.arena.size = 10000.0;
    }
    s.recordHz = isLearningKind(kind) ? 25.0 : 0.0;
    switch (kind) {
    case ExperimentKind::Cpg:
        s.durationS = 30.0;
        s.sim.world.dt = 0.001;  // the controller tick
        s.sampleDtS = 0.01;
        break;
    case ExperimentKind::Gaits: s.sampleDtS = 0.02; break;
    case ExperimentKind::Walk:
    case ExperimentKind::Landscape: break;
    case ExperimentKind::Learn: s.durationS = 1500.0; break;
    case ExperimentKind::Track:
        s.durationS = 450.0;
        s.frozen = true;
        s.profile = {{}, {0.71, 0.57, 0.71}};  // Fig. 5.8
        break;
    case ExperimentKind::Generalize:
        s.durationS = 450.0;
        s.frozen = true;
        s.gait = Gait::G2;  // Fig. 5.9
        s.sim.controller.phases = gaitPhases(Gait::G2);
        break;
    }
    return s;
}

ReferenceProfile ExperimentSpec::referenceProfile() const {
    ReferenceProfile p = profile;
    if (p.startsS.empty())
        for (std::size_t k = 0; k < p.speedsBlS.size(); ++k)
            p.startsS.push_back(durationS * double(k) / double(p.speedsBlS.size()));
    return p;
}

void ExperimentSpec::validate() const {
    if (sampleDtS < sim.world.dt)
        throw ParamError("sample_s", "the sample interval must be >= the time step dt_s (" + formatExact(sim.world.dt) +
                                         " s), got " + formatExact(sampleDtS));
    if (kind == ExperimentKind::Landscape && std::fabs(std::remainder(360.0, landscapeStepDeg)) > 1e-9)
        throw ParamError("landscape.step_deg",
                         "must divide 360 degrees (e.g. 15, 30), got " + formatExact(landscapeStepDeg));
    if (!isLearningKind(kind))
        return;
    if (!profile.startsS.empty()) {
        if (profile.startsS.size() != profile.speedsBlS.size())
            throw ParamError("reference.starts_s", "needs one start time per speed (" +
                                                       std::to_string(profile.speedsBlS.size()) + "), got " +
                                                       std::to_string(profile.startsS.size()));
        if (profile.startsS.front() != 0)
            throw ParamError("reference.starts_s", "the first segment must start at 0 s");
        for (std::size_t k = 1; k < profile.startsS.size(); ++k)
            if (!(profile.startsS[k] > profile.startsS[k - 1]))
                throw ParamError("reference.starts_s", "start times must increase");
        if (profile.startsS.back() >= durationS)
            throw ParamError("reference.starts_s", "the last segment starts at " + formatExact(profile.startsS.back()) +
                                                       " s, not before the end of the run (duration_s " +
                                                       formatExact(durationS) + " s)");
    }
    if (map.localLinear && map.inputDim != 5)
        throw ParamError("learning.local_linear",
                         "a local linear map needs the phases as its input (learning.map_input error,phases)");
    if (map.outputMean && map.localLinear)
        throw ParamError("learning.output_mean", "a mean output and a local linear map (learning.local_linear) "
                                                 "cannot be combined");
    if (map.outputSlope && !(map.errorScaledSteps && map.signedSteps))
        throw ParamError("learning.output_slope", "slope outputs need signed steps (learning.steps signed_error)");
    if (map.outputSlope && (map.outputMean || map.localLinear))
        throw ParamError("learning.output_slope",
                         "slope outputs cannot be combined with learning.output_mean or learning.local_linear");
    if (map.blendDeg > 0 && map.inputDim != 5)
        throw ParamError("learning.blend_deg",
                         "blending the map's outputs needs the phases as its input (learning.map_input error,phases)");
    try {
        validatePhaseBox(phaseBox);
    } catch (const std::invalid_argument& e) {
        throw ParamError("learning.phase_box", e.what());
    }
}

}  // namespace hexafly
