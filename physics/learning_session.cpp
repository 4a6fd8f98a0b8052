#include "physics/learning_session.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/cnn/rotation.h"

namespace hexafly {

namespace {
AvoidanceParams withPeriod(AvoidanceParams p, double period) {
    p.stepPeriodS = period;
    return p;
}
}  // namespace

LearningSession::LearningSession(Simulation& sim, MotorMap map, const ReferenceProfile& profile,
                                 const AvoidanceParams& avoidance, double rightingDelayS, bool righting)
    : m_sim(sim), m_map(std::make_unique<MotorMap>(std::move(map))), m_profile(profile),
      m_reflex(withPeriod(avoidance, sim.controller().stepPeriod())), m_rightingDelayS(rightingDelayS),
      m_righting(righting), m_contactMeter(2, sim.controller().stepPeriod()) {
    sim.controller().setStrideChange(avoidance.strideChange);
    m_protocol.stepPeriodS = sim.controller().stepPeriod();
    m_protocol.bodyLengthMm = sim.bodyLength();
    m_mode = m_map->frozen() ? Mode::Frozen : Mode::On;
    m_lastHeadingDeg = sim.snapshot().headingDeg;
    rebuildLearner();
}

void LearningSession::rebuildLearner() {
    m_learner = std::make_unique<SpeedLearner>(m_map.get(), m_protocol, m_profile);
    if (m_gaitLine)
        m_learner->useGaitLine(*m_gaitLine);
    m_learner->setExternal(m_external);
}

void LearningSession::setExternal(bool external) {
    m_external = external;
    rebuildLearner();
}

PhaseIncrement LearningSession::addIncrement(const PhaseIncrement& inc) {
    CpgController& c = m_sim.controller();
    const PhasePair from = c.phases();
    c.addPhaseIncrement(inc);
    if (!m_box.enabled)
        return inc;
    const PhasePair p = c.phases(), q = m_box.reflect(p);
    if (q.phi2 == p.phi2 && q.phi3 == p.phi3)
        return inc;
    c.setPhases(q);
    return {phaseDiffDeg(q.phi2, from.phi2), phaseDiffDeg(q.phi3, from.phi3)};
}

PhaseIncrement LearningSession::applyAction(const PhaseIncrement& inc) {
    if (!m_learner->awaitingAction())
        throw std::logic_error("learning session: no action is awaited");
    const PhaseIncrement applied = addIncrement(inc);
    m_learner->setExternalAction(applied);
    return applied;
}

void LearningSession::useGaitLine(const GaitLineParams& p) {
    m_gaitLine = p;
    rebuildLearner();
}

void LearningSession::setMode(Mode m) {
    m_mode = m;
    m_map->setFrozen(m != Mode::On);
}

void LearningSession::setReference(const ReferenceProfile& p) {
    m_profile = p;
    m_segmentStarts.clear();
    m_segment = -1;
    rebuildLearner();
}

void LearningSession::setStepPeriod(double s) {
    m_sim.controller().setStepPeriod(s);  // (throws on a bad period before anything changed)
    m_protocol.stepPeriodS = s;
    m_learner->setStepPeriod(s);
    m_reflex.setStepPeriod(s);
    m_contactMeter.setPeriod(s);
}

void LearningSession::setSegmentStarts(std::vector<PhasePair> starts) {
    if (!starts.empty() && starts.size() != m_profile.speedsBlS.size())
        throw std::invalid_argument("segment starts: one pair of phases per reference segment");
    m_segmentStarts = std::move(starts);
    m_segment = -1;
}

void LearningSession::applySegmentStart() {
    if (m_segmentStarts.empty())  // (every step: nothing to look up without starts)
        return;
    const int k = m_profile.segmentAt(m_sim.time());
    if (k == m_segment)
        return;
    m_segment = k;
    m_sim.controller().setPhases(m_segmentStarts[std::size_t(k)]);
    m_learner->restart();
}

void LearningSession::setMap(MotorMap map) {
    *m_map = std::move(map);
    m_map->setFrozen(m_mode != Mode::On);
    rebuildLearner();
}

void LearningSession::setPhaseBox(const PhaseBox& box) {
    validatePhaseBox(box);
    m_box = box;
}

void LearningSession::countTurn(const SimSnapshot& s) {
    const double turned = std::remainder(s.headingDeg - m_lastHeadingDeg, 360.0);
    m_lastHeadingDeg = s.headingDeg;
    if (!s.upright)
        return;
    const bool outside = !(s.stabilityMarginMm >= 0);  // (no foot down: -inf, counted here, not in the mean)
    const double margin = std::isfinite(s.stabilityMarginMm) ? s.stabilityMarginMm : 0.0;
    const std::int64_t finite = std::isfinite(s.stabilityMarginMm);
    const double h = degToRad(s.headingDeg);
    double sideways = 0, vertical = 0;
    for (const Eigen::Vector3d& f : s.footForce) {
        sideways += std::fabs(-std::sin(h) * f.x() + std::cos(h) * f.y());
        vertical += std::max(0.0, f.z());
    }
    if (m_side == 1 || m_side == -1) {
        m_turns.turningS += m_sim.dt();
        if (std::fabs(turned) < 20.0)  // (a robot put back on its feet jumps; no step turns that far)
            m_turns.turnedDeg += m_side * turned;
        m_turns.turnMarginSumMm += margin;
        if (finite)
            m_turns.turnMarginMinMm = std::min(m_turns.turnMarginMinMm, margin);
        ++m_turns.turnSteps;
        m_turns.turnMarginSteps += finite;
        m_turns.turnSidewaysForce += sideways;
        m_turns.turnVerticalForce += vertical;
        m_turns.turnStepsOutside += outside;
    } else if (m_side == 0) {
        m_turns.walkMarginSumMm += margin;
        ++m_turns.walkSteps;
        m_turns.walkMarginSteps += finite;
        m_turns.walkSidewaysForce += sideways;
        m_turns.walkVerticalForce += vertical;
        m_turns.walkStepsOutside += outside;
    }
}

bool LearningSession::afterStep() {
    const std::size_t before = m_learner->iterations().size();  // (a failed trial is an iteration too)
    // A robot on its back for a while is put back on its feet where it lies. By the paper's
    // protocol the learner still sees the time lost (no inhibition), so a gait that falls is
    // punished. With fallFailsTrial no window is measured while the robot is tipped over, and
    // a fall (on its back for the righting delay) fails the trial: its increment is undone.
    const bool fallFails = m_map->params().fallFailsTrial && m_mode != Mode::Off;
    if (m_side != 0)
        m_lastTurnS = m_sim.time();
    if (!m_sim.snapshot().upright) {
        if (m_fallenSince < 0) {
            m_fallenSince = m_sim.time();
            m_tipNearTurn = m_sim.time() - m_lastTurnS <= 0.5;
        } else if (!m_fallCounted && m_sim.time() - m_fallenSince >= m_rightingDelayS) {
            if (fallFails)
                if (const auto undo = m_learner->failTrial(m_sim.time()))
                    m_sim.controller().addPhaseIncrement(*undo);
            ++m_falls;
            m_fallsTurning += m_tipNearTurn;
            if (m_righting) {
                m_sim.rightRobot();
                m_contactMeter.reset();  // (the feet start stepping again from where they are put)
                m_fallenSince = -1;
            } else {
                m_fallCounted = true;
            }
        }
    } else {
        m_fallenSince = -1;
        m_fallCounted = false;
    }
    const SimSnapshot& s = m_sim.snapshot();
    // Rays are ordered as SensorConfig::rayAnglesDeg: -20 (right), 0 (front), +20 (left).
    const auto& r = s.rayDistance;
    int side = r.size() >= 3 ? m_reflex.update(s.time, r[2], r[1], r[0]) : 0;
    if (m_side == 0 && side != 0)
        m_escapesAtTurnStart = m_reflex.escapes();
    if (side != 0 && m_reflex.params().wedgeLift && m_reflex.escapes() - m_escapesAtTurnStart >= 2) {
        // Turning either way is blocked: the robot is wedged. Lift it, face it to the centre.
        m_sim.rightRobot(true);
        m_reflex.cancel();
        ++m_rescues;
        side = 0;
    }
    if (side != m_side) {
        const double inner = m_reflex.params().innerStride, outer = m_reflex.params().outerStride;
        for (LegId leg : kAllLegs) {
            const bool innerSide = (side == 1 && isLeftLeg(leg)) || (side == -1 && !isLeftLeg(leg));
            m_sim.controller().setStrideFactor(leg, side == AvoidanceReflex::kBackUp ? -1.0
                                                    : innerSide                      ? inner
                                                    : side != 0                      ? outer
                                                                                     : 1.0);
        }
        m_side = side;
    }
    countTurn(s);
    m_contactMeter.update(s.time, s.footContact);
    m_contactTally.add(m_sim.dt(), s.upright ? m_contactMeter.reading() : std::nullopt, m_sim.controller().phases());
    if (m_mode == Mode::Off)
        return false;
    applySegmentStart();
    m_learner->setPhases(m_sim.controller().phases());
    const bool down = fallFails && !s.upright;
    if (const auto inc = m_learner->update(s.time, s.body.xyz.head<2>(), m_reflex.active() || down)) {
        const PhaseIncrement applied = addIncrement(*inc);
        // The map learns the increment that was applied, not the one that left the box.
        if (applied.dphi2 != inc->dphi2 || applied.dphi3 != inc->dphi3)
            m_learner->setAppliedIncrement(applied);
    }
    return m_learner->iterations().size() != before;
}

}  // namespace hexafly
