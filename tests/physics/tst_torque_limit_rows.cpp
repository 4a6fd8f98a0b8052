// Tests for physics/torque_limit_rows.cpp (physics.torque_limit_rows): the motors' rows given no
// bound unless a limit is reached walk as the bounded rows do; where the limits bind, the steps
// that reached them are solved again bounded, and the walk is still the bounded one.
#include <gtest/gtest.h>

#include "lab/registry/experiment_spec.h"
#include "physics/simulation.h"

using namespace hexafly;

namespace {
struct Walk {
    Eigen::Vector3d body;
    std::int64_t solvedAgain = 0, worldSteps = 0;
};

Walk walk(ServoParams::LimitRows rows, double torqueScale, double seconds = 6.0) {
    SimulationConfig c = defaultSimulationConfig();
    c.controller.phases = gaitPhases(Gait::G2);
    c.world.servo.limitRows = rows;
    c.world.servo.torqueScale = torqueScale;
    Simulation s(c, 1);
    s.runUntil(seconds);
    return {s.snapshot().body.xyz, s.profile().boundedResolves, s.profile().worldSteps};
}
}  // namespace

TEST(TorqueLimitRows, UnboundedRowsWalkAsTheBoundedOnesWhenNoLimitIsReached) {
    const Walk bounded = walk(ServoParams::LimitRows::Always, 1.0);
    const Walk checked = walk(ServoParams::LimitRows::WhenReached, 1.0);
    EXPECT_EQ(bounded.solvedAgain, 0);
    EXPECT_EQ(checked.solvedAgain, 0) << "the robot's motors stay below their limits walking G2";
    EXPECT_EQ(checked.worldSteps, 600);
    // Another pivot order rounds differently: equal to far below a micrometre, not bit for bit.
    EXPECT_LT((checked.body - bounded.body).norm(), 1e-6);
}

TEST(TorqueLimitRows, AStepThatReachesALimitIsSolvedAgainBounded) {
    // At a third of the effort limits the motors saturate in part of the steps.
    const Walk bounded = walk(ServoParams::LimitRows::Always, 0.3);
    const Walk checked = walk(ServoParams::LimitRows::WhenReached, 0.3);
    EXPECT_GT(checked.solvedAgain, 20);
    EXPECT_LT(checked.solvedAgain, checked.worldSteps);
    EXPECT_LT((checked.body - bounded.body).norm(), 1e-6) << "the bounded solution, where it binds";
    // Unbounded throughout, the same robot is another walk: the check is what keeps it bounded.
    SimulationConfig c = defaultSimulationConfig();
    c.controller.phases = gaitPhases(Gait::G2);
    c.world.servo.torqueScale = 1e6;
    Simulation unlimited(c, 1);
    unlimited.runUntil(6.0);
    EXPECT_GT((unlimited.snapshot().body.xyz - bounded.body).norm(), 1e-3);
}
