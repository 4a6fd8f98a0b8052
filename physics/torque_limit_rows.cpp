#include "physics/torque_limit_rows.h"

#include <cmath>

#include "physics/hexapod.h"

namespace hexafly {

namespace {
constexpr double kMargin = 0.95;
}  // namespace

TorqueLimitRows::TorqueLimitRows(Hexapod& robot, const ServoParams& servo)
    : m_robot(robot), m_servo(servo), m_checked(servo.limitRows == ServoParams::LimitRows::WhenReached) {
    if (!m_checked)
        return;
    m_feedback.resize(std::size_t(robot.jointCount()));
    for (int k = 0; k < robot.jointCount(); ++k)
        dJointSetFeedback(robot.joint(k), &m_feedback[std::size_t(k)]);
    m_saved.resize(std::size_t(robot.linkCount()));
}

double TorqueLimitRows::limit(int k) const {
    return m_robot.description().joints[std::size_t(k)].effort * m_servo.torqueScale;
}

void TorqueLimitRows::setBounds(bool bounded) {
    for (int k = 0; k < m_robot.jointCount(); ++k)
        dJointSetHingeParam(m_robot.joint(k), dParamFMax, bounded ? limit(k) : dInfinity);
}

void TorqueLimitRows::beforeStep() {
    for (int link = 0; link < m_robot.linkCount(); ++link)
        m_saved[std::size_t(link)] = m_robot.bodyState(link);
    setBounds(false);
}

bool TorqueLimitRows::withinLimits() const {
    // The motor's torque is the joint's couple about its axis: the torque on body 1 about the
    // anchor (ODE's t1 is about the body's centre of mass, so the anchor force's moment is taken
    // off); the hinge's other rows hold only the two perpendicular axes. The solve used the
    // poses before the step and this reads them after it (a link turns a degree or two in a
    // step), so a torque within 5 % of its limit counts as reaching it: solved again bounded,
    // which is merely slower. (So does a stop at its limit, whose torque adds in.)
    for (int k = 0; k < m_robot.jointCount(); ++k) {
        const dJointID j = m_robot.joint(k);
        const dJointFeedback& fb = m_feedback[std::size_t(k)];
        dVector3 anchor, axis;
        dJointGetHingeAnchor(j, anchor);
        dJointGetHingeAxis(j, axis);
        const dReal* com = dBodyGetPosition(dJointGetBody(j, 0));
        const double r[3] = {anchor[0] - com[0], anchor[1] - com[1], anchor[2] - com[2]};
        const double couple[3] = {fb.t1[0] - (r[1] * fb.f1[2] - r[2] * fb.f1[1]),
                                  fb.t1[1] - (r[2] * fb.f1[0] - r[0] * fb.f1[2]),
                                  fb.t1[2] - (r[0] * fb.f1[1] - r[1] * fb.f1[0])};
        const double torque = couple[0] * axis[0] + couple[1] * axis[1] + couple[2] * axis[2];
        if (!(std::fabs(torque) < kMargin * limit(k)))  // (a NaN is not within either)
            return false;
    }
    return true;
}

bool TorqueLimitRows::acceptStep() {
    const bool within = withinLimits();
    setBounds(true);
    if (!within)
        for (int link = 0; link < m_robot.linkCount(); ++link)
            m_robot.setBodyState(link, m_saved[std::size_t(link)]);
    return within;
}

}  // namespace hexafly
