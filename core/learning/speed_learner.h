// The speed-learning protocol (paper §5.4; docs/MODEL.md §6) around a MotorMap, independent of
// the plant: after every phase change settle one stepping cycle, then measure the body's
// planar displacement over the next two; the error e = v - v_ref is the map's input, the
// reward R = -e^2, and the map learns from DRF = R(after) - R(before). Windows interrupted by
// the avoidance reflex are discarded; the next valid window is compared with the last valid R.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/cpg/gait.h"
#include "core/io/state_archive.h"
#include "core/learning/gait_line_controller.h"
#include "core/learning/map_agent.h"
#include "core/learning/motor_map.h"

namespace hexafly {

/// The reference speed of the paper's learning experiments (Figs. 5.4-5.7), BL/s.
inline constexpr double kPaperReferenceBlS = 0.57;
/// A piecewise-constant reference speed: segment k holds speeds[k] from starts[k] (s) on.
struct ReferenceProfile {
    std::vector<double> startsS{0.0};
    std::vector<double> speedsBlS{kPaperReferenceBlS};
    double at(double t) const;
    /// The segment holding time t (0 before the first start).
    int segmentAt(double t) const;
    static ReferenceProfile constant(double v) { return {{0.0}, {v}}; }
};

struct SpeedProtocol {
    double stepPeriodS = 1.5;   ///< s
    int settleCycles = 1;       ///< cycles after a phase change before measuring [paper]
    int measureCycles = 2;      ///< cycles measured [paper]
    double bodyLengthMm = 2.5;  ///< speed unit
};

class SpeedLearner {
public:
    SpeedLearner(MotorMap* map, const SpeedProtocol& protocol, const ReferenceProfile& profile);

    /// Call after every simulation step with the body's planar position (mm). inhibited: the
    /// avoidance reflex is turning the robot. Returns the phase increment to apply now, when a
    /// learning step (or, with frozen weights, a control step) starts a new window.
    std::optional<PhaseIncrement> update(double tS, const Eigen::Vector2d& positionMm, bool inhibited);

    /// The robot fell during the current trial (MotorMapParams::fallFailsTrial): the trial
    /// failed. It is logged at 0 BL/s, the map learns from it against the last valid reward
    /// (which stays the baseline), and the increment that led to it is returned, negated, for
    /// the plant to undo; no step is proposed until a valid window from the restored phases.
    /// Call once per fall (LearningSession does, when it rights the robot), and report a robot
    /// that is tipped over as inhibited (no window is measured on its back). nullopt: no action
    /// was pending (nothing to undo; the window is dropped).
    std::optional<PhaseIncrement> failTrial(double tS);

    /// The plant's phases were set anew (e.g. a learning segment that starts from another
    /// gait): the window under way and the action it measures are dropped, and the next
    /// window is a first one again (no reward to compare with, nothing learned from it).
    void restart();
    /// A new stepping period (a live change): the windows follow it, and the speed the robot
    /// walks changes with it, so the window under way is dropped as by restart(): no reward is
    /// compared across two periods.
    void setStepPeriod(double s);
    const SpeedProtocol& protocol() const { return m_protocol; }

    /// The increment the plant actually applied in place of the one update() returned (e.g.
    /// after a phase box reflected it): the map learns, and the log records, the applied one.
    void setAppliedIncrement(const PhaseIncrement& applied);
    /// The plant's current phases (deg), for a map whose input includes them (input_dim 5:
    /// e, then s cos phi2, s sin phi2, s cos phi3, s sin phi3 with s = kPhaseInputScale).
    void setPhases(const PhasePair& p) { m_agent.m_phases = p; }
    /// The baseline without learning: the gait line's integral law (learning/gait_line_controller.h)
    /// proposes the increments instead of the map, which neither acts nor learns. Call before
    /// the first update(); the plant must report its phases (setPhases) every step.
    void useGaitLine(const GaitLineParams& p) { m_agent.useGaitLine(p); }
    const GaitLineController* gaitLine() const { return m_agent.gaitLine(); }

    /// Decisions from outside (an environment's agent): the map neither learns nor proposes;
    /// a completed trial is logged (error and reward; the action as applied) and update()
    /// returns nullopt with awaitingAction() set, until the plant reports the action it applied
    /// (setExternalAction). Falls still fail the trial and undo that action. Call before the
    /// first update().
    void setExternal(bool external) { m_external = external; }
    bool external() const { return m_external; }
    bool awaitingAction() const { return m_awaiting; }
    /// The action the plant applied for the trial under way (after a phase box), external only.
    void setExternalAction(const PhaseIncrement& applied);

    const std::vector<LearnIteration>& iterations() const { return m_log; }
    int discardedWindows() const { return m_discarded; }
    /// Trials counted at 0 BL/s because stallWindows windows in a row were lost (MotorMapParams).
    int stalls() const { return m_stalls; }
    /// Trials failed by a fall (failTrial).
    int failedTrials() const { return m_failed; }
    const MotorMap& map() const { return *m_map; }

    /// Checkpoint state (io/state_archive.h): the members that change while it runs (the
    /// agent's among them, in the order they had before it was a class of its own).
    template <class Ar> void state(Ar& ar) {
        MapAgent& a = m_agent;
        ar(m_inWindow, m_measuring, m_wasInhibited, m_settleEnd, m_measureEnd, m_start, a.m_haveReward, a.m_reward,
           a.m_lastInput, a.m_recentErrors, a.m_phases, a.m_pending, a.m_havePending, m_discarded, m_log);
        if (m_map->params().stallWindows > 0)  // (only then: the paper's protocol's checkpoints stay as they were)
            ar(m_lostInARow, m_stalls);
        if (m_map->params().fallFailsTrial)  // (the same)
            ar(m_failed);
        if (m_map->params().outputSlope)  // (the same)
            ar(a.m_lastSpeed);
        if (a.m_line)  // (the same)
            ar(*a.m_line);
        if (m_external)  // (the same)
            ar(m_awaiting, m_haveApplied, m_applied.dphi2, m_applied.dphi3);
        if constexpr (Ar::kLoading) {
            m_map->checkAction(a.m_pending);
            if (a.m_lastInput.size() != 0 && a.m_lastInput.size() != m_map->params().inputDim)
                throw CheckpointError("the saved state holds a learner input of another size");
        }
    }

private:
    void startWindow(double t);
    /// A window's result (speed in BL/s; measured false: a trial counted at 0 BL/s without a
    /// window): learn from the pending action, propose the next (nullopt: decided outside).
    std::optional<PhaseIncrement> evaluate(double t, double speedBlS, bool measured = true);
    /// Logs a trial's result and lets the agent learn from the pending action.
    const LearnIteration& score(double t, double speedBlS, bool measured);

    MotorMap* m_map;
    MapAgent m_agent;
    SpeedProtocol m_protocol;
    ReferenceProfile m_profile;
    bool m_inWindow = false;
    bool m_measuring = false;
    bool m_wasInhibited = false;
    double m_settleEnd = 0, m_measureEnd = 0;
    Eigen::Vector2d m_start = Eigen::Vector2d::Zero();
    int m_discarded = 0;
    int m_lostInARow = 0;  ///< windows lost to the reflex since the last one evaluated
    int m_stalls = 0;      ///< trials counted at 0 BL/s after stallWindows lost in a row
    int m_failed = 0;      ///< trials failed by a fall
    std::vector<LearnIteration> m_log;
    bool m_external = false;
    bool m_awaiting = false;     ///< external: a trial ended, its next action not yet reported
    bool m_haveApplied = false;  ///< external: an action is under trial
    PhaseIncrement m_applied{};
};

}  // namespace hexafly
