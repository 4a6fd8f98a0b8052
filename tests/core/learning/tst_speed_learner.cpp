// Tests for core/learning/speed_learner.cpp on a toy plant: the measurement protocol (settle one
// cycle, measure two), window discarding under the reflex, DRF against the last valid reward,
// and the frozen map's integral behaviour (SPEC §5.3-5.5).
#include <cmath>

#include <gtest/gtest.h>

#include "core/learning/speed_learner.h"

using namespace hexafly;

namespace {
/// Toy plant: speed depends monotonically on phi2 (BL/s), walks along x at that speed.
struct ToyPlant {
    PhasePair phases{270, 180};
    double x = 0;  // mm
    double speed() const { return 0.2 + 0.6 * phases.phi2 / 360.0; }
    void step(double dt) { x += speed() * 2.5 * dt; }
};

/// Steps a toy plant under a learner in 10-ms ticks, applying every increment it returns.
struct ToyRun {
    explicit ToyRun(SpeedLearner& l) : learner(l) {}
    SpeedLearner& learner;
    ToyPlant plant;
    int tick = 0;
    int actions = 0;      ///< increments applied
    PhaseIncrement last;  ///< the last one
    static constexpr double kDt = 0.01;
    /// Runs until t = until (s), telling the learner whether the reflex inhibits it.
    void until(double t, bool inhibited) {
        for (; tick * kDt < t - 1e-9;) {
            ++tick;
            plant.step(kDt);
            if (const auto inc = learner.update(tick * kDt, {plant.x, 0}, inhibited)) {
                plant.phases = applyIncrement(plant.phases, *inc);
                last = *inc;
                ++actions;
            }
        }
    }
};
}  // namespace

TEST(SpeedLearner, WindowsFollowTheProtocol) {
    MotorMap map(MotorMapParams{}, 1);
    SpeedLearner l(&map, SpeedProtocol{}, ReferenceProfile::constant(0.5));
    ToyPlant plant;
    const double dt = 0.01;
    std::vector<double> actionTimes;
    for (int i = 1; i <= 1000; ++i) {  // 10 s
        plant.step(dt);
        if (const auto inc = l.update(i * dt, {plant.x, 0}, false))
            actionTimes.push_back(i * dt);
    }
    ASSERT_EQ(l.iterations().size(), 2u);
    // The first window opens at the first update (t = dt): settle 1.5 s, then measure 3 s.
    EXPECT_NEAR(l.iterations()[0].tS, dt + 4.5, 1e-9);
    EXPECT_NEAR(l.iterations()[1].tS, dt + 9.0, 1e-9);
    EXPECT_NEAR(l.iterations()[0].speedBlS, 0.2 + 0.6 * 270.0 / 360.0, 1e-9) << "the plant did not change yet";
    EXPECT_NEAR(l.iterations()[0].error, l.iterations()[0].speedBlS - 0.5, 1e-12);
    EXPECT_NEAR(l.iterations()[0].reward, -std::pow(l.iterations()[0].error, 2), 1e-15);
    EXPECT_EQ(actionTimes.size(), 2u);
    EXPECT_EQ(l.iterations()[0].winner, -1) << "the first window only establishes R";
    EXPECT_GE(l.iterations()[1].winner, 0);
    EXPECT_EQ(map.learningSteps(), 1);
}

TEST(SpeedLearner, ReflexDiscardsTheWindowAndDrfUsesTheLastValidReward) {
    MotorMap map(MotorMapParams{}, 2);
    SpeedLearner l(&map, SpeedProtocol{}, ReferenceProfile::constant(0.5));
    ToyRun r(l);
    auto run = [&](double until, bool inhibited) { r.until(until, inhibited); };
    run(4.52, false);  // first window (opens at t = dt, ends at dt + 4.5)
    ASSERT_EQ(l.iterations().size(), 1u);
    const double r0 = l.iterations()[0].reward;
    run(6.0, false);  // halfway through the next window...
    run(8.0, true);   // ...the reflex fires: the window is lost
    EXPECT_EQ(l.discardedWindows(), 1);
    EXPECT_EQ(l.iterations().size(), 1u);
    run(8.0 + 4.5 + 0.02, false);  // settle + measure again from scratch, from t = 8.01
    ASSERT_EQ(l.iterations().size(), 2u);
    EXPECT_NEAR(l.iterations()[1].tS, 8.01 + 4.5, 1e-9);
    EXPECT_NEAR(l.iterations()[1].drf, l.iterations()[1].reward - r0, 1e-15);
}

// A reflex that keeps interrupting every window (a gait that falls at a wall) would leave the
// map waiting for ever; with stallWindows = N the (N+1)-th window lost in a row counts as a
// trial at 0 BL/s, and the map steps on. With 0 (the paper's protocol) nothing changes.
TEST(SpeedLearner, WindowsLostInARowCountAsAStallOnlyWhenAsked) {
    for (int stall : {0, 3}) {
        MotorMapParams p;
        p.stallWindows = stall;
        MotorMap map(p, 4);
        SpeedLearner l(&map, SpeedProtocol{}, ReferenceProfile::constant(0.5));
        ToyRun r(l);
        auto run = [&](double until, bool inhibited) { r.until(until, inhibited); };
        const int& actions = r.actions;
        run(4.52, false);  // one clean window
        ASSERT_EQ(l.iterations().size(), 1u);
        double t = 4.52;
        for (int k = 0; k < 6; ++k) {  // six windows, each lost 2 s in (before the 4.5 s it needs)
            run(t + 2.0, false);
            run(t + 2.5, true);
            t += 2.5;
        }
        EXPECT_EQ(l.discardedWindows(), 6);
        if (stall == 0) {
            EXPECT_EQ(l.iterations().size(), 1u) << "the paper's protocol waits for a clean window";
            EXPECT_EQ(l.stalls(), 0);
            EXPECT_EQ(actions, 1);
        } else {
            EXPECT_EQ(l.stalls(), 1) << "losses 1-3 wait, the 4th counts, then 5 and 6 wait again";
            ASSERT_EQ(l.iterations().size(), 2u);
            EXPECT_EQ(l.iterations()[1].speedBlS, 0.0);
            EXPECT_NEAR(l.iterations()[1].error, -0.5, 1e-12);
            EXPECT_GE(l.iterations()[1].winner, 0) << "the map learned from the stalled trial";
            EXPECT_EQ(actions, 2) << "and proposed the next step";
        }
    }
}

// A fall fails the trial (MotorMapParams::fallFailsTrial): it is logged at 0 BL/s, the map
// learns from it against the last valid reward, which stays the baseline of the next window,
// and the increment that led to it comes back negated, to be undone.
TEST(SpeedLearner, AFailedTrialIsUndoneAndKeepsTheBaseline) {
    MotorMapParams p;
    p.fallFailsTrial = true;
    MotorMap map(p, 5);
    SpeedLearner l(&map, SpeedProtocol{}, ReferenceProfile::constant(0.5));
    EXPECT_FALSE(l.failTrial(1.0)) << "nothing pending: nothing to undo";
    EXPECT_EQ(l.failedTrials(), 0);
    ToyRun r(l);
    auto run = [&](double until, bool inhibited) { r.until(until, inhibited); };
    ToyPlant& plant = r.plant;
    const PhaseIncrement& last = r.last;
    run(4.52, false);  // the first window, then an action
    ASSERT_EQ(l.iterations().size(), 1u);
    const double r0 = l.iterations()[0].reward;
    const PhasePair before = applyIncrement(plant.phases, {-last.dphi2, -last.dphi3});
    run(6.0, false);
    run(6.5, true);                      // tipped over...
    const auto undo = l.failTrial(6.5);  // ...and on its back for the righting delay
    ASSERT_TRUE(undo);
    EXPECT_DOUBLE_EQ(undo->dphi2, -last.dphi2);
    EXPECT_DOUBLE_EQ(undo->dphi3, -last.dphi3);
    plant.phases = applyIncrement(plant.phases, *undo);
    EXPECT_NEAR(plant.phases.phi2, before.phi2, 1e-9);
    EXPECT_EQ(l.failedTrials(), 1);
    ASSERT_EQ(l.iterations().size(), 2u);
    EXPECT_EQ(l.iterations()[1].speedBlS, 0.0);
    EXPECT_NEAR(l.iterations()[1].drf, -0.25 - r0, 1e-12);
    EXPECT_FALSE(l.iterations()[1].improved);
    EXPECT_FALSE(l.failTrial(6.6)) << "one fall, one failed trial";
    const PhaseIncrement undone = last;
    run(6.5 + 4.5 + 0.02, false);  // a fresh window from the restored phases
    ASSERT_EQ(l.iterations().size(), 3u);
    EXPECT_EQ(l.iterations()[2].winner, -1) << "no action was pending: the window only measures";
    EXPECT_EQ(l.iterations()[2].drf, 0.0);
    EXPECT_NE(last.dphi2, undone.dphi2) << "and a new step is proposed from there";
}

TEST(SpeedLearner, FrozenMapActsAsAnIntegralController) {
    // A frozen map whose output opposes the error (w_out = -g w_in) integrates the error into
    // the phases until the speed reaches the reference, whatever the start.
    for (double start : {30.0, 300.0}) {
        MotorMap map(MotorMapParams{}, 3);
        for (int i = 0; i < 9; ++i) {
            const double w = -0.4 + 0.1 * i;
            MotorMap::Vec in = MotorMap::Vec::Constant(1, w), out(2);
            out << -120.0 * w, 0.0;
            map.setWeights(i, in, out);
        }
        map.setFrozen(true);
        SpeedLearner l(&map, SpeedProtocol{}, ReferenceProfile::constant(0.5));
        ToyPlant plant;
        plant.phases.phi2 = start;
        for (int i = 1; i <= 30000; ++i) {
            plant.step(0.01);
            if (const auto inc = l.update(i * 0.01, {plant.x, 0}, false))
                plant.phases = applyIncrement(plant.phases, *inc);
        }
        // The winner-take-all map is quantised (neurons 0.1 BL/s apart): the neuron at w_in = 0
        // proposes no increment, so the loop settles inside its +-0.05 BL/s dead band.
        EXPECT_LT(std::fabs(l.iterations().back().error), 0.05) << "start " << start;
        EXPECT_NEAR(plant.phases.phi2, 180.0, 30.0) << "v = 0.5 at phi2 = 180";
        EXPECT_GT(std::fabs(plant.phases.phi2 - start), 90.0) << "it travelled";
        EXPECT_EQ(map.learningSteps(), 0);
    }
}

TEST(SpeedLearner, ReferenceProfileSegments) {
    ReferenceProfile p{{0, 100, 200}, {0.71, 0.57, 0.71}};
    EXPECT_DOUBLE_EQ(p.at(0), 0.71);
    EXPECT_DOUBLE_EQ(p.at(150), 0.57);
    EXPECT_DOUBLE_EQ(p.at(250), 0.71);
    MotorMap map(MotorMapParams{}, 1);
    EXPECT_THROW(SpeedLearner(&map, SpeedProtocol{}, ReferenceProfile{{0, 1}, {0.5}}), std::invalid_argument);
    EXPECT_THROW(SpeedLearner(nullptr, SpeedProtocol{}, p), std::invalid_argument);
}

TEST(SpeedLearner, TheMapLearnsTheIncrementThePlantApplied) {
    // Every output weight starts at +30 deg on phi2; the plant can only apply +5 deg (as a phase
    // box reflecting the rest would). An improving trial moves w_out towards +5, not +30.
    MotorMapParams p;
    p.lambdaSigmaDeg = 0;  // no exploration: the proposal is w_out exactly
    MotorMap map(p, 4);
    for (int i = 0; i < 9; ++i) {
        MotorMap::Vec in = MotorMap::Vec::Constant(1, -0.4 + 0.1 * i), out(2);
        out << 30.0, 0.0;
        map.setWeights(i, in, out);
    }
    SpeedLearner l(&map, SpeedProtocol{}, ReferenceProfile::constant(0.9));  // toy speed < 0.8: raise phi2
    ToyPlant plant;
    plant.phases.phi2 = 100;
    int q = -1;
    MotorMap::Vec before;
    for (int i = 1; i <= 1000 && l.iterations().size() < 2; ++i) {
        plant.step(0.01);
        if (const auto inc = l.update(i * 0.01, {plant.x, 0}, false)) {
            if (q < 0) {
                EXPECT_DOUBLE_EQ(inc->dphi2, 30.0) << "the first proposal is w_out";
            }
            const PhaseIncrement applied{5.0, 0.0};
            l.setAppliedIncrement(applied);
            plant.phases = applyIncrement(plant.phases, applied);
            if (q < 0) {  // the first action: proposed by the winner for the first window's error
                q = map.winner(MotorMap::Vec::Constant(1, l.iterations().back().error));
                before = map.wOut(q);
            }
        }
    }
    ASSERT_EQ(l.iterations().size(), 2u);
    const LearnIteration& it = l.iterations()[1];
    EXPECT_DOUBLE_EQ(it.dphi2, 5.0) << "the log records the applied increment";
    ASSERT_TRUE(it.improved) << "faster towards 0.9: an improvement";
    const double eta = map.eta(0);
    EXPECT_NEAR(map.wOut(q)(0), before(0) + eta * (5.0 - before(0)), 1e-9);
    EXPECT_LT(map.wOut(q)(0), 30.0);
    MotorMap fresh(p, 5);
    SpeedLearner idle(&fresh, SpeedProtocol{}, ReferenceProfile::constant(0.5));
    EXPECT_THROW(idle.setAppliedIncrement({1, 1}), std::logic_error) << "nothing proposed yet";
}

TEST(SpeedLearner, APhaseInputMapSeesWhereTheRobotIs) {
    MotorMapParams p;
    p.inputDim = 5;
    MotorMap map(p, 1);
    for (int i = 0; i < map.neurons(); ++i) {  // neuron i stands for phi2 = 40 i deg, e = 0
        const double a = 40.0 * i * 3.14159265358979323846 / 180.0;
        MotorMap::Vec w(5);
        w << 0, kPhaseInputScale * std::cos(a), kPhaseInputScale * std::sin(a), kPhaseInputScale, 0;
        map.setWeights(i, w, MotorMap::Vec::Constant(2, double(i)));
    }
    map.setFrozen(true);
    SpeedProtocol proto;
    proto.stepPeriodS = 1.0;
    SpeedLearner learner(&map, proto, ReferenceProfile::constant(0.0));
    learner.setPhases({80.0, 0.0});  // nearest: neuron 2 (80 deg)
    std::optional<PhaseIncrement> inc;
    for (double t = 0; t <= 3.0 + 1e-9 && !inc; t += 0.01)
        inc = learner.update(t, Eigen::Vector2d::Zero(), false);
    ASSERT_TRUE(inc.has_value());
    EXPECT_DOUBLE_EQ(inc->dphi2, 2.0) << "the winner is the neuron of the robot's phases";
    p.inputDim = 3;
    MotorMap bad(p, 1);
    EXPECT_THROW(SpeedLearner(&bad, proto, ReferenceProfile::constant(0.0)), std::invalid_argument);
}

TEST(SpeedLearner, ConfirmedErrorsKeepOneDisturbedWindowFromThrowingThePhasesFar) {
    // A frozen map with one direction; the plant walks at 0.5 BL/s (on target) except for one
    // disturbed window at 0.8. With confirm_windows 2 the step after it is still the small one.
    auto stepsAfterDisturbance = [](int confirm) {
        MotorMapParams p;
        p.errorScaledSteps = true;
        p.errorScaleBlS = 0.25;
        p.confirmWindows = confirm;
        MotorMap map(p, 3);
        for (int i = 0; i < map.neurons(); ++i)
            map.setWeights(i, MotorMap::Vec::Constant(1, 0.0), MotorMap::Vec::Constant(2, 30.0));
        map.setFrozen(true);
        SpeedLearner l(&map, SpeedProtocol{}, ReferenceProfile::constant(0.5));
        double x = 0;
        std::vector<double> steps;
        const double dt = 0.01;
        for (int i = 1; i <= 3000; ++i) {  // 30 s: windows end at 4.5, 9, 13.5, ...
            const double t = i * dt;
            const double v = t > 9.02 && t <= 13.52 ? 0.8 : 0.51;  // the third window is disturbed
            x += v * 2.5 * dt;
            if (const auto inc = l.update(t, {x, 0}, false))
                steps.push_back(std::fabs(inc->dphi2));
        }
        return steps;
    };
    const std::vector<double> one = stepsAfterDisturbance(1), two = stepsAfterDisturbance(2);
    ASSERT_GE(one.size(), 4u);
    ASSERT_EQ(one.size(), two.size());
    EXPECT_NEAR(one[2], 30.0, 1e-6) << "the disturbed window's error (0.29) gives a full step";
    EXPECT_LT(two[2], 3.0) << "confirmed over two windows it is the small error's step";
    EXPECT_NEAR(two[0], one[0], 1e-12) << "undisturbed windows step alike";
    MotorMapParams bad;
    bad.confirmWindows = 0;
    EXPECT_THROW(validateMotorMapParams(bad), std::invalid_argument);
}

// A restart (the plant's phases were set anew) drops the window under way and the action it
// measures: the next window is a first one (no winner, DRF 0, nothing learned), the one after
// it learns against that window's reward, not the one from before the restart.
TEST(SpeedLearner, ARestartDropsTheWindowAndTheActionUnderWay) {
    MotorMap map(MotorMapParams{}, 5);
    SpeedLearner l(&map, SpeedProtocol{}, ReferenceProfile::constant(0.5));
    ToyRun r(l);
    r.until(9.02, false);  // two windows: the second learned from the first's action
    ASSERT_EQ(l.iterations().size(), 2u);
    ASSERT_EQ(map.learningSteps(), 1);
    r.until(11.0, false);  // halfway through the third
    l.restart();
    r.plant.phases = {90.0, 180.0};  // the plant is somewhere else now: slower
    const int actions = r.actions;
    r.until(11.0 + 4.5 + 0.02, false);  // a whole window from the first update after the restart
    ASSERT_EQ(l.iterations().size(), 3u);
    const LearnIteration& first = l.iterations()[2];
    EXPECT_NEAR(first.tS, 11.01 + 4.5, 1e-9) << "settled and measured from scratch";
    EXPECT_EQ(first.winner, -1);
    EXPECT_EQ(first.drf, 0.0);
    EXPECT_EQ(map.learningSteps(), 1) << "nothing learned across the restart";
    EXPECT_NEAR(first.speedBlS, 0.2 + 0.6 * 90.0 / 360.0, 1e-9);
    EXPECT_EQ(r.actions, actions + 1) << "it proposes the next step";
    r.until(11.01 + 9.0 + 0.02, false);
    ASSERT_EQ(l.iterations().size(), 4u);
    EXPECT_GE(l.iterations()[3].winner, 0);
    EXPECT_NEAR(l.iterations()[3].drf, l.iterations()[3].reward - first.reward, 1e-15);
    EXPECT_EQ(map.learningSteps(), 2);
}
