// Configuration of the physical world: one plain struct per concern, units in comments,
// defaults in the member initialisers. Units: mm, mg, s (force nN = mg*mm/s^2).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace hexafly {

enum class Stepper {
    Exact,  ///< dWorldStep: exact LCP, O(n^3), accurate for legged robots on the ground
    Quick,  ///< dWorldQuickStep: iterative (SOR), O(n), less accurate; uses ODE's global dRand
};

struct ContactParams {
    double stiffness = 4.0e5;  ///< mg/s^2 (= nN/mm): foot sinks ~8 um under a third of the weight
    double damping = 1.5e3;    ///< mg/s, about critical for a third of the robot's mass
    double friction = 1.0;     ///< Coulomb coefficient (friction pyramid, dContactApprox1)
    /// If > 0: friction is a fixed force limit per contact point (nN) instead of mu * normal
    /// force, so adhesion holds feet down without adding grip.
    double frictionForceLimit = 0.0;
    /// How the friction pyramid (ODE's dContactApprox1: |F1|, |F2| <= mu N along two tangent
    /// directions) is oriented (friction_basis.h). Not the cause of the stiff-legged robot's two
    /// gaits at some phases (pad slip removes them, docs/MODEL.md §5): slip-aligned, G1 itself
    /// walks in one of two modes.
    enum class Pyramid {
        WorldAxes,    ///< ODE's default tangent basis (the world's x and y on the floor)
        SlipAligned,  ///< direction 1 along the contact's sliding velocity, mu on both
        SlipCone,     ///< direction 1 along the sliding velocity, no force across it while sliding:
                      ///< the force of a sliding foot opposes its slip (Coulomb's cone)
    };
    Pyramid pyramid = Pyramid::WorldAxes;
    double slidingSpeed = 1e-3;  ///< mm/s: a contact point slower than this sticks (world axes)
    /// mm/s per nN. > 0: force-dependent slip (ODE's dContactSlip1/2): below the friction limit
    /// a contact slides at slip x its tangential force instead of sticking, as an insect's wet
    /// adhesive pad, whose shear force grows with its sliding speed [hexafly's]. The default,
    /// 3e-4, makes the robot's gait at fixed phases unique (docs/MODEL.md §5); 0 is the
    /// sticking robot, which walks in one of two gaits at some phases.
    double slip = 3e-4;
    int maxContactsPerPair = 3;  ///< contact points kept per colliding geom pair
};

struct ServoParams {
    double gain = 60.0;        ///< 1/s: joint velocity = gain * (target - angle) + feed-forward
    bool feedForward = true;   ///< add the target's own rate of change
    double torqueScale = 1.0;  ///< multiplies every joint's effort limit from the robot file
    /// nN*mm*s/rad. 0: the motor is a hard velocity constraint (up to the effort limit), i.e.
    /// an infinitely stiff servo. > 0: the motor row is softened (ODE's CFM = 1/damping), so the
    /// joint torque is damping x (commanded - actual velocity): with the commanded velocity
    /// gain x error + feed-forward, a PD servo of stiffness gain x damping (nN*mm/rad) and this
    /// damping, integrated implicitly (stable at any step) [hexafly's: a compliant leg].
    double damping = 0.0;
    /// Which joints the damping softens: all 18, or only the femur and tibia hinges (the leg's
    /// vertical compliance, which lets the stance feet share the body's load), the coxa (which
    /// sweeps the leg along the body) staying an infinitely stiff servo [hexafly's].
    enum class Compliant { All, FemurTibia };
    Compliant compliant = Compliant::All;
    /// How the effort limits reach ODE's solver (physics/torque_limit_rows.h): every motor row
    /// bounded by its limit (ODE's dense solver then pivots the 18 rows in one at a time), or
    /// no bound unless needed: the rows are solved with the joints' equalities and a step in
    /// which a motor came out above its limit is solved again, from the same state, bounded.
    enum class LimitRows { Always, WhenReached };
    LimitRows limitRows = LimitRows::Always;
};

/// Tarsal adhesion (as FlyGym/NeuroMechFly's adhesion actuators): a force pulls a foot that
/// touches the ground onto the surface while its leg pushes. Flies hold on with claws and
/// pulvilli; without it a fly-proportioned tripod is statically unstable (its support triangle
/// spans ~0.7 mm along the body, the stride is 1.5 mm). Flies release a pad by peeling it off
/// before the leg lifts; by default the pull ends when the power stroke ends (the motor neuron's
/// stance half-cycle, yC2 > 0), so a foot the swing gate still keeps down after PEP, or already
/// puts down before AEP, bears weight and friction but is not held: it slides where the legs
/// that are held push against it. This release is what makes gaits differ in speed (README,
/// "Gait speeds"): with the pull over the whole commanded stance the robot walks kinematically.
struct AdhesionParams {
    /// When the pull acts on a foot that touches the ground.
    enum class When {
        Stance,       ///< whenever the leg is commanded in stance (swing gate closed)
        PowerStroke,  ///< only during the power stroke (yC2 > 0): released at PEP, before lift-off
    };
    bool enabled = true;
    double force = 2.0e4;  ///< nN per foot (~ 2x the robot's weight, 9810 nN)
    When when = When::PowerStroke;
};

struct WorldConfig {
    double dt = 0.01;         ///< s, fixed physics step (the controller ticks with it); see docs/MODEL.md §5
    double gravity = 9810.0;  ///< mm/s^2
    Stepper stepper = Stepper::Exact;
    int quickIterations = 20;  ///< dWorldQuickStep iterations
    double erp = 0.2;          ///< joint error reduction
    double cfm = 1e-9;         ///< joint constraint force mixing
    ContactParams contact;
    ServoParams servo;
    AdhesionParams adhesion;
    /// mg*mm^2: every principal moment of inertia is raised to at least this. Thin leg
    /// segments have axial moments ~1e5 times smaller than the body's, which the iterative
    /// solver cannot handle; raising them changes the slow (1.5 s period) motion very little.
    double minPrincipalInertia = 0.0;
    double maxLinearSpeed = 1000.0;   ///< mm/s: a body faster than this means the simulation blew up
    double maxAngularSpeed = 3000.0;  ///< rad/s, same for rotation
};

/// An axis-aligned box obstacle standing on the floor.
struct Obstacle {
    double x = 0, y = 0;          ///< mm, centre on the floor
    double sizeX = 5, sizeY = 5;  ///< mm
    double height = 3;            ///< mm
};

struct ArenaConfig {
    double size = 60.0;          ///< mm, side of the square floor bounded by walls (24 BL)
    double wallHeight = 3.0;     ///< mm
    double wallThickness = 1.0;  ///< mm
    bool walls = true;           ///< false: an open floor (long walks without avoidance)
    std::vector<Obstacle> obstacles;
};

struct SensorConfig {
    double rayLength = 15.0;                             ///< mm, range of the head distance rays
    std::vector<double> rayAnglesDeg{-20.0, 0.0, 20.0};  ///< ray directions from the heading
    double rayOriginForward = 0.5;                       ///< mm ahead of the root frame, along its x axis
};

}  // namespace hexafly
