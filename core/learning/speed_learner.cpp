#include "core/learning/speed_learner.h"

#include <cmath>
#include <stdexcept>

#include "core/cnn/rotation.h"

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
    : m_map(map), m_protocol(protocol), m_profile(profile) {
    if (!map)
        throw std::invalid_argument("speed learner needs a motor map");
    if (protocol.stepPeriodS <= 0 || protocol.settleCycles < 0 || protocol.measureCycles < 1 ||
        protocol.bodyLengthMm <= 0)
        throw std::invalid_argument("speed protocol: period and body length > 0, measure cycles >= 1");
    if (profile.startsS.size() != profile.speedsBlS.size() || profile.startsS.empty())
        throw std::invalid_argument("reference profile: one speed per segment start");
    const int dim = map->params().inputDim;
    if (dim != 1 && dim != 2 && dim != 5)
        throw std::invalid_argument(
            "speed learner: the map's input is (e), (e, v_ref) or (e and the phases): input_dim 1, 2 or 5");
}

Eigen::VectorXd SpeedLearner::input(double error, double ref) const {
    Eigen::VectorXd v(m_map->params().inputDim);
    v(0) = error;
    if (v.size() == 2)
        v(1) = ref;
    if (v.size() == 5) {
        const double a2 = degToRad(m_phases.phi2), a3 = degToRad(m_phases.phi3);
        v(1) = kPhaseInputScale * std::cos(a2);
        v(2) = kPhaseInputScale * std::sin(a2);
        v(3) = kPhaseInputScale * std::cos(a3);
        v(4) = kPhaseInputScale * std::sin(a3);
    }
    return v;
}

void SpeedLearner::startWindow(double t) {
    m_inWindow = true;
    m_measuring = false;
    m_settleEnd = t + m_protocol.settleCycles * m_protocol.stepPeriodS;
    m_measureEnd = m_settleEnd + m_protocol.measureCycles * m_protocol.stepPeriodS;
}

std::optional<PhaseIncrement> SpeedLearner::update(double t, const Eigen::Vector2d& pos, bool inhibited) {
    const double eps = 1e-9;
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
    const PhaseIncrement inc = evaluate(t, (pos - m_start).norm() / duration / m_protocol.bodyLengthMm);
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
    it.error = it.speedBlS - it.refBlS;
    it.reward = -it.error * it.error;
    if (m_havePending) {
        it.drf = m_haveReward ? it.reward - m_reward : 0.0;
        it.winner = m_pending.winner;
        it.dphi2 = m_pending.increment(0);
        it.dphi3 = m_pending.increment.size() > 1 ? m_pending.increment(1) : 0.0;
        const double dv = measured ? speedBlS - m_lastSpeed : std::numeric_limits<double>::quiet_NaN();
        it.improved = !m_line && m_map->learn(m_pending, m_lastInput, it.drf, dv);
    }
    m_log.push_back(it);
    return m_log.back();
}

PhaseIncrement SpeedLearner::evaluate(double t, double speedBlS, bool measured) {
    const LearnIteration it = score(t, speedBlS, measured);
    m_lastSpeed = measured ? speedBlS : std::numeric_limits<double>::quiet_NaN();
    const Eigen::VectorXd in = input(it.error, it.refBlS);
    m_reward = it.reward;
    m_haveReward = true;
    m_lastInput = in;
    if (m_line) {
        const PhaseIncrement inc = m_line->step(it.error, m_phases);
        m_pending = MotorMap::Action{};
        m_pending.increment = Eigen::Vector2d(inc.dphi2, inc.dphi3);
        m_havePending = true;
        return inc;
    }

    // Next action for the current input (explored while learning, greedy when frozen); its
    // step is scaled by the error confirmed over the map's last confirmWindows windows.
    m_recentErrors.push_back(it.error);
    if (int(m_recentErrors.size()) > m_map->params().confirmWindows)
        m_recentErrors.erase(m_recentErrors.begin());
    double stepError = it.error;
    for (double e : m_recentErrors)
        if (std::fabs(e) < std::fabs(stepError))
            stepError = std::copysign(std::fabs(e), it.error);
    m_pending = m_map->propose(in, stepError);
    m_havePending = true;
    PhaseIncrement inc;
    inc.dphi2 = m_pending.increment(0);
    inc.dphi3 = m_pending.increment.size() > 1 ? m_pending.increment(1) : 0.0;
    return inc;
}

std::optional<PhaseIncrement> SpeedLearner::failTrial(double t) {
    m_inWindow = false;
    m_measuring = false;
    if (!m_havePending)
        return std::nullopt;
    ++m_failed;
    if (m_line)
        m_line->undo();
    const LearnIteration& it = score(t, 0.0, false);  // the baseline stays the last valid reward
    m_havePending = false;
    return PhaseIncrement{-it.dphi2, -it.dphi3};
}

void SpeedLearner::restart() {
    m_inWindow = false;
    m_measuring = false;
    m_wasInhibited = false;
    m_havePending = false;
    m_haveReward = false;
    m_lastSpeed = std::numeric_limits<double>::quiet_NaN();
    m_recentErrors.clear();
    m_lostInARow = 0;
    if (m_line)
        m_line->restart();
}

void SpeedLearner::setStepPeriod(double s) {
    if (!(s > 0))
        throw std::invalid_argument("speed learner: the stepping period must be > 0 s");
    m_protocol.stepPeriodS = s;
    restart();
}

void SpeedLearner::setAppliedIncrement(const PhaseIncrement& applied) {
    if (!m_havePending)
        throw std::logic_error("speed learner: no pending action to replace");
    m_pending.increment(0) = applied.dphi2;
    if (m_pending.increment.size() > 1)
        m_pending.increment(1) = applied.dphi3;
}

}  // namespace hexafly
