// The simulation: the CNN-CPG controller driving the ODE robot in its arena, advanced by a
// fixed dt with an integer step counter. One object; the order of a step is written down in
// simulation.cpp. Same seed, same binary -> the same trajectory, bit for bit.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include <ode/ode.h>

#include "core/cpg/cpg_controller.h"
#include "physics/hexapod.h"
#include "physics/simulation_config.h"
#include "physics/snapshot.h"

namespace hexafly {

/// Cumulative wall time of the steps, split into ODE (collision + world step) and the rest.
/// Where step() spends its wall time, summed over the steps (seconds).
class TorqueLimitRows;

struct StepProfile {
    std::int64_t steps = 0;
    double odeSeconds = 0;          ///< dSpaceCollide2 + dWorldStep + dJointGroupEmpty
    double totalSeconds = 0;        ///< the whole step()
    double sensorsSeconds = 0;      ///< the rays and the feet's contacts read
    double controllerSeconds = 0;   ///< the CPG's tick and the servos driven
    double collisionSeconds = 0;    ///< collision and contact joints, adhesion
    double worldStepSeconds = 0;    ///< ODE's world step (constraint solve and integration)
    double bookkeepingSeconds = 0;  ///< health checks and the snapshot
    /// physics.torque_limit_rows=when_reached: world steps solved again bounded (a motor came
    /// out at or above its limit) and world steps in all.
    std::int64_t boundedResolves = 0, worldSteps = 0;
};

/// The simulation became non-finite or ran away; it has stopped at `step`.
struct SimulationBlowUp : std::runtime_error {
    SimulationBlowUp(std::int64_t s, const std::string& what) : std::runtime_error(what), step(s) {}
    std::int64_t step;
};

/// How many ODE threading implementations this process has had to keep after errors inside
/// ODE's step (they cannot be freed; see Simulation::freeThreading).
std::size_t abandonedOdeThreadingCount();

class Simulation {
public:
    /// Loads the robot file (RobotFileError), builds world and arena, warms the CPG up.
    Simulation(const SimulationConfig& config, std::uint64_t seed);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    /// One physics step of dt. Throws SimulationBlowUp (and stays stopped) on NaN or runaway.
    void step();
    /// Steps until time >= t (s).
    void runUntil(double t);
    /// Puts a fallen robot back on its feet where it lies (same x, y and heading, the current
    /// joint commands' posture, dropHeight above the floor, at rest). The experiment protocol's
    /// "hand of the experimenter"; counted by the caller. The step counter is unchanged.
    /// faceCentre: turned to face the arena's centre instead (freeing a robot wedged at a wall).
    void rightRobot(bool faceCentre = false);
    /// After a SimulationBlowUp: rebuilds the robot at rest, in the current joint commands'
    /// posture, at the pose (x, y, heading) its thorax had after the last healthy step, and
    /// lets the simulation go on. The controller's state and the step counter are kept. Throws
    /// std::logic_error if the simulation has not stopped.
    void recoverFromBlowUp();
    /// Bare ODE stepping (collision, world step, contact cleanup) with the motors as they are:
    /// no sensors, controller, servo update, health check or snapshot. For benchmarks only;
    /// it does not advance the step counter.
    void stepPhysicsOnly();

    /// Checkpoint: everything that changes while it runs (the robot's bodies and how it was
    /// last built, the controller, contacts, step counter, substepping), so that loadState()
    /// into a Simulation made from the same config and seed continues bit for bit as the
    /// saved one would have. Loading also revives a simulation stopped by a blow-up.
    /// loadState throws CheckpointError for a state that does not fit this simulation.
    void saveState(StateWriter& w) const;
    void loadState(StateReader& r);
    /// Splits each step's physics into n equal world steps of dt/n (sensors, controller and
    /// servos still once per dt) until stepCount() reaches untilStep: the replay after a
    /// rollback. n = 1: normal stepping.
    void setSubsteps(int n, std::int64_t untilStep);
    int substeps() const { return m_step < m_substepUntil ? m_substeps : 1; }

    std::int64_t stepCount() const { return m_step; }
    double time() const { return double(m_step) * m_config.world.dt; }
    double dt() const { return m_config.world.dt; }
    const SimSnapshot& snapshot() const { return m_snapshot; }
    CpgController& controller() { return m_controller; }
    const CpgController& controller() const { return m_controller; }
    const Hexapod& robot() const { return *m_robot; }
    double bodyLength() const { return m_robot->bodyLength(); }
    const SimulationConfig& config() const { return m_config; }
    std::uint64_t seed() const { return m_seed; }
    bool stopped() const { return m_stopped; }
    /// Where the time of step() went (measured on every step; a few steady_clock reads).
    const StepProfile& profile() const { return m_profile; }
    /// Contact joints made in the last step (every substep's, summed).
    int contactCount() const { return m_contactCount; }

private:
    static void nearCallback(void* self, dGeomID a, dGeomID b);
    void readSensors();
    void collide();
    void applyAdhesion();
    void checkHealth();
    void buildArena();
    /// Where and in which posture the robot was last built (a checkpoint rebuilds it so).
    struct RobotBuild {
        double x = 0, y = 0, yawDeg = 0;
        std::array<JointCommand, kLegCount> commands{};
    };
    void buildRobot(double x, double y, double yawDeg);
    void buildRobot(const RobotBuild& b);
    void placeRobotUpright(const Pose& body, bool faceCentre);
    void build();             // the constructor's work after the robot file is read
    void release() noexcept;  // frees whatever build() made (also a partial build)
    void freeThreading() noexcept;
    void replaceThreading();
    void updateSnapshot();

    SimulationConfig m_config;
    std::uint64_t m_seed;
    RobotDescription m_description;
    CpgController m_controller;
    dWorldID m_world = nullptr;
    dThreadingImplementationID m_threading = nullptr;
    dSpaceID m_robotSpace = nullptr;
    dSpaceID m_envSpace = nullptr;
    dJointGroupID m_contacts = nullptr;
    std::vector<dGeomID> m_envGeoms;
    std::vector<dGeomID> m_rays;
    std::unique_ptr<Hexapod> m_robot;
    std::unique_ptr<TorqueLimitRows> m_limitRows;  ///< the robot's motors' rows (physics.torque_limit_rows)
    void worldStep(double h);                      ///< one ODE world step of the stepper chosen
    RobotBuild m_lastBuild;
    int m_substeps = 1;
    std::int64_t m_substepUntil = 0;
    std::int64_t m_step = 0;
    bool m_stopped = false;
    bool m_odeFault = false;  ///< the blow-up was an error inside ODE (its step state is stale)
    std::array<bool, kLegCount> m_footContact{};
    std::array<bool, kLegCount> m_footHeld{};  ///< adhesion pulled the foot this step
    /// ODE's feedback on the feet's contact joints of the current substep (stable addresses:
    /// reserved once, never grown past it); summed into m_footForce after each world step.
    std::vector<std::pair<int, dJointFeedback>> m_feedback;
    std::array<Eigen::Vector3d, kLegCount> m_footForce{};
    void sumFootForces(double weight);
    int m_contactCount = 0;
    double m_softErp = 0, m_softCfm = 0;
    SimSnapshot m_snapshot;
    StepProfile m_profile;
};

}  // namespace hexafly
