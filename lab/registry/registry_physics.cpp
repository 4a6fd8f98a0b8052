// The registry's physics.* entries and the legs' primitive design (controller.*).
#include "core/params/param.h"
#include "lab/registry/registry_builders.h"

namespace hexafly::params_detail {

namespace {

constexpr std::uint32_t kNotCpg = kRobotKinds;

}  // namespace

void addPhysicsParams(std::vector<ExperimentParam>& r) {
    using T = ParamType;
    r.push_back(plain<double>(
        range(info("physics.gravity", "", "mm/s^2", T::Real,
                   "gravitational acceleration (Earth's 9810 mm/s^2; the free fall across the body's height, "
                   "about 13 ms, bounds the step size)"),
              0, 1e5),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.gravity; }));
    r.push_back(plain<double>(
        range(info("physics.friction", "", "", T::Real, "Coulomb friction coefficient of every contact"), 0, 10),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.contact.friction; }));
    r.push_back(plain<double>(
        range(info("physics.contact_stiffness", "", "nN/mm", T::Real, "contact spring stiffness"), 1e3, 1e8), kNotCpg,
        [](auto& s) -> auto& { return s.sim.world.contact.stiffness; }));
    r.push_back(plain<double>(
        range(info("physics.contact_damping", "", "mg/s", T::Real, "contact damping"), 0, 1e6), kNotCpg,
        [](auto& s) -> auto& { return s.sim.world.contact.damping; }));
    r.push_back(
        {range(info("physics.adhesion_nN", "", "nN", T::Real,
                    "tarsal adhesion per foot touching the ground (0: none; when: physics.adhesion_when)"),
               0, 1e6),
         kNotCpg,
         [](const ExperimentSpec& s) { return json(s.sim.world.adhesion.enabled ? s.sim.world.adhesion.force : 0.0); },
         [](ExperimentSpec& s, const json& v) {
             s.sim.world.adhesion.force = v.get<double>();
             s.sim.world.adhesion.enabled = v.get<double>() > 0;
         }});
    r.push_back(enumChoice<AdhesionParams::When>(
        info("physics.adhesion_when", "", "", T::Choice,
             "when adhesion holds a touching foot: the whole commanded stance, or only the "
             "power stroke (released at PEP, before the swing gate lifts the foot)"),
        {"stance", "power_stroke"}, kNotCpg, [](auto& s) -> auto& { return s.sim.world.adhesion.when; }));
    r.push_back(plain<double>(
        range(info("physics.servo_gain_per_s", "", "1/s", T::Real,
                   "joint servo gain: joint velocity = gain x (target - angle) + feed-forward"),
              1, 1000),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.servo.gain; }));
    r.push_back(plain<double>(
        range(info("physics.torque_scale", "", "", T::Real, "multiplies every joint's effort limit"), 0.01, 100),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.servo.torqueScale; }));
    r.push_back(plain<double>(
        range(info("physics.servo_damping", "", "nN*mm*s/rad", T::Real,
                   "joint servo damping (0: infinitely stiff velocity servo; > 0: PD servo of "
                   "stiffness servo_gain x damping)"),
              0, 1e8),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.servo.damping; }));
    r.push_back(enumChoice<ServoParams::Compliant>(
        info("physics.servo_compliant_joints", "", "", T::Choice,
             "which joints physics.servo_damping softens: all, or femur and tibia only "
             "(the coxa stays an infinitely stiff servo)"),
        {"all", "femur_tibia"}, kNotCpg, [](auto& s) -> auto& { return s.sim.world.servo.compliant; }));
    r.push_back(enumChoice<ServoParams::LimitRows>(
        info("physics.torque_limit_rows", "", "", T::Choice,
             "how the joints' effort limits reach ODE's solver: when_reached (no bound unless a motor "
             "comes out within 5 % of its limit, then that step is solved again bounded: the bounded "
             "solution with fewer pivots) or always (every motor row bounded every step)"),
        {"always", "when_reached"}, kNotCpg, [](auto& s) -> auto& { return s.sim.world.servo.limitRows; }));
    r.push_back(plain<bool>(
        info("physics.servo_feed_forward", "", "", T::Bool,
             "joint servos add the target's own rate of change to the commanded velocity"),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.servo.feedForward; }));
    r.push_back(plain<double>(
        range(info("physics.friction_force_limit_nN", "", "nN", T::Real,
                   "if > 0: friction per contact point is this fixed force instead of "
                   "friction x normal force (adhesion then holds feet down without adding grip)"),
              0, 1e6),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.contact.frictionForceLimit; }));
    r.push_back(plain<double>(
        range(info("physics.friction_slip", "", "mm/s/nN", T::Real,
                   "force-dependent slip of every contact (0: Coulomb friction only; > 0: below the "
                   "friction limit a contact slides at this x its tangential force, a wet pad's "
                   "viscous shear)"),
              0, 1e-2),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.contact.slip; }));
    r.push_back(enumChoice<ContactParams::Pyramid>(
        info("physics.friction_pyramid", "", "", T::Choice,
             "orientation of each contact's friction pyramid: the world's axes (ODE's "
             "default), along the contact's slip, or along the slip with no force across "
             "it while sliding (slip_cone: Coulomb's cone for a sliding foot)"),
        {"world_axes", "slip_aligned", "slip_cone"}, kNotCpg,
        [](auto& s) -> auto& { return s.sim.world.contact.pyramid; }));
    // ODE's solver and its joint constants (docs/DEVELOPMENT.md, "The iterative solver").
    r.push_back(enumChoice<Stepper>(
        info("physics.stepper", "", "", T::Choice,
             "ODE's constraint solver: exact (dWorldStep, a direct factorisation, the default) or "
             "quick (dWorldQuickStep, physics.quick_iterations sweeps of an iterative solver)"),
        {"exact", "quick"}, kNotCpg, [](auto& s) -> auto& { return s.sim.world.stepper; }));
    r.push_back(plain<int>(
        range(info("physics.quick_iterations", "", "", T::Integer,
                   "sweeps of the iterative solver per step (physics.stepper=quick)"),
              1, 1000),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.quickIterations; }));
    r.push_back(plain<double>(
        range(info("physics.joint_erp", "", "", T::Real, "ODE's error reduction of the joints (dWorldSetERP)"), 0, 1),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.erp; }));
    r.push_back(plain<double>(
        range(info("physics.joint_cfm", "", "", T::Real, "ODE's constraint force mixing of the joints (dWorldSetCFM)"),
              0, 1),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.cfm; }));
    r.push_back(plain<double>(
        range(info("physics.min_inertia", "", "mg*mm^2", T::Real,
                   "every body's principal moments of inertia raised to at least this "
                   "(0: the robot's own; thin leg segments' axial moments are tiny)"),
              0, 1e3),
        kNotCpg, [](auto& s) -> auto& { return s.sim.world.minPrincipalInertia; }));
}

void addDesignParams(std::vector<ExperimentParam>& r) {
    using T = ParamType;
    auto refit = [](ExperimentSpec& s) { s.sim.controller.primitives = designLegPrimitives(s.design); };
    r.push_back({range(info("controller.stride_mm", "", "mm", T::Real,
                            "foot travel relative to the body during stance the primitives are fitted for (all legs)"),
                       0.2, 3),
                 kAllKinds, [](const ExperimentSpec& s) { return json(s.design.stride); },
                 [refit](ExperimentSpec& s, const json& v) {
                     s.design.stride = v.get<double>();
                     refit(s);
                 }});
    // One value per leg type (front, middle, hind) of the primitive design, refitted when set.
    auto perLeg = [&r, refit](ParamInfo p, double LegDesign::*field) {
        p.count = 3;
        r.push_back({p, kAllKinds,
                     [field](const ExperimentSpec& s) {
                         return json{s.design.legs[0].*field, s.design.legs[1].*field, s.design.legs[2].*field};
                     },
                     [field, refit](ExperimentSpec& s, const json& v) {
                         for (int k = 0; k < 3; ++k)
                             s.design.legs[k].*field = v[k].get<double>();
                         refit(s);
                     }});
    };
    perLeg(range(info("controller.swing_gates", "", "", T::Reals,
                      "front, middle, hind: how far past AEP/PEP a foot stays down: the swing lift is "
                      "max(0, -yC2 - g) / (1 - g), yC2 the coxa motor neuron's second output (0: lift whenever "
                      "yC2 < 0)"),
                 0, 1, false, true),
           &LegDesign::swingGate);
    perLeg(range(info("controller.coxa_offsets_deg", "", "deg", T::Reals,
                      "front, middle, hind: coxa yaw at mid-stance (> 0 puts the stance forward)"),
                 -60, 60),
           &LegDesign::coxaOffsetDeg);
    perLeg(range(info("controller.stance_lines_mm", "", "mm", T::Reals,
                      "front, middle, hind: lateral distance of the stance line from the coxa base"),
                 0.2, 3),
           &LegDesign::stanceLine);
}

}  // namespace hexafly::params_detail
