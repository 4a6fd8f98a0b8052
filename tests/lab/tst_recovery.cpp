// Tests for blow-up recovery: Simulation::recoverFromBlowUp and RunSummary::recover (the one
// fault policy of long runs), and that a run's summary lists its recoveries.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "lab/runners/blow_up_recovery.h"
#include "physics/simulation.h"

using namespace hexafly;

namespace {
// A non-finite thorax velocity fails inside ODE's step (an internal error); a finite
// runaway one fails the simulation's own health check after the step.
enum class Fault { InsideOde, Runaway };

SimulationBlowUp blowUp(Simulation& s, Fault f = Fault::InsideOde) {
    const double v = f == Fault::InsideOde ? std::numeric_limits<double>::quiet_NaN() : 1e5;
    dBodySetLinearVel(s.robot().body(0), v, 0, 0);
    try {
        s.step();
    } catch (const SimulationBlowUp& e) {
        return e;
    }
    throw std::runtime_error("the sabotaged step did not blow up");
}
}  // namespace

TEST(Recovery, RobotIsPutBackWhereItLastStoodHealthyAndWalksOn) {
    Simulation s(defaultSimulationConfig(), 1);
    s.runUntil(3.0);
    const Eigen::Vector3d before = s.snapshot().body.xyz;
    const std::int64_t step = s.stepCount();
    EXPECT_THROW(s.recoverFromBlowUp(), std::logic_error) << "nothing to recover from";
    const std::size_t kept = abandonedOdeThreadingCount();
    blowUp(s);
    ASSERT_TRUE(s.stopped());
    s.recoverFromBlowUp();
    EXPECT_EQ(abandonedOdeThreadingCount(), kept + 1) << "the faulted threading implementation is kept, not leaked";
    EXPECT_FALSE(s.stopped());
    EXPECT_GE(s.stepCount(), step) << "the clock is not turned back";
    EXPECT_NEAR(s.snapshot().body.xyz.x(), before.x(), 1e-9);
    EXPECT_NEAR(s.snapshot().body.xyz.y(), before.y(), 1e-9);
    const Eigen::Vector3d restart = s.snapshot().body.xyz;
    s.runUntil(9.0);
    EXPECT_TRUE(s.snapshot().upright);
    const double speed = (s.snapshot().body.xyz - restart).head<2>().norm() / 6.0 / s.bodyLength();
    EXPECT_GT(speed, 0.4) << "the recovered robot walks on (BL/s)";
}

TEST(Recovery, RunGivesUpWhenRecoveriesKeepFailing) {
    Simulation s(defaultSimulationConfig(), 2);
    s.runUntil(1.0);
    RunSummary r;
    for (int k = 0; k < kMaxRecoveriesInWindow; ++k) {
        const SimulationBlowUp e = blowUp(s, Fault::Runaway);
        ASSERT_TRUE(recoverRun(r, s, e)) << "recovery " << k;
        EXPECT_EQ(r.recoveries.back().step, e.step);
        EXPECT_NE(r.recoveries.back().reason.find("moves at"), std::string::npos) << r.recoveries.back().reason;
        s.runUntil(s.time() + 1.0);
    }
    EXPECT_FALSE(r.blewUp);
    const SimulationBlowUp e = blowUp(s);
    EXPECT_FALSE(recoverRun(r, s, e)) << "a fourth blow-up within the window ends the run";
    EXPECT_TRUE(r.blewUp);
    EXPECT_STREQ(r.status(), "blew_up");
    EXPECT_EQ(r.recoveries.size(), std::size_t(kMaxRecoveriesInWindow));
    EXPECT_NE(r.message.find("recoveries"), std::string::npos) << r.message;
}

TEST(Recovery, BlowUpsFarApartAreAllRecovered) {
    Simulation s(defaultSimulationConfig(), 3);
    RunSummary r;
    for (int k = 0; k < 2 * kMaxRecoveriesInWindow; ++k) {
        s.runUntil(s.time() + kRecoveryWindowS / 2 + 0.5);
        ASSERT_TRUE(recoverRun(r, s, blowUp(s, k % 2 ? Fault::Runaway : Fault::InsideOde))) << "recovery " << k;
    }
    EXPECT_FALSE(r.blewUp);
    s.runUntil(s.time() + 2.0);
    EXPECT_TRUE(s.snapshot().upright);
}

// A caller with no checkpoint to go back to (the speed-control environment) passes no
// rollback: the step is recovered by rebuilding the robot (it used to throw bad_function_call).
TEST(Recovery, AStepWithoutARollbackRebuildsTheRobot) {
    Simulation s(defaultSimulationConfig(), 3);
    s.runUntil(1.0);
    RunSummary r;
    std::int64_t recorded = s.stepCount();
    dBodySetLinearVel(s.robot().body(0), std::numeric_limits<double>::quiet_NaN(), 0, 0);
    EXPECT_EQ(stepRecovering(r, s, recorded, {}), RunStep::Skip) << "the step that failed inside ODE never happened";
    ASSERT_EQ(r.recoveries.size(), 1u);
    EXPECT_EQ(r.recoveries[0].action, "robot rebuilt at rest where it last stood healthy");
    EXPECT_FALSE(r.blewUp);
    dBodySetLinearVel(s.robot().body(0), 1e5, 0, 0);
    EXPECT_EQ(stepRecovering(r, s, recorded, {}), RunStep::Record) << "a runaway step happened and is recovered";
    EXPECT_EQ(r.recoveries.size(), 2u);
    s.runUntil(s.time() + 2.0);
    EXPECT_TRUE(s.snapshot().upright);
}
