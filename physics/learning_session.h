// Speed learning on a running simulation, one step at a time: the avoidance reflex (turns the
// robot, inhibits learning), righting a fallen robot, and the Motor Map's protocol. Used by the
// headless learn/track experiments and by the workbench's worker thread alike.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/cpg/contact_gait.h"
#include "core/learning/avoidance_reflex.h"
#include "core/learning/motor_map.h"
#include "core/learning/phase_box.h"
#include "core/learning/speed_learner.h"
#include "physics/simulation.h"

namespace hexafly {

class LearningSession {
public:
    /// Off: the phases are left alone (the reflex still acts). The order is the workbench combo's.
    enum class Mode { Off, On, Frozen };

    /// A robot on its back for rightingDelayS is counted as a fall and, with righting, put back
    /// on its feet where it lies; without, it stays down until it rolls back up by itself.
    LearningSession(Simulation& sim, MotorMap map, const ReferenceProfile& profile, const AvoidanceParams& avoidance,
                    double rightingDelayS = 1.0, bool righting = true);

    /// Call after every sim.step(). Returns true when a learning iteration completed.
    bool afterStep();

    void setMode(Mode m);
    Mode mode() const { return m_mode; }
    /// Replaces the reference profile (the learner restarts its current window) and drops
    /// the segment starts.
    void setReference(const ReferenceProfile& p);
    /// Changes the stepping period live: the controller's, and every part of the session that
    /// counts in cycles follows it (the learner's windows, dropping the one under way; the
    /// reflex's turns; the contact-gait meter's bouts).
    void setStepPeriod(double s);
    /// The phases each reference segment begins with, one per segment (empty: every segment
    /// walks on from where the last one left): when segment k begins, the phases are set to
    /// starts[k] and the learner restarts (SpeedLearner::restart). Throws std::invalid_argument.
    void setSegmentStarts(std::vector<PhasePair> starts);
    const std::vector<PhasePair>& segmentStarts() const { return m_segmentStarts; }
    /// The reference segment whose start was last applied (-1: none yet, or no starts).
    int segmentStarted() const { return m_segment; }
    /// The baseline without learning sets the phases instead of the map (SpeedLearner::useGaitLine),
    /// from now on and in every learner the session rebuilds.
    void useGaitLine(const GaitLineParams& p);
    /// Decisions from outside (SpeedLearner::setExternal), from now on and in every learner the
    /// session rebuilds: when afterStep() returns true with awaitingAction(), the caller
    /// reports the next action with applyAction() before the next step.
    void setExternal(bool external);
    bool awaitingAction() const { return m_learner->awaitingAction(); }
    /// Adds the increment to the phases (reflected into the phase box where one is set) and
    /// tells the learner; returns the increment applied. Throws std::logic_error when no
    /// action is awaited.
    PhaseIncrement applyAction(const PhaseIncrement& inc);
    /// Replaces the map (e.g. loaded from a file); keeps the mode.
    void setMap(MotorMap map);
    /// Confines the phases the map imposes (disabled box: unconfined). Throws std::invalid_argument.
    void setPhaseBox(const PhaseBox& box);
    const PhaseBox& phaseBox() const { return m_box; }

    const MotorMap& map() const { return *m_map; }
    const SpeedLearner& learner() const { return *m_learner; }
    const AvoidanceReflex& reflex() const { return m_reflex; }
    const ContactGaitMeter& contactMeter() const { return m_contactMeter; }
    int turningSide() const { return m_side; }
    int falls() const { return m_falls; }
    /// Falls whose tip-over began within 0.5 s of the reflex turning (the turn's, not the gait's).
    int fallsTurning() const { return m_fallsTurning; }
    /// Times a robot wedged at a wall (two blocked turns in one manoeuvre) was lifted, turned to
    /// face the arena's centre and put down where it was (like righting a fallen robot).
    int rescues() const { return m_rescues; }
    const ReferenceProfile& reference() const { return m_profile; }

    /// How the reflex's turns went (upright steps only): time, heading turned towards the side
    /// asked, and the static stability margin while turning and while walking straight (its
    /// mean over the steps with a foot down; outside: the centre of mass's projection outside
    /// the support polygon, or no foot down).
    struct TurnStats {
        double turningS = 0, turnedDeg = 0;  ///< turnedDeg: signed, + towards the side asked
        double turnMarginSumMm = 0, turnMarginMinMm = 1e9;
        std::int64_t turnSteps = 0, turnStepsOutside = 0, turnMarginSteps = 0;
        double walkMarginSumMm = 0;
        std::int64_t walkSteps = 0, walkStepsOutside = 0, walkMarginSteps = 0;
        /// The feet's sideways (body y) and vertical contact forces, summed over the steps:
        /// their ratio is how hard the stance feet are dragged sideways.
        double turnSidewaysForce = 0, turnVerticalForce = 0, walkSidewaysForce = 0, walkVerticalForce = 0;
        double turnRateDegS() const { return turningS > 0 ? turnedDeg / turningS : 0.0; }
        template <class Ar> void state(Ar& ar) {
            ar(turningS, turnedDeg, turnMarginSumMm, turnMarginMinMm, turnSteps, turnStepsOutside, turnMarginSteps,
               walkMarginSumMm, walkSteps, walkStepsOutside, walkMarginSteps, turnSidewaysForce, turnVerticalForce,
               walkSidewaysForce, walkVerticalForce);
        }
    };
    const TurnStats& turnStats() const { return m_turns; }
    /// The gaits the feet walked (Fig. 5.7), read from the contacts every step while upright.
    const ContactGaitTally& contactGaits() const { return m_contactTally; }

    /// Checkpoint state (io/state_archive.h): reflex, learner, map and the session's counters.
    template <class Ar> void state(Ar& ar) {
        ar(m_mode, m_side, m_falls, m_rescues, m_escapesAtTurnStart, m_fallenSince, *m_map, *m_learner, m_reflex,
           m_turns, m_lastHeadingDeg, m_fallsTurning, m_lastTurnS, m_tipNearTurn, m_contactMeter, m_contactTally);
        if (!m_segmentStarts.empty())  // (only then: other runs' checkpoints stay as they were)
            ar(m_segment);
        if (!m_righting)  // (the same)
            ar(m_fallCounted);
        if constexpr (Ar::kLoading)
            if (int(m_mode) < 0 || int(m_mode) > 2 || m_side < -2 || m_side > 2 || m_segment < -1 ||
                m_segment >= int(m_profile.speedsBlS.size()))
                throw CheckpointError("the saved state holds an unknown learning mode, turn or segment");
    }

private:
    void rebuildLearner();
    /// Adds inc to the phases, reflected into the box; the increment applied.
    PhaseIncrement addIncrement(const PhaseIncrement& inc);
    /// A segment with a start of its own has begun: its phases are set, the learner restarts.
    void applySegmentStart();
    void countTurn(const SimSnapshot& s);

    Simulation& m_sim;
    std::unique_ptr<MotorMap> m_map;
    std::unique_ptr<SpeedLearner> m_learner;
    ReferenceProfile m_profile;
    AvoidanceReflex m_reflex;
    SpeedProtocol m_protocol;
    Mode m_mode = Mode::On;
    double m_rightingDelayS;
    bool m_righting;
    bool m_fallCounted = false;  ///< without righting: the robot is down and its fall counted
    PhaseBox m_box;
    std::optional<GaitLineParams> m_gaitLine;
    bool m_external = false;
    std::vector<PhasePair> m_segmentStarts;
    int m_segment = -1;  ///< the reference segment whose start was last applied
    int m_side = 0;
    int m_falls = 0;
    int m_rescues = 0;
    int m_escapesAtTurnStart = 0;
    double m_fallenSince = -1;
    TurnStats m_turns;
    double m_lastHeadingDeg = 0;
    int m_fallsTurning = 0;
    double m_lastTurnS = -1e9;   ///< the last step the reflex was turning or backing up
    bool m_tipNearTurn = false;  ///< the current tip-over began within 0.5 s of a turn
    ContactGaitMeter m_contactMeter;
    ContactGaitTally m_contactTally;
};

}  // namespace hexafly
