#include "core/learning/map_agent.h"

#include <cmath>
#include <stdexcept>

#include "core/cnn/rotation.h"

namespace hexafly {

MapAgent::MapAgent(MotorMap* map) : m_map(map) {
    if (!map)
        throw std::invalid_argument("map agent needs a motor map");
    const int dim = map->params().inputDim;
    if (dim != 1 && dim != 2 && dim != 5)
        throw std::invalid_argument(
            "speed learner: the map's input is (e), (e, v_ref) or (e and the phases): input_dim 1, 2 or 5");
}

Eigen::VectorXd MapAgent::input(double error, double ref, const PhasePair& phases) const {
    Eigen::VectorXd v(m_map->params().inputDim);
    v(0) = error;
    if (v.size() == 2)
        v(1) = ref;
    if (v.size() == 5) {
        const double a2 = degToRad(phases.phi2), a3 = degToRad(phases.phi3);
        v(1) = kPhaseInputScale * std::cos(a2);
        v(2) = kPhaseInputScale * std::sin(a2);
        v(3) = kPhaseInputScale * std::cos(a3);
        v(4) = kPhaseInputScale * std::sin(a3);
    }
    return v;
}

void MapAgent::score(LearnIteration& it, bool measured) {
    it.error = it.speedBlS - it.refBlS;
    it.reward = -it.error * it.error;
    if (!m_havePending)
        return;
    it.drf = m_haveReward ? it.reward - m_reward : 0.0;
    it.winner = m_pending.winner;
    it.dphi2 = m_pending.increment(0);
    it.dphi3 = m_pending.increment.size() > 1 ? m_pending.increment(1) : 0.0;
    const double dv = measured ? it.speedBlS - m_lastSpeed : std::numeric_limits<double>::quiet_NaN();
    it.improved = !m_line && m_map->learn(m_pending, m_lastInput, it.drf, dv);
}

PhaseIncrement MapAgent::next(const LearnIteration& it, const PhasePair& phases, bool measured) {
    m_phases = phases;
    m_lastSpeed = measured ? it.speedBlS : std::numeric_limits<double>::quiet_NaN();
    const Eigen::VectorXd in = input(it.error, it.refBlS, phases);
    m_reward = it.reward;
    m_haveReward = true;
    m_lastInput = in;
    if (m_line) {
        const PhaseIncrement inc = m_line->step(it.error, phases);
        m_pending = MotorMap::Action{};
        m_pending.increment = Eigen::Vector2d(inc.dphi2, inc.dphi3);
        m_havePending = true;
        return inc;
    }

    // Next action for the current input (explored while learning, greedy when frozen); its
    // step is scaled by the error confirmed over the map's last confirmWindows trials.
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

std::optional<PhaseIncrement> MapAgent::fail(const LearnIteration& it) {
    if (!m_havePending)
        return std::nullopt;
    if (m_line)
        m_line->undo();
    m_havePending = false;
    return PhaseIncrement{-it.dphi2, -it.dphi3};
}

void MapAgent::restart() {
    m_havePending = false;
    m_haveReward = false;
    m_lastSpeed = std::numeric_limits<double>::quiet_NaN();
    m_recentErrors.clear();
    if (m_line)
        m_line->restart();
}

void MapAgent::setApplied(const PhaseIncrement& applied) {
    if (!m_havePending)
        throw std::logic_error("speed learner: no pending action to replace");
    m_pending.increment(0) = applied.dphi2;
    if (m_pending.increment.size() > 1)
        m_pending.increment(1) = applied.dphi3;
}

}  // namespace hexafly
