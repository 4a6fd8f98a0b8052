#include "physics/simulation.h"

#include "physics/torque_limit_rows.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>
#include <ode/threading_impl.h>

#include "core/cnn/rotation.h"
#include "physics/body_measures.h"
#include "physics/ode_runtime.h"

namespace hexafly {

namespace {
// Bumped whenever what saveState() writes changes.
constexpr const char* kStateVersion = "hexafly-simulation-state 1";

template <typename T> std::string str(T v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

struct RayQuery {
    dGeomID ray;
    double nearest;
};

void rayCallback(void* data, dGeomID a, dGeomID b) {
    auto* q = static_cast<RayQuery*>(data);
    dContactGeom c;
    const dGeomID other = (a == q->ray) ? b : a;
    if (dCollide(q->ray, other, 1, &c, sizeof(dContactGeom)) > 0)
        q->nearest = std::min(q->nearest, double(c.depth));
}
}  // namespace

Simulation::Simulation(const SimulationConfig& config, std::uint64_t seed)
    : m_config(config), m_seed(seed), m_controller(config.controller, seed) {
    validateSimulationConfig(config);
    ensureOdeForThisThread();
    m_description = loadRobotDescription(config.robotFile, jointChannelNames());
    try {
        build();
    } catch (...) {  // a robot the builder refuses, or ODE's: nothing built stays allocated
        release();
        throw;
    }
}

void Simulation::build() {
    const SimulationConfig& config = m_config;
    const std::uint64_t seed = m_seed;

    // QuickStep reorders constraints with ODE's global generator: seed it for reproducibility.
    // (It is process-global: simulations in parallel threads must use the exact stepper,
    // which does not draw from it, to stay deterministic.)
    {
        static std::mutex odeRandMutex;
        std::lock_guard<std::mutex> lock(odeRandMutex);
        dRandSetSeed(static_cast<unsigned long>(seed));
    }
    m_world = dWorldCreate();
    // Each world gets its own (self-threaded) step threading implementation: ODE's default one
    // is shared by all worlds and breaks when simulations step in parallel threads.
    m_threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(m_world, dThreadingImplementationGetFunctions(m_threading), m_threading);
    dWorldSetGravity(m_world, 0, 0, -config.world.gravity);
    dWorldSetERP(m_world, config.world.erp);
    dWorldSetCFM(m_world, config.world.cfm);
    dWorldSetQuickStepNumIterations(m_world, config.world.quickIterations);
    dWorldSetContactSurfaceLayer(m_world, 0.001);     // mm
    dWorldSetContactMaxCorrectingVel(m_world, 50.0);  // mm/s
    m_robotSpace = dSimpleSpaceCreate(nullptr);
    m_envSpace = dSimpleSpaceCreate(nullptr);
    m_contacts = dJointGroupCreate(0);
    buildArena();

    // Phase-lock the CPG before the robot moves, then build the robot in the posture the
    // controller commands at that instant: the walk starts in the imposed gait, without a jump.
    const double h = config.world.dt;
    const auto warm = static_cast<std::int64_t>(std::llround(config.cpgWarmupS / h));
    for (std::int64_t i = 0; i < warm; ++i)
        m_controller.tick(h);
    buildRobot(config.startX, config.startY, config.startYawDeg);

    for (std::size_t i = 0; i < config.sensors.rayAnglesDeg.size(); ++i)
        m_rays.push_back(dCreateRay(nullptr, config.sensors.rayLength));

    const double kp = config.world.contact.stiffness, kd = config.world.contact.damping;
    m_softErp = h * kp / (h * kp + kd);
    m_softCfm = 1.0 / (h * kp + kd);
    readSensors();
    updateSnapshot();
}

Simulation::~Simulation() {
    release();
}

void Simulation::release() noexcept {
    m_limitRows.reset();
    m_robot.reset();
    for (dGeomID r : m_rays)
        dGeomDestroy(r);
    m_rays.clear();
    for (dGeomID g : m_envGeoms)
        dGeomDestroy(g);
    m_envGeoms.clear();
    if (m_contacts)
        dJointGroupDestroy(m_contacts);
    // Destroying a space destroys the geoms still in it (those of a robot whose build failed).
    if (m_robotSpace)
        dSpaceDestroy(m_robotSpace);
    if (m_envSpace)
        dSpaceDestroy(m_envSpace);
    // Destroying the world destroys its bodies and joints (also those of a failed build).
    if (m_world) {
        dWorldSetStepThreadingImplementation(m_world, nullptr, nullptr);
        dWorldDestroy(m_world);
    }
    if (m_threading)
        freeThreading();
    m_contacts = nullptr;
    m_robotSpace = m_envSpace = nullptr;
    m_world = nullptr;
}

namespace {
// Threading implementations that an error inside ODE left mid-step: ODE asserts in their
// destructor that no job is queued (which would end the process whatever the handler does),
// and the interrupted step's jobs still point into the world's step arena. They are kept
// here for the life of the process instead (0.3-0.4 MB per fault with the arena, in the
// fuzzer's leak reports before they were kept; a run
// ends after 3 faults within 10 s), counted by abandonedOdeThreadingCount().
std::mutex g_abandonedMutex;
std::vector<dThreadingImplementationID>& abandoned() {
    static std::vector<dThreadingImplementationID> list;
    return list;
}
}  // namespace

std::size_t abandonedOdeThreadingCount() {
    std::lock_guard<std::mutex> lock(g_abandonedMutex);
    return abandoned().size();
}

void Simulation::freeThreading() noexcept {
    if (!m_odeFault) {
        dThreadingFreeImplementation(m_threading);
    } else {
        std::lock_guard<std::mutex> lock(g_abandonedMutex);
        try {
            abandoned().push_back(m_threading);
        } catch (const std::bad_alloc&) {  // then it is simply lost
        }
    }
    m_threading = nullptr;
}

void Simulation::replaceThreading() {
    freeThreading();
    m_threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(m_world, dThreadingImplementationGetFunctions(m_threading), m_threading);
}

void Simulation::buildRobot(double x, double y, double yawDeg) {
    buildRobot(RobotBuild{x, y, yawDeg, m_controller.output().joints});
}

void Simulation::buildRobot(const RobotBuild& b) {
    m_limitRows.reset();
    m_robot.reset();
    m_lastBuild = b;
    Pose start;
    start.rot = Eigen::AngleAxisd(degToRad(b.yawDeg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    start.xyz = Eigen::Vector3d(b.x, b.y, 2.0);
    m_robot = std::make_unique<Hexapod>(m_description, m_world, m_robotSpace, start, b.commands,
                                        m_config.world.minPrincipalInertia);
    m_robot->translate(Eigen::Vector3d(0, 0, m_config.dropHeight - m_robot->lowestPoint()));
    m_limitRows = std::make_unique<TorqueLimitRows>(*m_robot, m_config.world.servo);
}

void Simulation::rightRobot(bool faceCentre) {
    placeRobotUpright(m_robot->rootPose(), faceCentre);
}

void Simulation::recoverFromBlowUp() {
    if (!m_stopped)
        throw std::logic_error("recoverFromBlowUp: the simulation has not blown up");
    dJointGroupEmpty(m_contacts);
    if (m_odeFault)
        replaceThreading();
    m_stopped = false;
    m_odeFault = false;
    // A failed step throws before updateSnapshot(): the snapshot holds the last healthy pose.
    const Pose lastHealthy = m_snapshot.body;
    placeRobotUpright(lastHealthy, false);
}

void Simulation::placeRobotUpright(const Pose& body, bool faceCentre) {
    const Eigen::Vector3d fwd = body.rot.col(0);
    // Keep the rebuilt robot clear of the walls: its legs span ~4 mm around the thorax.
    double x = body.xyz.x(), y = body.xyz.y();
    if (m_config.arena.walls) {
        const double limit = std::max(0.0, m_config.arena.size / 2 - 4.0);
        x = std::clamp(x, -limit, limit);
        y = std::clamp(y, -limit, limit);
    }
    const bool centred = std::hypot(x, y) < 1e-6;
    const double heading = faceCentre && !centred ? std::atan2(-y, -x) : std::atan2(fwd.y(), fwd.x());
    buildRobot(x, y, radToDeg(heading));
    updateSnapshot();
}

void Simulation::buildArena() {
    const ArenaConfig& a = m_config.arena;
    m_envGeoms.push_back(dCreatePlane(m_envSpace, 0, 0, 1, 0));
    auto box = [&](double x, double y, double sx, double sy, double sz) {
        dGeomID g = dCreateBox(m_envSpace, sx, sy, sz);
        dGeomSetPosition(g, x, y, sz / 2);
        m_envGeoms.push_back(g);
    };
    if (a.walls) {
        const double half = a.size / 2, t = a.wallThickness, len = a.size + 2 * t;
        box(half + t / 2, 0, t, len, a.wallHeight);
        box(-half - t / 2, 0, t, len, a.wallHeight);
        box(0, half + t / 2, len, t, a.wallHeight);
        box(0, -half - t / 2, len, t, a.wallHeight);
    }
    for (const Obstacle& o : a.obstacles)
        box(o.x, o.y, o.sizeX, o.sizeY, o.height);
}

// One simulation step, in this order:
//   1. sensors: joint angles, pose, head rays (the foot contacts are those found by the
//      previous step's collision pass);
//   2. controller: one CPG tick of dt;
//   3. motors: servo velocities from the joint commands;
//   4. collision: robot against the environment (floor, walls, obstacles) -> contact joints;
//      foot contact flags; tarsal adhesion on the feet that touch in their power stroke;
//   5. physics: one world step of dt, then the contact joints are dropped;
//   6. step counter, health check (NaN, runaway), snapshot.
void Simulation::step() {
    if (m_stopped)
        throw std::logic_error("the simulation stopped after a blow-up at step " + str(m_step));
    using Clock = std::chrono::steady_clock;
    auto seconds = [](Clock::time_point a, Clock::time_point b) {
        return std::chrono::duration<double>(b - a).count();
    };
    const auto t0 = Clock::now();
    const double h = m_config.world.dt;
    readSensors();
    const auto tSensors = Clock::now();
    m_controller.tick(h);
    m_robot->driveServos(m_controller.output().joints, m_config.world.servo, h);
    const auto t1 = Clock::now();
    double collision = 0;
    try {
        const int n = substeps();
        for (Eigen::Vector3d& f : m_footForce)
            f.setZero();
        for (int k = 0; k < n; ++k) {
            const auto c0 = Clock::now();
            if (k > 0)
                dJointGroupEmpty(m_contacts);
            collide();
            applyAdhesion();
            collision += seconds(c0, Clock::now());
            worldStep(h / n);
            sumFootForces(1.0 / n);
        }
    } catch (const OdeError& e) {  // an internal failure is a blow-up: stop, and say where
        dJointGroupEmpty(m_contacts);
        m_stopped = true;
        m_odeFault = true;
        throw SimulationBlowUp(m_step, std::string(e.what()) + " at step " + str(m_step));
    }
    dJointGroupEmpty(m_contacts);
    const auto t2 = Clock::now();
    ++m_step;
    checkHealth();
    updateSnapshot();
    const auto t3 = Clock::now();
    ++m_profile.steps;
    m_profile.odeSeconds += seconds(t1, t2);
    m_profile.totalSeconds += seconds(t0, t3);
    m_profile.sensorsSeconds += seconds(t0, tSensors);
    m_profile.controllerSeconds += seconds(tSensors, t1);
    m_profile.collisionSeconds += collision;
    m_profile.worldStepSeconds += seconds(t1, t2) - collision;
    m_profile.bookkeepingSeconds += seconds(t2, t3);
}

namespace {
void solveWorld(dWorldID world, Stepper stepper, double h) {
    if (stepper == Stepper::Exact)
        dWorldStep(world, h);
    else
        dWorldQuickStep(world, h);
}
}  // namespace

void Simulation::worldStep(double h) {
    auto solve = [this, h] { solveWorld(m_world, m_config.world.stepper, h); };
    ++m_profile.worldSteps;
    if (!m_limitRows->checked())
        return solve();
    m_limitRows->beforeStep();
    solve();
    if (m_limitRows->acceptStep())
        return;
    // A motor reached its limit: the same step again, bounded, from the same contacts (the
    // contact joints live until the group is emptied) and the same external forces (ODE
    // cleared them: adhesion is applied again).
    ++m_profile.boundedResolves;
    applyAdhesion();
    solve();
}

void Simulation::stepPhysicsOnly() {
    collide();
    solveWorld(m_world, m_config.world.stepper, m_config.world.dt);
    dJointGroupEmpty(m_contacts);
}

void Simulation::setSubsteps(int n, std::int64_t untilStep) {
    if (n < 1 || n > 64)
        throw std::invalid_argument("substeps must be in [1, 64], got " + str(n));
    m_substeps = n;
    m_substepUntil = untilStep;
}

void Simulation::saveState(StateWriter& w) const {
    if (m_stopped)
        throw std::logic_error("saveState: the simulation stopped after a blow-up");
    auto self = const_cast<Simulation*>(this);  // the writer only reads
    std::string version = kStateVersion;
    w(version, self->m_step, self->m_substeps, self->m_substepUntil, self->m_footContact, self->m_footHeld,
      self->m_contactCount, self->m_snapshot.rayDistance, self->m_lastBuild, self->m_controller);
    m_robot->saveState(w);
}

void Simulation::loadState(StateReader& r) {
    std::string version;
    r(version);
    if (version != kStateVersion)
        throw CheckpointError("the saved state is of another format (" + version.substr(0, 40) + ")");
    dJointGroupEmpty(m_contacts);
    if (m_odeFault)
        replaceThreading();
    m_stopped = false;
    m_odeFault = false;
    RobotBuild build;
    std::vector<double> rays;
    r(m_step, m_substeps, m_substepUntil, m_footContact, m_footHeld, m_contactCount, rays, build, m_controller);
    if (rays.size() != m_rays.size())
        throw CheckpointError("the saved state has another number of head rays");
    if (m_step < 0 || m_substeps < 1 || m_substeps > 64)
        throw CheckpointError("the saved state holds an impossible step count or substepping");
    buildRobot(build);
    m_robot->loadState(r);
    updateSnapshot();
    m_snapshot.rayDistance = rays;
}

void Simulation::runUntil(double t) {
    while (time() < t - 1e-12)
        step();
}

void Simulation::readSensors() {
    // Head rays: horizontal, from the front of the body, at heading + angle.
    const Pose body = m_robot->rootPose();
    const Eigen::Vector3d fwd = body.rot.col(0);
    const double heading = std::atan2(fwd.y(), fwd.x());
    const Eigen::Vector3d origin = body.xyz + body.rot * Eigen::Vector3d(m_config.sensors.rayOriginForward, 0, 0);
    m_snapshot.rayDistance.resize(m_rays.size());
    for (std::size_t i = 0; i < m_rays.size(); ++i) {
        const double a = heading + degToRad(m_config.sensors.rayAnglesDeg[i]);
        dGeomRaySet(m_rays[i], origin.x(), origin.y(), origin.z(), std::cos(a), std::sin(a), 0.0);
        RayQuery q{m_rays[i], m_config.sensors.rayLength};
        dSpaceCollide2(m_rays[i], reinterpret_cast<dGeomID>(m_envSpace), &q, &rayCallback);
        m_snapshot.rayDistance[i] = q.nearest;
    }
}

void Simulation::checkHealth() {
    const WorldConfig& w = m_config.world;
    for (int i = 0; i < m_robot->linkCount(); ++i) {
        const dBodyID b = m_robot->body(i);
        const dReal* p = dBodyGetPosition(b);
        const dReal* v = dBodyGetLinearVel(b);
        const dReal* o = dBodyGetAngularVel(b);
        const Eigen::Vector3d pv(p[0], p[1], p[2]), vv(v[0], v[1], v[2]), ov(o[0], o[1], o[2]);
        const std::string name = m_robot->description().links[i].name;
        std::string why;
        if (!pv.allFinite() || !vv.allFinite() || !ov.allFinite())
            why = "link '" + name + "' has a non-finite state";
        else if (vv.norm() > w.maxLinearSpeed)
            why = "link '" + name + "' moves at " + str(vv.norm()) + " mm/s (limit " + str(w.maxLinearSpeed) + ")";
        else if (ov.norm() > w.maxAngularSpeed)
            why = "link '" + name + "' spins at " + str(ov.norm()) + " rad/s (limit " + str(w.maxAngularSpeed) + ")";
        if (!why.empty()) {
            m_stopped = true;
            throw SimulationBlowUp(m_step, "simulation blew up at step " + str(m_step) + " (t = " + str(time()) +
                                               " s): " + why);
        }
    }
}

void Simulation::updateSnapshot() {
    SimSnapshot& s = m_snapshot;
    s.step = m_step;
    s.time = time();
    s.bodyLengthMm = m_robot->bodyLength();
    s.body = m_robot->rootPose();
    s.bodyVelocity = m_robot->rootVelocity();
    const Eigen::Matrix3d& r = s.body.rot;
    s.headingDeg = radToDeg(std::atan2(r(1, 0), r(0, 0)));
    s.pitchDeg = radToDeg(std::asin(std::clamp(-r(2, 0), -1.0, 1.0)));
    s.rollDeg = radToDeg(std::atan2(r(2, 1), r(2, 2)));
    s.upright = r(2, 2) > 0.5;
    s.links.resize(m_robot->linkCount());
    for (int i = 0; i < m_robot->linkCount(); ++i)
        s.links[i] = m_robot->linkPose(i);
    s.footContact = m_footContact;
    s.footHeld = m_footHeld;
    s.footForce = m_footForce;
    s.stanceCommanded = m_controller.output().stance;
    for (LegId leg : kAllLegs)
        s.footPosition[legIndex(leg)] = m_robot->footPosition(leg);
    s.centreOfMass = m_robot->centreOfMass();
    std::array<Eigen::Vector2d, kLegCount> support;
    std::size_t n = 0;
    for (LegId leg : kAllLegs)
        if (s.footContact[legIndex(leg)])
            support[n++] = s.footPosition[legIndex(leg)].head<2>();
    s.stabilityMarginMm = staticStabilityMargin(support.data(), n, s.centreOfMass.head<2>());
    for (int c = 0; c < kJointChannels; ++c) {
        s.jointAngleDeg[c] = m_robot->channelAngleDeg(c);
        s.jointTargetDeg[c] = m_robot->channelTargetDeg(c);
    }
    for (int c = 0; c < kCommandCells; ++c)
        s.commandCells[c] = m_controller.commandState(c);
    s.phi2 = m_controller.phases().phi2;
    s.phi3 = m_controller.phases().phi3;
    s.contactCount = m_contactCount;
}

}  // namespace hexafly
