#include "lab/envs/speed_control_env.h"

#include <cmath>
#include <stdexcept>

#include "lab/runners/blow_up_recovery.h"
#include "lab/runners/learning_experiments.h"
#include "physics/learning_session.h"
#include "physics/simulation.h"

namespace hexafly {

const EnvEvent* EnvStep::lastTrial() const {
    if (events.empty())
        return nullptr;
    const EnvEvent& e = events.back();
    return e.kind == EnvEvent::Kind::Trial || e.kind == EnvEvent::Kind::Stall ? &e : nullptr;
}

SpeedControlEnv::SpeedControlEnv(const ExperimentSpec& spec) : m_spec(spec), m_episode(spec) {
    if (spec.kind != ExperimentKind::Learn)
        throw std::invalid_argument("the speed-control environment runs a learn experiment's protocol (got " +
                                    std::string(experimentName(spec.kind)) + ")");
    spec.validate();
}

SpeedControlEnv::~SpeedControlEnv() = default;
SpeedControlEnv::SpeedControlEnv(SpeedControlEnv&&) noexcept = default;
SpeedControlEnv& SpeedControlEnv::operator=(SpeedControlEnv&&) noexcept = default;

const Simulation& SpeedControlEnv::simulation() const {
    if (!m_sim)
        throw std::logic_error("speed-control environment: reset() it first");
    return *m_sim;
}

const LearningSession& SpeedControlEnv::session() const {
    if (!m_session)
        throw std::logic_error("speed-control environment: reset() it first");
    return *m_session;
}

double SpeedControlEnv::timeS() const {
    return m_sim ? m_sim->time() : 0.0;
}

EnvStep SpeedControlEnv::reset(std::uint64_t seed, const std::optional<ReferenceProfile>& profile) {
    ExperimentSpec e = m_spec;
    e.seed = seed;
    if (profile)
        e.profile = *profile;
    e.validate();
    m_session.reset();  // (the session refers to the simulation it drives)
    m_sim = std::make_unique<Simulation>(e.sim, e.seed);
    m_session = makeLearningSession(e, *m_sim);
    m_session->setExternal(true);
    m_episode = std::move(e);
    m_run = RunSummary{};
    m_steps = std::llround(m_episode.durationS / m_episode.sim.world.dt);
    m_recorded = 0;
    m_over = false;
    return walkToDecision();
}

EnvStep SpeedControlEnv::step(const PhaseIncrement& action) {
    if (!m_session)
        throw std::logic_error("speed-control environment: reset() it before step()");
    if (m_over)
        throw std::logic_error("speed-control environment: the episode is over; reset() it");
    if (!std::isfinite(action.dphi2) || !std::isfinite(action.dphi3))
        throw std::invalid_argument("speed-control environment: the action must be finite (deg)");
    EnvEvent applied;
    applied.kind = EnvEvent::Kind::Applied;
    applied.tS = m_sim->time();
    applied.increment = m_session->applyAction(action);
    applied.phases = m_sim->controller().phases();
    EnvStep out = walkToDecision();
    out.events.insert(out.events.begin(), applied);
    return out;
}

void SpeedControlEnv::collect(EnvStep& out, std::size_t logged, int failed, int stalls, int segment) const {
    const SpeedLearner& l = m_session->learner();
    const auto& log = l.iterations();
    auto trial = [&](EnvEvent::Kind kind, const LearnIteration& it) {
        EnvEvent e;
        e.kind = kind;
        e.tS = it.tS;
        e.speedBlS = it.speedBlS;
        e.refBlS = it.refBlS;
        e.error = it.error;
        e.reward = it.reward;
        e.phases = m_sim->controller().phases();
        if (kind == EnvEvent::Kind::FailedTrial)
            e.increment = {-it.dphi2, -it.dphi3};
        out.events.push_back(e);
    };
    std::size_t k = logged;
    if (l.failedTrials() != failed && k < log.size())
        trial(EnvEvent::Kind::FailedTrial, log[k++]);
    if (m_session->segmentStarted() != segment) {
        EnvEvent e;
        e.kind = EnvEvent::Kind::Restart;
        e.tS = m_sim->time();
        e.phases = m_sim->controller().phases();
        out.events.push_back(e);
    }
    if (l.awaitingAction() && k < log.size())
        trial(l.stalls() != stalls ? EnvEvent::Kind::Stall : EnvEvent::Kind::Trial, log[k]);
}

EnvStep SpeedControlEnv::walkToDecision() {
    EnvStep out;
    const int falls0 = m_session->falls(), discarded0 = m_session->learner().discardedWindows();
    const int events0 = m_session->reflex().events();
    const std::size_t recoveries0 = m_run.recoveries.size();
    auto finish = [&] {
        out.falls = m_session->falls() - falls0;
        out.discardedWindows = m_session->learner().discardedWindows() - discarded0;
        out.avoidanceEvents = m_session->reflex().events() - events0;
        out.recoveries = int(m_run.recoveries.size() - recoveries0);
        m_over = out.truncated || out.terminated;
        return out;
    };
    while (m_sim->stepCount() < m_steps) {
        const RunStep outcome = stepRecovering(m_run, *m_sim, m_recorded, {});
        if (outcome == RunStep::Stop) {
            out.terminated = true;
            return finish();
        }
        if (outcome == RunStep::Skip)
            continue;
        m_recorded = m_sim->stepCount();
        const SpeedLearner& l = m_session->learner();
        const std::size_t logged = l.iterations().size();
        const int failed = l.failedTrials(), stalls = l.stalls(), segment = m_session->segmentStarted();
        m_session->afterStep();
        collect(out, logged, failed, stalls, segment);
        if (m_session->awaitingAction())
            return finish();
    }
    out.truncated = true;
    return finish();
}

}  // namespace hexafly
