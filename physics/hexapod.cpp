#include "physics/hexapod.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/cnn/rotation.h"

namespace hexafly {

namespace {
// Geom user data: 0 for plain robot geoms, 1 + leg index for feet.
void* footTag(int leg) {
    return reinterpret_cast<void*>(static_cast<std::intptr_t>(1 + leg));
}

void toOde(const Eigen::Matrix3d& r, dMatrix3 out) {
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            out[4 * i + j] = r(i, j);
        out[4 * i + 3] = 0;
    }
}

Eigen::Matrix3d fromOde(const dReal* r) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m(i, j) = r[4 * i + j];
    return m;
}

// ODE capsules and cylinders lie along their local z axis, like URDF's cylinder: no rotation needed.
dGeomID createGeom(const Shape& s, dSpaceID space) {
    switch (s.type) {
    case ShapeType::Sphere: return dCreateSphere(space, s.radius);
    case ShapeType::Capsule: return dCreateCapsule(space, s.radius, s.length);
    case ShapeType::Cylinder: return dCreateCylinder(space, s.radius, s.length);
    case ShapeType::Box: return dCreateBox(space, s.size.x(), s.size.y(), s.size.z());
    case ShapeType::Mesh: break;
    }
    return nullptr;
}
}  // namespace

const std::vector<std::string>& jointChannelNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (LegId leg : kAllLegs)
            for (const char* j : {"coxa", "femur", "tibia"})
                n.push_back(std::string(legName(leg)) + "." + j);
        return n;
    }();
    return names;
}

namespace {
double commandOf(const std::array<JointCommand, kLegCount>& cmds, int channel) {
    const JointCommand& jc = cmds[channel / 3];
    return (channel % 3 == 0) ? jc.coxa : (channel % 3 == 1) ? jc.femur : jc.tibia;
}
}  // namespace

Hexapod::Hexapod(const RobotDescription& d, dWorldID world, dSpaceID space, const Pose& rootPose,
                 const std::array<JointCommand, kLegCount>& initialCommands, double minPrincipalInertia)
    : m_desc(d) {
    const std::vector<Pose> linkWorld = initialPosture(rootPose, initialCommands);
    createBodies(linkWorld, world, space, minPrincipalInertia);
    createJoints(linkWorld, world);
    findFeet();
    for (int c = 0; c < kJointChannels; ++c)
        m_targetDeg[c] = radToDeg(m_angleOffset[m_channelJoint[c]]) + d.joints[m_channelJoint[c]].zeroDeg;
}

// Initial joint angles from the commands (joints without a command stay at 0), and every
// link's frame in that posture.
std::vector<Pose> Hexapod::initialPosture(const Pose& rootPose,
                                          const std::array<JointCommand, kLegCount>& initialCommands) {
    const RobotDescription& d = m_desc;
    const auto& channels = jointChannelNames();
    m_angleOffset.assign(d.joints.size(), 0.0);
    for (std::size_t k = 0; k < d.joints.size(); ++k) {
        const auto it = std::find(channels.begin(), channels.end(), d.joints[k].command);
        if (it != channels.end())
            m_angleOffset[k] =
                std::clamp(degToRad(commandOf(initialCommands, int(it - channels.begin())) - d.joints[k].zeroDeg),
                           d.joints[k].lower, d.joints[k].upper);
    }
    // Link frames in that posture, root first (joints are ordered parents before children).
    std::vector<Pose> linkWorld(d.links.size());
    linkWorld[0] = rootPose;
    for (std::size_t k = 0; k < d.joints.size(); ++k) {
        const JointDescription& j = d.joints[k];
        Pose turn;
        turn.rot = Eigen::AngleAxisd(m_angleOffset[k], j.axis).toRotationMatrix();
        linkWorld[d.linkIndex(j.child)] = linkWorld[d.linkIndex(j.parent)] * j.origin * turn;
    }
    return linkWorld;
}

void Hexapod::createBodies(const std::vector<Pose>& linkWorld, dWorldID world, dSpaceID space,
                           double minPrincipalInertia) {
    const RobotDescription& d = m_desc;
    for (std::size_t i = 0; i < d.links.size(); ++i) {
        const LinkDescription& l = d.links[i];
        const Pose com = linkWorld[i] * l.inertialOrigin;
        dBodyID b = dBodyCreate(world);
        dBodySetPosition(b, com.xyz.x(), com.xyz.y(), com.xyz.z());
        dMatrix3 r;
        toOde(com.rot, r);
        dBodySetRotation(b, r);
        Eigen::Matrix3d inertia = l.inertia;
        if (minPrincipalInertia > 0) {
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(inertia);
            const Eigen::Vector3d moments = es.eigenvalues().cwiseMax(minPrincipalInertia);
            inertia = es.eigenvectors() * moments.asDiagonal() * es.eigenvectors().transpose();
        }
        dMass m;
        dMassSetParameters(&m, l.mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1),
                           inertia(0, 2), inertia(1, 2));
        dBodySetMass(b, &m);
        m_totalMass += l.mass;
        m_linkMass.push_back(l.mass);
        m_bodies.push_back(b);
        m_comInLink.push_back(l.inertialOrigin);
        for (const Shape& s : l.collisions) {
            dGeomID g = createGeom(s, space);
            dGeomSetBody(g, b);
            const Pose off = l.inertialOrigin.inverse() * s.origin;  // shape in the body (COM) frame
            dGeomSetOffsetPosition(g, off.xyz.x(), off.xyz.y(), off.xyz.z());
            dMatrix3 gr;
            toOde(off.rot, gr);
            dGeomSetOffsetRotation(g, gr);
            dGeomSetData(g, nullptr);
            m_geoms.push_back(g);
        }
    }
}

void Hexapod::createJoints(const std::vector<Pose>& linkWorld, dWorldID world) {
    const RobotDescription& d = m_desc;
    const auto& channels = jointChannelNames();
    m_channelJoint.fill(-1);
    for (std::size_t k = 0; k < d.joints.size(); ++k) {
        const JointDescription& j = d.joints[k];
        const Pose frame = linkWorld[d.linkIndex(j.child)];
        // ODE's hinge angle grows as body 1 (here the parent) turns about the axis relative to
        // body 2; URDF's q is the child's turn relative to the parent: give ODE the axis reversed.
        const Eigen::Vector3d axis = -(frame.rot * j.axis);
        dJointID h = dJointCreateHinge(world, nullptr);
        dJointAttach(h, m_bodies[d.linkIndex(j.parent)], m_bodies[d.linkIndex(j.child)]);
        dJointSetHingeAnchor(h, frame.xyz.x(), frame.xyz.y(), frame.xyz.z());
        dJointSetHingeAxis(h, axis.x(), axis.y(), axis.z());
        // ODE counts the angle from the posture at creation: shift the stops accordingly.
        dJointSetHingeParam(h, dParamLoStop, j.lower - m_angleOffset[k]);
        dJointSetHingeParam(h, dParamHiStop, j.upper - m_angleOffset[k]);
        dJointSetHingeParam(h, dParamFMax, j.effort);
        dJointSetHingeParam(h, dParamVel, 0.0);
        m_joints.push_back(h);
        const auto it = std::find(channels.begin(), channels.end(), j.command);
        if (it != channels.end())
            m_channelJoint[it - channels.begin()] = int(k);
    }
}

// Feet: the collision shape named "foot" on the link driven by "<leg>.tibia".
void Hexapod::findFeet() {
    const RobotDescription& d = m_desc;
    for (LegId leg : kAllLegs) {
        const int ch = 3 * legIndex(leg) + 2;
        const std::string& tibiaLink = d.joints[m_channelJoint[ch]].child;
        const int li = d.linkIndex(tibiaLink);
        m_feet[legIndex(leg)] = nullptr;
        std::size_t geomIndex = 0;
        for (std::size_t i = 0; i < d.links.size(); ++i)
            for (const Shape& s : d.links[i].collisions) {
                if (int(i) == li && s.name == "foot") {
                    m_feet[legIndex(leg)] = m_geoms[geomIndex];
                    dGeomSetData(m_geoms[geomIndex], footTag(legIndex(leg)));
                }
                ++geomIndex;
            }
        if (!m_feet[legIndex(leg)])
            throw RobotFileError(d.file + ": link '" + tibiaLink + "' (driven by " + legName(leg) +
                                 ".tibia) needs a <collision name=\"foot\"> for the contact sensor");
    }
}

Hexapod::~Hexapod() {
    for (dJointID j : m_joints)
        dJointDestroy(j);
    for (dGeomID g : m_geoms)
        dGeomDestroy(g);
    for (dBodyID b : m_bodies)
        dBodyDestroy(b);
}

Pose Hexapod::linkPose(int link) const {
    const dBodyID b = m_bodies[link];
    const dReal* p = dBodyGetPosition(b);
    Pose com{Eigen::Vector3d(p[0], p[1], p[2]), fromOde(dBodyGetRotation(b))};
    return com * m_comInLink[link].inverse();
}

Eigen::Vector3d Hexapod::rootVelocity() const {
    const dReal* v = dBodyGetLinearVel(m_bodies[0]);
    return {v[0], v[1], v[2]};
}

Eigen::Vector3d Hexapod::rootAngularVelocity() const {
    const dReal* v = dBodyGetAngularVel(m_bodies[0]);
    return {v[0], v[1], v[2]};
}

double Hexapod::jointAngle(int k) const {
    return dJointGetHingeAngle(m_joints[k]) + m_angleOffset[k];
}

double Hexapod::channelAngleDeg(int channel) const {
    const int k = m_channelJoint[channel];
    return radToDeg(jointAngle(k)) + m_desc.joints[k].zeroDeg;
}

void Hexapod::driveServos(const std::array<JointCommand, kLegCount>& commands, const ServoParams& servo, double dt) {
    for (int c = 0; c < kJointChannels; ++c) {
        const JointCommand& jc = commands[c / 3];
        const double cmdDeg = (c % 3 == 0) ? jc.coxa : (c % 3 == 1) ? jc.femur : jc.tibia;
        const int k = m_channelJoint[c];
        const JointDescription& jd = m_desc.joints[k];
        const double target = std::clamp(degToRad(cmdDeg - jd.zeroDeg), jd.lower, jd.upper);
        m_targetDeg[c] = radToDeg(target) + jd.zeroDeg;
        const double q = jointAngle(k);
        double vel = servo.gain * (target - q);
        if (servo.feedForward && m_hasPrevTarget)
            vel += (target - m_prevTargetRad[c]) / dt;
        vel = std::clamp(vel, -jd.velocity, jd.velocity);
        dJointSetHingeParam(m_joints[k], dParamVel, vel);
        dJointSetHingeParam(m_joints[k], dParamFMax, jd.effort * servo.torqueScale);
        const bool soft = servo.compliant == ServoParams::Compliant::All || c % 3 != 0;
        if (servo.damping > 0 && soft)
            dJointSetHingeParam(m_joints[k], dParamCFM, 1.0 / servo.damping);
        m_prevTargetRad[c] = target;
    }
    m_hasPrevTarget = true;
}

int Hexapod::footLegOfGeom(dGeomID g) {
    const auto tag = reinterpret_cast<std::intptr_t>(dGeomGetData(g));
    return tag >= 1 && tag <= kLegCount ? int(tag - 1) : -1;
}

Eigen::Vector3d Hexapod::centreOfMass() const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < m_bodies.size(); ++i) {
        const dReal* p = dBodyGetPosition(m_bodies[i]);  // ODE bodies sit at their centres of mass
        c += m_linkMass[i] * Eigen::Vector3d(p[0], p[1], p[2]);
    }
    return c / m_totalMass;
}

Eigen::Vector3d Hexapod::footPosition(LegId leg) const {
    const dReal* p = dGeomGetPosition(m_feet[legIndex(leg)]);
    return {p[0], p[1], p[2]};
}

void Hexapod::addFootForce(LegId leg, const Eigen::Vector3d& f) {
    const dGeomID g = m_feet[legIndex(leg)];
    const dReal* p = dGeomGetPosition(g);
    dBodyAddForceAtPos(dGeomGetBody(g), f.x(), f.y(), f.z(), p[0], p[1], p[2]);
}

void Hexapod::translate(const Eigen::Vector3d& d) {
    for (dBodyID b : m_bodies) {
        const dReal* p = dBodyGetPosition(b);
        dBodySetPosition(b, p[0] + d.x(), p[1] + d.y(), p[2] + d.z());
    }
}

double Hexapod::lowestPoint() const {
    double lowest = 1e300;
    for (dGeomID g : m_geoms) {
        dReal aabb[6];
        dGeomGetAABB(g, aabb);
        lowest = std::min(lowest, double(aabb[4]));
    }
    return lowest;
}

}  // namespace hexafly

namespace hexafly {

namespace {
// dBodySetQuaternion normalises what it is given, and normalising ODE's own normalised
// quaternion again moves a quarter of them by an ulp: a loaded state would drift from the
// saved one. ODE's getters return pointers to the body's own storage (ODE's manual: "a
// pointer to internal data"), so after the setter has done its bookkeeping (geoms marked
// moved) the saved bits are written there, with the rotation matrix ODE's step derives
// from them (dQtoR, as in dxStepBody). Checked: a state saved and loaded saves the same.
void setQuaternionExactly(dBodyID b, const dReal* q) {
    dBodySetQuaternion(b, q);
    auto* bq = const_cast<dReal*>(dBodyGetQuaternion(b));
    auto* br = const_cast<dReal*>(dBodyGetRotation(b));
    std::copy_n(q, 4, bq);
    dQtoR(bq, br);
    if (!std::equal(q, q + 4, dBodyGetQuaternion(b)))
        throw CheckpointError("this ODE does not let a body's orientation be restored exactly");
}
}  // namespace

Hexapod::BodyState Hexapod::bodyState(int link) const {
    const dBodyID b = m_bodies[std::size_t(link)];
    BodyState s{};
    std::copy_n(dBodyGetPosition(b), 3, s.begin());
    std::copy_n(dBodyGetQuaternion(b), 4, s.begin() + 3);
    std::copy_n(dBodyGetLinearVel(b), 3, s.begin() + 7);
    std::copy_n(dBodyGetAngularVel(b), 3, s.begin() + 10);
    return s;
}

void Hexapod::setBodyState(int link, const BodyState& s) {
    const dBodyID b = m_bodies[std::size_t(link)];
    dBodySetPosition(b, s[0], s[1], s[2]);
    setQuaternionExactly(b, &s[3]);
    dBodySetLinearVel(b, s[7], s[8], s[9]);
    dBodySetAngularVel(b, s[10], s[11], s[12]);
}

void Hexapod::saveState(StateWriter& w) const {
    auto self = const_cast<Hexapod*>(this);  // the writer only reads
    w(self->m_targetDeg, self->m_prevTargetRad, self->m_hasPrevTarget);
    for (int link = 0; link < linkCount(); ++link) {
        BodyState s = bodyState(link);
        w(s);
    }
    std::vector<std::int32_t> order;
    if (!m_geoms.empty()) {
        const dSpaceID space = dGeomGetSpace(m_geoms.front());
        for (int i = 0; i < dSpaceGetNumGeoms(space); ++i) {
            const auto it = std::find(m_geoms.begin(), m_geoms.end(), dSpaceGetGeom(space, i));
            order.push_back(std::int32_t(it - m_geoms.begin()));
        }
    }
    w(order);
}

void Hexapod::loadState(StateReader& r) {
    r(m_targetDeg, m_prevTargetRad, m_hasPrevTarget);
    for (int link = 0; link < linkCount(); ++link) {
        BodyState s{};
        r(s);
        for (double v : s)
            if (!std::isfinite(v))
                throw CheckpointError("the saved state holds a non-finite body state");
        const double qn = s[3] * s[3] + s[4] * s[4] + s[5] * s[5] + s[6] * s[6];
        if (std::fabs(qn - 1.0) > 1e-6)
            throw CheckpointError("the saved state holds an orientation that is not a unit quaternion");
        setBodyState(link, s);
    }
    std::vector<std::int32_t> order;
    r(order);
    if (m_geoms.empty())
        return;
    const dSpaceID space = dGeomGetSpace(m_geoms.front());
    std::vector<bool> seen(m_geoms.size(), false);
    if (order.size() != std::size_t(dSpaceGetNumGeoms(space)))
        throw CheckpointError("the saved state is of another robot (geom count)");
    for (std::int32_t k : order) {
        if (k < 0 || std::size_t(k) >= m_geoms.size() || seen[k])
            throw CheckpointError("the saved state is of another robot (geom order)");
        seen[k] = true;
    }
    // A space adds at the front of its list: adding back to front restores the saved order.
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        dSpaceRemove(space, m_geoms[*it]);
        dSpaceAdd(space, m_geoms[*it]);
    }
}

}  // namespace hexafly
