#include "core/learning/speed_learner.h"

#include <cmath>
#include <stdexcept>

namespace hexafly {

double ReferenceProfile::at(double t) const {
    return speedsBlS.empty() ? 0.0 : speedsBlS[std::size_t(segmentAt(t))];
}

int ReferenceProfile::segmentAt(double t) const {
    int k = 0;
    for (std::size_t i = 0; i < startsS.size() && i < speedsBlS.size(); ++i)
        if (t >= startsS[i])
            k = int(i);
    return k;
}

SpeedLearner::SpeedLearner(MotorMap* map, const SpeedProtocol& protocol, const ReferenceProfile& profile)
    : m_map(map), m_agent(map), m_protocol(protocol), m_profile(profile) {
    if (protocol.stepPeriodS <= 0 || protocol.settleCycles < 0 || protocol.measureCycles < 1 ||
        protocol.bodyLengthMm <= 0)
        throw std::invalid_argument("speed protocol: period and body length > 0, measure cycles >= 1");
    if (profile.startsS.size() != profile.speedsBlS.size() || profile.startsS.empty())
        throw std::invalid_argument("reference profile: one speed per segment start");
}

void SpeedLearner::startWindow(double t) {
    m_inWindow = true;
    m_measuring = false;
    m_settleEnd = t + m_protocol.settleCycles * m_protocol.stepPeriodS;
    m_measureEnd = m_settleEnd + m_protocol.measureCycles * m_protocol.stepPeriodS;
}

std::optional<PhaseIncrement> SpeedLearner::update(double t, const Eigen::Vector2d& pos, bool inhibited) {
    const double eps = 1e-9;
    if (m_awaiting)
        throw std::logic_error("speed learner: a trial ended and its next action was not reported");
    if (inhibited) {
        const bool lost = m_inWindow && !m_wasInhibited;
        m_inWindow = false;
        m_wasInhibited = true;
        if (!lost)
            return std::nullopt;
        ++m_discarded;  // the reflex interrupted this window: its measurement is lost
        const int stall = m_map->params().stallWindows;
        if (stall == 0 || ++m_lostInARow <= stall)
            return std::nullopt;
        ++m_stalls;  // no clean window for a long time: the gait gets nowhere, count it as 0 BL/s
        return evaluate(t, 0.0, false);
    }
    if (m_wasInhibited || !m_inWindow) {
        m_wasInhibited = false;
        startWindow(t);  // redo settle + measure from scratch (docs/MODEL.md §6)
    }
    if (!m_measuring && t >= m_settleEnd - eps) {
        m_measuring = true;
        m_start = pos;
    }
    if (!(m_measuring && t >= m_measureEnd - eps))
        return std::nullopt;

    // A window is complete: evaluate it.
    const double duration = m_protocol.measureCycles * m_protocol.stepPeriodS;
    const auto inc = evaluate(t, (pos - m_start).norm() / duration / m_protocol.bodyLengthMm);
    startWindow(t);
    return inc;
}

const LearnIteration& SpeedLearner::score(double t, double speedBlS, bool measured) {
    m_lostInARow = 0;
    LearnIteration it;
    it.index = int(m_log.size());
    it.tS = t;
    it.speedBlS = speedBlS;
    it.refBlS = m_profile.at(t);
    if (m_external) {
        it.error = it.speedBlS - it.refBlS;
        it.reward = -it.error * it.error;
        if (m_haveApplied) {
            it.dphi2 = m_applied.dphi2;
            it.dphi3 = m_applied.dphi3;
        }
    } else {
        m_agent.score(it, measured);
    }
    m_log.push_back(it);
    return m_log.back();
}

std::optional<PhaseIncrement> SpeedLearner::evaluate(double t, double speedBlS, bool measured) {
    const LearnIteration it = score(t, speedBlS, measured);
    if (m_external) {
        m_awaiting = true;
        return std::nullopt;
    }
    return m_agent.next(it, m_agent.m_phases, measured);
}

std::optional<PhaseIncrement> SpeedLearner::failTrial(double t) {
    m_inWindow = false;
    m_measuring = false;
    if (m_external ? !m_haveApplied : !m_agent.hasPending())
        return std::nullopt;
    ++m_failed;
    const LearnIteration& it = score(t, 0.0, false);  // the baseline stays the last valid reward
    if (m_external) {
        m_haveApplied = false;
        return PhaseIncrement{-it.dphi2, -it.dphi3};
    }
    return m_agent.fail(it);
}

void SpeedLearner::restart() {
    m_inWindow = false;
    m_measuring = false;
    m_wasInhibited = false;
    m_lostInARow = 0;
    m_haveApplied = false;
    m_agent.restart();
}

void SpeedLearner::setStepPeriod(double s) {
    if (!(s > 0))
        throw std::invalid_argument("speed learner: the stepping period must be > 0 s");
    m_protocol.stepPeriodS = s;
    restart();
}

void SpeedLearner::setAppliedIncrement(const PhaseIncrement& applied) {
    if (m_external)
        setExternalAction(applied);
    else
        m_agent.setApplied(applied);
}

void SpeedLearner::setExternalAction(const PhaseIncrement& applied) {
    if (!m_external)
        throw std::logic_error("speed learner: an external action for a learner that decides itself");
    m_applied = applied;
    m_haveApplied = true;
    m_awaiting = false;
}

}  // namespace hexafly
