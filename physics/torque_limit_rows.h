// The servos' effort limits in ODE's solver (physics.torque_limit_rows). ODE's exact stepper
// solves its constraint rows as an LCP: rows without bounds (the joints' equalities) are
// factorised at once, every bounded row is pivoted in one at a time. A motor row bounded by an
// effort limit its motor never reaches costs a pivot per step for nothing. With
// ServoParams::LimitRows::WhenReached the motors are given no bound, each hinge's motor torque
// is read back after the step, and a step in which one came out above its limit is undone
// (every body's state put back bit for bit) and solved again bounded, from the same contacts
// and forces: whenever no limit binds, the bounded problem has the same solution (up to the
// rounding of another pivot order), found with fewer operations.
#pragma once

#include <ode/ode.h>

#include <array>
#include <vector>

#include "physics/world_config.h"

namespace hexafly {

class Hexapod;

class TorqueLimitRows {
public:
    /// Sets up the hinges' feedback (WhenReached only); the robot must outlive this.
    TorqueLimitRows(Hexapod& robot, const ServoParams& servo);

    bool checked() const { return m_checked; }
    /// Before a world step: the bodies' state kept, the motors unbounded.
    void beforeStep();
    /// After it, the motors bounded again. True: every motor stayed within its limit and the
    /// step stands. False: it is undone (the bodies as beforeStep() found them), to be solved
    /// again bounded (the caller re-applies its external forces, which ODE's step cleared).
    bool acceptStep();

private:
    bool withinLimits() const;
    double limit(int k) const;  ///< description joint k's effort limit, scaled
    void setBounds(bool bounded);

    Hexapod& m_robot;
    ServoParams m_servo;
    bool m_checked;
    std::vector<dJointFeedback> m_feedback;       ///< per description joint
    std::vector<std::array<double, 13>> m_saved;  ///< per body: position, quaternion, velocities
};

}  // namespace hexafly
