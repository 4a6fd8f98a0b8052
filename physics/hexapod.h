// The robot in ODE, built at runtime from a RobotDescription: one body per link (placed at
// its centre of mass), one hinge per joint with a position servo (the hinge's velocity
// motor, torque-limited) and stops, and collision geoms for the shapes. Render nodes are
// never created here: viewers read link poses from the simulation's snapshot.
#pragma once

#include <array>
#include <vector>

#include <ode/ode.h>

#include "core/cpg/legs.h"
#include "core/cpg/primitives.h"
#include "core/io/state_archive.h"
#include "physics/robot_description.h"
#include "physics/world_config.h"

namespace hexafly {

constexpr int kJointChannels = 3 * kLegCount;  ///< L1.coxa, L1.femur, L1.tibia, R1.coxa, ...

/// Controller channel names in channel order.
const std::vector<std::string>& jointChannelNames();

class Hexapod {
public:
    /// Builds the robot with its root link frame at rootPose, in the posture the joint
    /// commands give (clamped to the stops), so that a run starts without a jump.
    Hexapod(const RobotDescription& description, dWorldID world, dSpaceID space, const Pose& rootPose,
            const std::array<JointCommand, kLegCount>& initialCommands, double minPrincipalInertia = 0.0);
    ~Hexapod();
    Hexapod(const Hexapod&) = delete;
    Hexapod& operator=(const Hexapod&) = delete;

    const RobotDescription& description() const { return m_desc; }
    double totalMass() const { return m_totalMass; }
    /// The whole robot's centre of mass, world frame (mm).
    Eigen::Vector3d centreOfMass() const;
    double bodyLength() const { return m_desc.bodyLength; }

    /// World pose of a link's frame (not its centre of mass).
    Pose linkPose(int link) const;
    Pose rootPose() const { return linkPose(0); }
    dBodyID body(int link) const { return m_bodies[link]; }
    int linkCount() const { return int(m_bodies.size()); }
    Eigen::Vector3d rootVelocity() const;
    Eigen::Vector3d rootAngularVelocity() const;

    /// Joint angle in the controller's convention (deg): q + zero_deg.
    double channelAngleDeg(int channel) const;
    /// The last servo target of a channel (deg, controller convention, clamped to the stops).
    double channelTargetDeg(int channel) const { return m_targetDeg[channel]; }

    /// Sets each hinge's motor from the commands (call once per physics step).
    void driveServos(const std::array<JointCommand, kLegCount>& commands, const ServoParams& servo, double dt);

    /// Leg whose foot this geom is, or -1 (geoms carry their tag as ODE user data).
    static int footLegOfGeom(dGeomID g);
    Eigen::Vector3d footPosition(LegId leg) const;
    /// Adds a force (world frame) at the foot's centre to the body that carries the foot.
    void addFootForce(LegId leg, const Eigen::Vector3d& f);

    /// Moves the whole robot rigidly (before stepping, e.g. to stand it on the floor).
    void translate(const Eigen::Vector3d& d);
    /// Joint angle q (rad, description convention) of description joint k.
    double jointAngle(int k) const;
    /// Lowest point of any collision shape (world z), for placing the robot.
    double lowestPoint() const;

    /// A body's state: position, quaternion, linear and angular velocity (what a world step
    /// changes); set back bit for bit.
    using BodyState = std::array<double, 13>;
    BodyState bodyState(int link) const;
    void setBodyState(int link, const BodyState& s);
    dJointID joint(int k) const { return m_joints[std::size_t(k)]; }
    int jointCount() const { return int(m_joints.size()); }

    /// Checkpoint: the servos' memory, every body's position, orientation and velocities, and
    /// the order of the geoms in their space (it decides the order of contacts, hence the bits
    /// of the solution). Loading expects a robot built from the same arguments.
    void saveState(StateWriter& w) const;
    void loadState(StateReader& r);

private:
    std::vector<Pose> initialPosture(const Pose& rootPose, const std::array<JointCommand, kLegCount>& initialCommands);
    void createBodies(const std::vector<Pose>& linkWorld, dWorldID world, dSpaceID space, double minPrincipalInertia);
    void createJoints(const std::vector<Pose>& linkWorld, dWorldID world);
    void findFeet();

    RobotDescription m_desc;
    std::vector<dBodyID> m_bodies;
    std::vector<Pose> m_comInLink;  ///< inertial frame in the link frame, per link
    std::vector<dGeomID> m_geoms;
    std::vector<dJointID> m_joints;                    ///< per description joint
    std::vector<double> m_angleOffset;                 ///< rad: q = ODE hinge angle + offset (built posed)
    std::array<int, kJointChannels> m_channelJoint{};  ///< description joint per channel
    std::array<double, kJointChannels> m_targetDeg{};
    std::array<double, kJointChannels> m_prevTargetRad{};
    bool m_hasPrevTarget = false;
    std::array<dGeomID, kLegCount> m_feet{};
    double m_totalMass = 0;
    std::vector<double> m_linkMass;  ///< mg, per link (body) in description order
};

}  // namespace hexafly
