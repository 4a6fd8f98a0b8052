// The deciding half of the speed-learning protocol (paper §5.4; docs/MODEL.md §6): given each
// trial's outcome, learn from the action that led to it against the last valid reward, and
// propose the next. The timing half (settle one cycle, measure two, windows lost to the reflex,
// falls) is SpeedLearner's; the learner owns one agent, and an outside loop (the Python
// environment's, hexafly.MotorMap) can drive the same agent with the outcomes it is given.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/cpg/gait.h"
#include "core/learning/gait_line_controller.h"
#include "core/learning/motor_map.h"

namespace hexafly {

/// A map with the phases in its input weighs them on the circle with this scale (BL/s-like
/// units): 90 deg apart on one phase count as 0.14, i.e. as a 0.14 BL/s difference in error.
inline constexpr double kPhaseInputScale = 0.1;

struct LearnIteration {
    int index = 0;
    double tS = 0;  ///< end of the measuring window
    double speedBlS = 0;
    double refBlS = 0;
    double error = 0;             ///< v - v_ref
    double reward = 0;            ///< -e^2
    double drf = 0;               ///< reward change since the last valid window (0 for the first)
    int winner = -1;              ///< neuron whose action led to this window (-1 for the first)
    double dphi2 = 0, dphi3 = 0;  ///< that action, deg
    bool improved = false;        ///< the map moved its weights
};

class MapAgent {
public:
    /// The agent decides with map (not owned; it outlives the agent).
    explicit MapAgent(MotorMap* map);

    /// The baseline without learning: the gait line's integral law proposes the increments
    /// instead of the map, which neither acts nor learns.
    void useGaitLine(const GaitLineParams& p) { m_line.emplace(p); }
    const GaitLineController* gaitLine() const { return m_line ? &*m_line : nullptr; }

    /// A trial's result, it.speedBlS against it.refBlS at it.tS (measured false: counted at
    /// 0 BL/s without a window): fills the rest of it (error, reward, drf, the action that led
    /// to it) and lets the map learn from that action against the last valid reward.
    void score(LearnIteration& it, bool measured);
    /// After a valid trial (scored): it becomes the reward to compare with, and the next action
    /// is proposed for it at the plant's current phases (explored while learning, greedy frozen).
    PhaseIncrement next(const LearnIteration& it, const PhasePair& phases, bool measured);
    /// A failed trial (scored): the baseline stays the last valid reward, and no action is
    /// pending until the next valid trial. Returns the increment to undo (nullopt: none pending).
    std::optional<PhaseIncrement> fail(const LearnIteration& it);
    /// The plant's phases were set anew: nothing pending, no reward to compare with.
    void restart();
    /// The increment the plant actually applied in place of the one proposed (e.g. reflected by
    /// a phase box): the map learns the applied one.
    void setApplied(const PhaseIncrement& applied);
    bool hasPending() const { return m_havePending; }
    const MotorMap& map() const { return *m_map; }

private:
    friend class SpeedLearner;  // (its checkpoint holds these members, in its own order)
    Eigen::VectorXd input(double error, double ref, const PhasePair& phases) const;

    MotorMap* m_map;
    bool m_haveReward = false;
    double m_reward = 0;
    Eigen::VectorXd m_lastInput;
    std::vector<double> m_recentErrors;  ///< the last confirmWindows errors, newest last
    PhasePair m_phases{};                ///< the phases the last input was made at
    MotorMap::Action m_pending;          ///< the action whose effect the current trial measures
    bool m_havePending = false;
    double m_lastSpeed = std::numeric_limits<double>::quiet_NaN();  ///< last measured trial's, BL/s
    std::optional<GaitLineController> m_line;
};

}  // namespace hexafly
