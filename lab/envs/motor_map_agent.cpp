#include "lab/envs/motor_map_agent.h"

#include "lab/runners/learning_experiments.h"

namespace hexafly {

MotorMapAgent::MotorMapAgent(const ExperimentSpec& spec)
    : m_map(std::make_unique<MotorMap>(initialMotorMap(spec))), m_agent(std::make_unique<MapAgent>(m_map.get())) {
    if (spec.control == SpeedControl::GaitLine)
        m_agent->useGaitLine(spec.gaitLine);
}

MotorMapAgent::MotorMapAgent(MotorMapAgent&&) noexcept = default;
MotorMapAgent& MotorMapAgent::operator=(MotorMapAgent&&) noexcept = default;
MotorMapAgent::~MotorMapAgent() = default;

LearnIteration MotorMapAgent::scored(const EnvEvent& e, bool measured) {
    LearnIteration it;
    it.index = int(m_log.size());
    it.tS = e.tS;
    it.speedBlS = e.speedBlS;
    it.refBlS = e.refBlS;
    m_agent->score(it, measured);
    m_log.push_back(it);
    return it;
}

std::optional<PhaseIncrement> MotorMapAgent::observe(const std::vector<EnvEvent>& events) {
    std::optional<PhaseIncrement> next;
    for (const EnvEvent& e : events) {
        next.reset();
        switch (e.kind) {
        case EnvEvent::Kind::Applied:
            if (m_agent->hasPending())
                m_agent->setApplied(e.increment);
            break;
        case EnvEvent::Kind::FailedTrial: m_agent->fail(scored(e, false)); break;
        case EnvEvent::Kind::Restart: m_agent->restart(); break;
        case EnvEvent::Kind::Trial:
        case EnvEvent::Kind::Stall: {
            const bool measured = e.kind == EnvEvent::Kind::Trial;
            next = m_agent->next(scored(e, measured), e.phases, measured);
            break;
        }
        }
    }
    return next;
}

}  // namespace hexafly
