// The paper's speed-control task as an environment (docs/USER_GUIDE.md "Python", the
// environment): one step is one trial of the learning protocol. The caller's action (the phase
// increments dphi2, dphi3) is applied, reflected into the phase box where one is set; the robot
// settles one stepping cycle and is measured over the next two, exactly as in `learn`, whose
// session (the avoidance reflex, righting a fallen robot, a fall failing the trial, the
// reference segments) the environment runs with the decisions left to the caller.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/cpg/gait.h"
#include "core/learning/speed_learner.h"
#include "lab/registry/experiment_spec.h"
#include "lab/runners/run_summary.h"

namespace hexafly {

class Simulation;
class LearningSession;

/// What happened during one environment step, in the order it happened.
struct EnvEvent {
    enum class Kind {
        Applied,      ///< the action as applied (after the phase box): `increment`
        Trial,        ///< a measured trial ended: the next action is due
        Stall,        ///< a trial counted at 0 BL/s after too many windows lost to the reflex
        FailedTrial,  ///< the robot fell: the trial counted at 0 BL/s, `increment` undone
        Restart,      ///< a reference segment set the phases anew: nothing to compare with
    };
    Kind kind = Kind::Trial;
    double tS = 0;
    double speedBlS = 0, refBlS = 0, error = 0, reward = 0;  ///< trials
    PhasePair phases{};                                      ///< the phases after the event
    PhaseIncrement increment{};                              ///< Applied, FailedTrial
};

struct EnvStep {
    std::vector<EnvEvent> events;
    bool truncated = false;   ///< the episode's duration ran out
    bool terminated = false;  ///< blow-ups kept coming (the robot could not be recovered)
    int falls = 0, discardedWindows = 0, avoidanceEvents = 0, recoveries = 0;  ///< during the step
    /// The trial the step ended with (Trial or Stall; nullptr when it ended without one).
    const EnvEvent* lastTrial() const;
};

class SpeedControlEnv {
public:
    /// spec: a learn run's (its model, robot, reflex, box, duration; the map is the caller's).
    /// Throws ParamError or std::invalid_argument.
    explicit SpeedControlEnv(const ExperimentSpec& spec);
    ~SpeedControlEnv();
    SpeedControlEnv(SpeedControlEnv&&) noexcept;
    SpeedControlEnv& operator=(SpeedControlEnv&&) noexcept;

    /// A new episode: the robot built from the seed, walking to the end of its first trial
    /// (its events returned). profile: the episode's reference (default: the spec's).
    EnvStep reset(std::uint64_t seed, const std::optional<ReferenceProfile>& profile = {});
    /// Applies the action and walks to the end of the next trial. Throws std::logic_error
    /// before a reset and after the episode ended.
    EnvStep step(const PhaseIncrement& action);

    bool episodeOver() const { return m_over; }
    const ExperimentSpec& spec() const { return m_spec; }
    /// The episode's spec (its seed and reference); valid after reset().
    const ExperimentSpec& episodeSpec() const { return m_episode; }
    const Simulation& simulation() const;
    const LearningSession& session() const;
    double timeS() const;

private:
    EnvStep walkToDecision();
    void collect(EnvStep& out, std::size_t logged, int failed, int stalls, int segment) const;

    ExperimentSpec m_spec, m_episode;
    std::unique_ptr<Simulation> m_sim;
    std::unique_ptr<LearningSession> m_session;
    RunSummary m_run;
    std::int64_t m_steps = 0, m_recorded = 0;
    bool m_over = true;
};

}  // namespace hexafly
