// Simulation's contacts (split from simulation.cpp): the near callback that turns ODE's
// collisions into contact joints (soft ERP/CFM, the friction pyramid turned along the slip,
// the feet's force feedback, which feet touch the floor), the adhesion of held feet, and the
// feet's summed contact forces for the snapshot.
#include <Eigen/Geometry>

#include "physics/friction_basis.h"
#include "physics/simulation.h"

namespace hexafly {

namespace {
Eigen::Vector3d pointVelocity(dBodyID b, const dReal* p) {
    dVector3 v{0, 0, 0, 0};
    if (b)
        dBodyGetPointVel(b, p[0], p[1], p[2], v);
    return {v[0], v[1], v[2]};
}

/// Turns the friction pyramid of a sliding contact so that its first direction lies along the
/// slip (ContactParams::Pyramid).
void alignFrictionWithSlip(dContact& c, dBodyID a, dBodyID b, const ContactParams& cp) {
    const Eigen::Vector3d n(c.geom.normal[0], c.geom.normal[1], c.geom.normal[2]);
    const auto dir = slipDirection(n, pointVelocity(a, c.geom.pos) - pointVelocity(b, c.geom.pos), cp.slidingSpeed);
    if (!dir)
        return;  // sticking: the default basis
    for (int k = 0; k < 3; ++k)
        c.fdir1[k] = (*dir)[k];
    c.surface.mode |= dContactFDir1;
    if (cp.pyramid == ContactParams::Pyramid::SlipCone) {
        c.surface.mode |= dContactMu2;
        c.surface.mu2 = 0;
    }
}
}  // namespace

void Simulation::nearCallback(void* self, dGeomID a, dGeomID b) {
    auto* sim = static_cast<Simulation*>(self);
    const ContactParams& cp = sim->m_config.world.contact;
    dContact contacts[16];
    const int n = dCollide(a, b, cp.maxContactsPerPair, &contacts[0].geom, sizeof(dContact));
    if (n == 0)
        return;
    const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    for (int i = 0; i < n; ++i) {
        dContact& c = contacts[i];
        if (cp.frictionForceLimit > 0) {
            c.surface.mode = dContactSoftERP | dContactSoftCFM;
            c.surface.mu = cp.frictionForceLimit;
        } else {
            c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
            c.surface.mu = cp.friction;
        }
        if (cp.pyramid != ContactParams::Pyramid::WorldAxes)
            alignFrictionWithSlip(c, ba, bb, cp);
        if (cp.slip > 0) {
            c.surface.mode |= dContactSlip1 | dContactSlip2;
            c.surface.slip1 = c.surface.slip2 = cp.slip;
        }
        c.surface.soft_erp = sim->m_softErp;
        c.surface.soft_cfm = sim->m_softCfm;
        dJointID j = dJointCreateContact(sim->m_world, sim->m_contacts, &c);
        dJointAttach(j, ba, bb);
        // The force on a foot, for the snapshot only (the leg's index + kLegCount: the foot is
        // body 2 of the joint).
        const int footA = Hexapod::footLegOfGeom(a), footB = Hexapod::footLegOfGeom(b);
        const int foot = footA >= 0 ? footA : footB >= 0 ? footB + kLegCount : -1;
        if (foot >= 0 && sim->m_feedback.size() < sim->m_feedback.capacity()) {
            sim->m_feedback.push_back({foot, dJointFeedback{}});
            dJointSetFeedback(j, &sim->m_feedback.back().second);
        }
    }
    sim->m_contactCount += n;
    // Ground contact (the stepping diagram, and where adhesion acts) is a foot on the floor;
    // a foot pushing against a wall or an obstacle's side collides but does not count.
    const dGeomID floor = sim->m_envGeoms.front();
    if (a == floor || b == floor) {
        const int leg = Hexapod::footLegOfGeom(a == floor ? b : a);
        if (leg >= 0)
            sim->m_footContact[leg] = true;
    }
}

void Simulation::collide() {
    m_footContact.fill(false);
    m_contactCount = 0;
    m_feedback.clear();
    if (m_feedback.capacity() == 0)
        m_feedback.reserve(std::size_t(kLegCount) * 16);
    dSpaceCollide2(reinterpret_cast<dGeomID>(m_robotSpace), reinterpret_cast<dGeomID>(m_envSpace), this,
                   &Simulation::nearCallback);
}

void Simulation::applyAdhesion() {
    const AdhesionParams& a = m_config.world.adhesion;
    m_footHeld.fill(false);
    if (!a.enabled)
        return;
    for (LegId leg : kAllLegs) {
        const int j = legIndex(leg);
        const bool held = a.when == AdhesionParams::When::Stance
                              ? m_controller.output().stance[j]
                              : m_controller.output().signals[j].c2 > 0.0;  // power stroke
        if (m_footContact[j] && held) {
            m_robot->addFootForce(leg, Eigen::Vector3d(0, 0, -a.force));
            m_footHeld[j] = true;
        }
    }
}

void Simulation::sumFootForces(double weight) {
    for (const auto& [code, fb] : m_feedback) {
        const bool second = code >= kLegCount;
        const dReal* f = second ? fb.f2 : fb.f1;
        m_footForce[std::size_t(second ? code - kLegCount : code)] += weight * Eigen::Vector3d(f[0], f[1], f[2]);
    }
    m_feedback.clear();  // the joints go with the group; their feedback must not be read again
}

}  // namespace hexafly
