// Tests for core/learning/motor_map.cpp: initialisation, winner, exploration, the exact update
// rules of Eqs. 5.9-5.12 and their gating, freezing, and the JSON file (SPEC §5.2-5.3, §5.5).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/learning/motor_map.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {
MotorMap::Vec v1(double x) {
    return MotorMap::Vec::Constant(1, x);
}
MotorMap::Vec v2(double x, double y) {
    MotorMap::Vec v(2);
    v << x, y;
    return v;
}
}  // namespace

TEST(MotorMap, InitialisationFollowsTable52AndTheSeed) {
    MotorMap m(MotorMapParams{}, 5), same(MotorMapParams{}, 5), other(MotorMapParams{}, 6);
    ASSERT_EQ(m.neurons(), 9);
    bool differs = false;
    for (int i = 0; i < 9; ++i) {
        EXPECT_LE(std::fabs(m.wIn(i)(0)), 0.4);
        EXPECT_LE(m.wOut(i).cwiseAbs().maxCoeff(), 10.0);
        EXPECT_DOUBLE_EQ(m.a(i), 0.8);
        EXPECT_DOUBLE_EQ(m.b(i), 0.0);
        EXPECT_EQ(m.wIn(i), same.wIn(i));
        differs = differs || m.wIn(i) != other.wIn(i);
    }
    EXPECT_TRUE(differs);
}

TEST(MotorMap, WinnerIsTheNearestInputWeight) {
    MotorMap m(MotorMapParams{}, 1);
    for (int i = 0; i < 9; ++i)
        m.setWeights(i, v1(-0.4 + 0.1 * i), v2(i, -i));
    EXPECT_EQ(m.winner(v1(-0.41)), 0);
    EXPECT_EQ(m.winner(v1(0.02)), 4);
    EXPECT_EQ(m.winner(v1(0.9)), 8);
    EXPECT_THROW(m.winner(v2(0, 0)), std::invalid_argument);
}

TEST(MotorMap, ExplorationIsClippedGaussianScaledByA) {
    MotorMap m(MotorMapParams{}, 3);
    double sum2 = 0;
    int n = 0;
    for (int k = 0; k < 20000; ++k) {
        const auto act = m.propose(v1(0.1));
        ASSERT_LE(act.lambda.cwiseAbs().maxCoeff(), 40.0);
        EXPECT_LT((act.increment - (m.wOut(act.winner) + m.a(act.winner) * act.lambda)).norm(), 1e-12);
        sum2 += act.lambda.squaredNorm();
        n += 2;
    }
    EXPECT_NEAR(std::sqrt(sum2 / n), 20.0 * 0.98, 0.6);  // sigma 20, slightly less after clipping at 2 sigma
    m.setFrozen(true);
    const auto act = m.propose(v1(0.1));
    EXPECT_EQ(act.lambda.norm(), 0.0);
    EXPECT_EQ(act.increment, m.wOut(act.winner));
}

TEST(MotorMap, LearningRateAndNeighbourhood) {
    MotorMap m(MotorMapParams{}, 1);
    EXPECT_DOUBLE_EQ(m.eta(0), 1.0);
    EXPECT_NEAR(m.eta(5), 0.2 + 0.8 * std::exp(-3.0), 1e-15);
    EXPECT_NEAR(m.eta(1e6), 0.2, 1e-12);
    EXPECT_DOUBLE_EQ(m.neighbourhood(4, 4), 1.0);
    EXPECT_NEAR(m.neighbourhood(4, 1), std::exp(-2.0), 1e-15);  // edge neighbour, sigma 0.5
    EXPECT_NEAR(m.neighbourhood(4, 0), std::exp(-4.0), 1e-15);  // diagonal
    EXPECT_NEAR(m.neighbourhood(0, 8), std::exp(-16.0), 1e-15);
}

TEST(MotorMap, RewardedTrialMovesTheNeighbourhoodExactly) {
    MotorMapParams p;
    MotorMap m(p, 2);
    for (int i = 0; i < 9; ++i)
        m.setWeights(i, v1(0.05 * i - 0.2), v2(1.0 * i, 2.0));
    MotorMap before = m;
    MotorMap::Action act;
    act.winner = 4;
    act.lambda = v2(10, -10);
    act.increment = v2(-30, 12);
    const MotorMap::Vec input = v1(0.3);
    ASSERT_TRUE(m.learn(act, input, 0.01));  // drf 0.01 > b = 0
    const double eta = 1.0;                  // t = 0
    for (int i = 0; i < 9; ++i) {
        const double xi = before.neighbourhood(i, 4);
        EXPECT_NEAR(m.wIn(i)(0), before.wIn(i)(0) + eta * xi * (0.3 - before.wIn(i)(0)), 1e-14) << i;
        EXPECT_NEAR((m.wOut(i) - (before.wOut(i) + eta * xi * (act.increment - before.wOut(i)))).norm(), 0, 1e-12);
        EXPECT_NEAR(m.a(i), 0.8 + 0.05 * xi * (0.2 - 0.8), 1e-14) << "Eq. 5.11 on every trial";
    }
    EXPECT_NEAR(m.b(4), 0.1 * 0.01, 1e-15) << "Eq. 5.10";
    EXPECT_DOUBLE_EQ(m.b(3), 0.0) << "only the winner's b moves";
    EXPECT_EQ(m.learningSteps(), 1);
}

TEST(MotorMap, UnrewardedTrialKeepsTheWeightsButUpdatesAAndB) {
    MotorMap m(MotorMapParams{}, 4);
    m.setExpectation(2, 0.05);
    const MotorMap before = m;
    MotorMap::Action act;
    act.winner = 2;
    act.lambda = v2(1, 1);
    act.increment = v2(5, 5);
    EXPECT_FALSE(m.learn(act, v1(0.1), 0.04));  // 0.04 <= b = 0.05: gated off
    for (int i = 0; i < 9; ++i) {
        EXPECT_EQ(m.wIn(i), before.wIn(i));
        EXPECT_EQ(m.wOut(i), before.wOut(i));
        EXPECT_LT(m.a(i), before.a(i) + 1e-15);
    }
    EXPECT_NEAR(m.b(2), 0.05 + 0.1 * (0.04 - 0.05), 1e-15);
    // The second step uses eta(1) = 0.2 + 0.8 e^-0.6.
    MotorMap::Action good = act;
    const MotorMap mid = m;
    EXPECT_TRUE(m.learn(good, v1(0.1), 1.0));
    EXPECT_NEAR(m.wIn(2)(0), mid.wIn(2)(0) + (0.2 + 0.8 * std::exp(-0.6)) * (0.1 - mid.wIn(2)(0)), 1e-14);
}

TEST(MotorMap, FrozenMapDoesNotLearn) {
    MotorMap m(MotorMapParams{}, 4);
    m.setFrozen(true);
    const MotorMap before = m;
    const auto act = m.propose(v1(0.2));
    EXPECT_FALSE(m.learn(act, v1(0.2), 10.0));
    for (int i = 0; i < 9; ++i) {
        EXPECT_EQ(m.wIn(i), before.wIn(i));
        EXPECT_EQ(m.a(i), before.a(i));
        EXPECT_EQ(m.b(i), before.b(i));
    }
}

TEST(MotorMap, SavesAndLoadsExactly) {
    const ScratchDir dir("mm-roundtrip");
    MotorMapParams p;
    p.inputDim = 2;
    MotorMap m(p, 9);
    MotorMap::Action act = m.propose(v2(0.1, 0.57));
    m.learn(act, v2(0.1, 0.57), 0.3);
    const fs::path f = dir / "roundtrip.json";
    m.save(f.string());
    const MotorMap back = MotorMap::load(f.string());
    EXPECT_EQ(back.params().inputDim, 2);
    EXPECT_EQ(back.learningSteps(), 1);
    for (int i = 0; i < 9; ++i) {
        EXPECT_EQ(back.wIn(i), m.wIn(i));
        EXPECT_EQ(back.wOut(i), m.wOut(i));
        EXPECT_EQ(back.a(i), m.a(i));
        EXPECT_EQ(back.b(i), m.b(i));
    }
    EXPECT_EQ(back.params().stallWindows, 0);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(std::ifstream(f).rdbuf()), {}).find("stall_windows"),
              std::string::npos)
        << "the paper's protocol's files stay as they were";
    p.stallWindows = 5;
    MotorMap(p, 9).save(f.string());
    EXPECT_EQ(MotorMap::load(f.string()).params().stallWindows, 5);
    EXPECT_FALSE(MotorMap::load(f.string()).params().fallFailsTrial);
    p.fallFailsTrial = true;
    MotorMap(p, 9).save(f.string());
    EXPECT_TRUE(MotorMap::load(f.string()).params().fallFailsTrial);
}

TEST(MotorMap, CorruptOrIncompatibleFilesAreNamed) {
    const ScratchDir dir("mm-bad");
    const fs::path f = dir / "bad.json";
    auto expectLoadError = [&](const std::string& content, const std::string& needle) {
        std::ofstream(f) << content;
        try {
            MotorMap::load(f.string());
            ADD_FAILURE() << "accepted: " << content;
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
        }
    };
    expectLoadError("{ not json", "not valid JSON");
    expectLoadError(R"({"format": "something-else", "version": 1})", "not a hexafly motor map");
    expectLoadError(R"({"format": "hexafly-motor-map", "version": 7})", "unsupported motor map version 7");
    MotorMap m(MotorMapParams{}, 1);
    m.save(f.string());
    nlohmann::json j = nlohmann::json::parse(std::ifstream(f));
    j["neurons"].erase(j["neurons"].begin());
    expectLoadError(j.dump(), "9 neurons");
    j = nlohmann::json::parse(std::ifstream((m.save(f.string()), f)));
    j["neurons"][3]["w_out"] = {1.0};
    expectLoadError(j.dump(), "sizes do not match");
    j["params"]["rows"] = "three";
    expectLoadError(j.dump(), "bad 'params'");
    expectLoadError("", "not valid JSON");
    EXPECT_THROW(MotorMap::load("/nonexistent/map.json"), std::runtime_error);
    EXPECT_THROW(m.save("/proc/hexafly/map.json"), std::runtime_error);
}

TEST(MotorMap, TheStrictGateRefusesWorseTrialsThatThePaperGateLearns) {
    // b_q < 0 (the winner's recent trials made things worse): a trial with DRF = -0.001 passes
    // Eq. 5.12's DRF > b_q (the default) but not the strict gate's DRF > max(b_q, 0).
    for (const bool strict : {true, false}) {
        MotorMapParams p;
        p.strictImprovement = strict;
        p.lambdaSigmaDeg = 0;
        MotorMap map(p, 7);
        for (int i = 0; i < map.neurons(); ++i)
            map.setExpectation(i, -0.01);
        const MotorMap::Vec in = MotorMap::Vec::Constant(1, 0.05);
        MotorMap::Action a = map.propose(in);
        a.increment(0) += 10.0;  // a different action than w_out, so learning would move it
        const MotorMap::Vec before = map.wOut(a.winner);
        const bool moved = map.learn(a, in, -0.001);
        EXPECT_EQ(moved, !strict) << (strict ? "strict" : "paper");
        EXPECT_EQ(map.wOut(a.winner) == before, strict);
        EXPECT_NEAR(map.b(a.winner), -0.01 + p.rho * (-0.001 + 0.01), 1e-15) << "b is updated either way";
    }
    EXPECT_FALSE(MotorMapParams{}.strictImprovement) << "the printed gate is the default";
}

TEST(MotorMap, ErrorScaledStepsScaleTheIncrementAndLearnTheDirection) {
    MotorMapParams p;
    p.errorScaledSteps = true;
    p.errorScaleBlS = 0.1;
    MotorMap m(p, 2);
    for (int i = 0; i < 9; ++i)
        m.setWeights(i, v1(-0.4 + 0.1 * i), v2(10, -20));
    m.setFrozen(true);
    const MotorMap::Action near = m.propose(v1(0.02));  // winner 4 (w_in 0), |e| = 0.02
    EXPECT_DOUBLE_EQ(near.scale, 0.2);
    EXPECT_NEAR(near.increment(0), 2.0, 1e-12);
    EXPECT_NEAR(near.increment(1), -4.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.propose(v1(0.0)).increment.norm(), 0.0) << "on target: no step";
    EXPECT_DOUBLE_EQ(m.propose(v1(-0.35)).scale, 1.0) << "far off: full step";
    // Learning moves w_out towards the unscaled direction, not the shortened step.
    m.setFrozen(false);
    MotorMap::Action act = m.propose(v1(0.05));
    act.lambda.setZero();
    act.increment = v2(15, 5) * act.scale;
    ASSERT_TRUE(m.learn(act, v1(0.05), 1.0));
    const double e = m.eta(0);
    EXPECT_NEAR(m.wOut(act.winner)(0), 10 + e * (15 - 10), 1e-9);
    EXPECT_NEAR(m.wOut(act.winner)(1), -20 + e * (5 + 20), 1e-9);
}

TEST(MotorMap, SignedStepsTurnRoundAndATiledMapCoversTheTorus) {
    MotorMapParams p;
    p.errorScaledSteps = true;
    p.signedSteps = true;
    p.errorScaleBlS = 0.1;
    MotorMap m(p, 4);
    for (int i = 0; i < 9; ++i)
        m.setWeights(i, v1(0.0), v2(10, -20));
    m.setFrozen(true);
    const MotorMap::Action slow = m.propose(v1(-0.05));
    EXPECT_DOUBLE_EQ(slow.scale, -0.5);
    EXPECT_NEAR(slow.increment(0), -5.0, 1e-12) << "too slow: the step is turned round";
    EXPECT_DOUBLE_EQ(m.propose(v1(0.3)).scale, 1.0);
    m.setFrozen(false);
    MotorMap::Action act = m.propose(v1(-0.05));
    act.lambda.setZero();
    act.increment = v2(-6, 1) * -1.0 * 0.5;  // tried direction (6, -1), turned round and halved
    act.scale = -0.5;
    ASSERT_TRUE(m.learn(act, v1(-0.05), 1.0));
    EXPECT_NEAR(m.wOut(act.winner)(0), 10 + m.eta(0) * (-6 - 10), 1e-9);

    MotorMapParams t;
    t.inputDim = 5;
    t.tiledAngleRadius = 0.1;
    const MotorMap tiled(t, 1);
    const double c60 = 0.1 * std::cos(3.14159265358979323846 / 3), s60 = 0.1 * std::sin(3.14159265358979323846 / 3);
    EXPECT_NEAR(tiled.wIn(0)(1), c60, 1e-12);  // neuron (0, 0): phi2 = phi3 = 60 deg
    EXPECT_NEAR(tiled.wIn(0)(2), s60, 1e-12);
    EXPECT_NEAR(tiled.wIn(0)(3), c60, 1e-12);
    EXPECT_NEAR(tiled.wIn(4)(1), -0.1, 1e-12);  // neuron (1, 1): 180 deg
    EXPECT_NEAR(tiled.wIn(5)(1), c60, 1e-12);   // neuron (1, 2): phi2 = 300 deg
    EXPECT_NEAR(tiled.wIn(5)(2), -s60, 1e-12);
    for (int i = 0; i < 9; ++i) {
        EXPECT_EQ(tiled.wIn(i)(0), 0.0) << "the same error weight: the position picks the winner";
        // torusTileCentreDeg names the phases each neuron stands for (segment starts use it).
        const Eigen::Vector2d c = torusTileCentreDeg(i, 3, 3) * (3.14159265358979323846 / 180.0);
        EXPECT_NEAR(tiled.wIn(i)(1), 0.1 * std::cos(c(0)), 1e-12) << i;
        EXPECT_NEAR(tiled.wIn(i)(4), 0.1 * std::sin(c(1)), 1e-12) << i;
    }
    EXPECT_DOUBLE_EQ(torusTileCentreDeg(5, 3, 3)(0), 300.0);
    EXPECT_DOUBLE_EQ(torusTileCentreDeg(5, 3, 3)(1), 180.0);
    EXPECT_DOUBLE_EQ(torusTileCentreDeg(1, 2, 4)(0), 135.0);
    EXPECT_DOUBLE_EQ(tiled.neighbourhood(0, 2), tiled.neighbourhood(0, 1)) << "the tiling wraps round the torus";
    EXPECT_DOUBLE_EQ(tiled.neighbourhood(0, 6), tiled.neighbourhood(0, 3));
    EXPECT_LT(MotorMap(MotorMapParams{}, 1).neighbourhood(0, 2), tiled.neighbourhood(0, 2))
        << "a plain lattice does not";
}

TEST(MotorMap, AnErrorWithinToleranceTakesNoStepAndTeachesNothing) {
    MotorMapParams p;
    p.errorScaledSteps = true;
    p.errorScaleBlS = 0.25;
    p.toleranceBlS = 0.025;
    MotorMap m(p, 5);
    for (int i = 0; i < 9; ++i)
        m.setWeights(i, v1(-0.4 + 0.1 * i), v2(10, -20));
    const MotorMap::Action in = m.propose(v1(0.02));  // exploring, but within tolerance
    EXPECT_DOUBLE_EQ(in.scale, 0.0);
    EXPECT_DOUBLE_EQ(in.increment.norm(), 0.0) << "no step, not even an exploratory one";
    const double a = m.a(in.winner), b = m.b(in.winner);
    const MotorMap::Vec wOut = m.wOut(in.winner);
    EXPECT_FALSE(m.learn(in, v1(0.02), 1.0)) << "a window after no step is no trial";
    EXPECT_EQ(m.wOut(in.winner), wOut);
    EXPECT_DOUBLE_EQ(m.a(in.winner), a);
    EXPECT_DOUBLE_EQ(m.b(in.winner), b);
    EXPECT_EQ(m.wins(in.winner), 1) << "the neuron still won";
    const MotorMap::Action out = m.propose(v1(0.03));  // just outside: the ordinary scaled step
    EXPECT_NEAR(out.scale, 0.12, 1e-12);
    EXPECT_GT(out.increment.norm(), 0.0);
    EXPECT_DOUBLE_EQ(MotorMapParams{}.toleranceBlS, 0.0) << "no tolerance by default";
    p.toleranceBlS = 1.5;
    EXPECT_THROW(validateMotorMapParams(p), std::invalid_argument);
}

TEST(MotorMap, AFrozenMapStepsWithTheRunsGainAndLearnsWithItsOwn) {
    MotorMapParams p;
    p.errorScaledSteps = true;
    p.signedSteps = true;
    p.errorScaleBlS = 0.25;
    p.stepLengthDeg = 40;
    MotorMap m(p, 5);
    for (int i = 0; i < 9; ++i)
        m.setWeights(i, v1(-0.4 + 0.1 * i), v2(30, -40));
    m.setFrozenErrorScale(0.125);
    const MotorMap::Action learning = m.propose(v1(0.05), 0.05);
    EXPECT_NEAR(learning.scale, 0.2, 1e-12) << "learning: the map's own 0.25 BL/s";
    m.setFrozen(true);
    const MotorMap::Action frozen = m.propose(v1(0.05), 0.05);
    EXPECT_NEAR(frozen.scale, 0.4, 1e-12) << "frozen: the run's 0.125 BL/s";
    EXPECT_NEAR(frozen.increment.norm(), 16.0, 1e-9) << "40 deg x 0.4, along the output";
    EXPECT_NEAR(m.propose(v1(-0.3), -0.3).scale, -1.0, 1e-12) << "clamped as before";
    m.setFrozenErrorScale(0);
    EXPECT_NEAR(m.propose(v1(0.05), 0.05).scale, 0.2, 1e-12) << "0: the map's own gain";
    EXPECT_DOUBLE_EQ(m.params().errorScaleBlS, 0.25) << "nothing of it is the map's";
}

TEST(MotorMap, ASearchFloorEqualToTheInitialAmplitudeKeepsTheSearchWide) {
    MotorMapParams p;
    p.aThreshold = p.aInit;
    MotorMap m(p, 6);
    for (int k = 0; k < 50; ++k) {
        const MotorMap::Action act = m.propose(v1(0.1));
        m.learn(act, v1(0.1), -1.0);
    }
    for (int i = 0; i < m.neurons(); ++i)
        EXPECT_DOUBLE_EQ(m.a(i), p.aInit) << "neuron " << i;
    MotorMapParams paper;
    MotorMap d(paper, 6);
    for (int k = 0; k < 50; ++k)
        d.learn(d.propose(v1(0.1)), v1(0.1), -1.0);
    EXPECT_LT(d.a(d.winner(v1(0.1))), 0.5) << "with the paper's floor the winner's amplitude decays";
}

TEST(MotorMap, InputWeightsLearnOnEveryTrialOnlyWhenAsked) {
    for (const bool always : {false, true}) {
        MotorMapParams p;
        p.inputAlwaysLearns = always;
        MotorMap m(p, 7);
        for (int i = 0; i < 9; ++i)
            m.setWeights(i, v1(-0.4 + 0.1 * i), v2(0, 0));
        MotorMap::Action act = m.propose(v1(0.05));
        const int q = act.winner;
        const MotorMap::Vec before = m.wIn(q), out = m.wOut(q);
        EXPECT_FALSE(m.learn(act, v1(0.05), -1.0)) << "a worse trial";
        EXPECT_EQ(m.wOut(q), out) << "the output stays reward-gated either way";
        if (always)
            EXPECT_NEAR(m.wIn(q)(0), before(0) + m.eta(0) * (0.05 - before(0)), 1e-12);
        else
            EXPECT_EQ(m.wIn(q), before);
    }
    EXPECT_FALSE(MotorMapParams{}.inputAlwaysLearns) << "Eq. 5.12 by default in the class";
}

TEST(MotorMap, AConstantInputRateReplacesEtaForTheInputsOnly) {
    const ScratchDir dir("mm-rate");
    MotorMapParams p;
    p.inputAlwaysLearns = true;
    p.inputRate = 0.02;
    MotorMap m(p, 7);
    for (int i = 0; i < 9; ++i)
        m.setWeights(i, v1(-0.4 + 0.1 * i), v2(0, 0));
    const MotorMap::Action act = m.propose(v1(0.05));
    const int q = act.winner;
    const MotorMap::Vec before = m.wIn(q), beforeNext = m.wIn(q + 1);
    m.learn(act, v1(0.05), 1.0);  // rewarded: the outputs move at eta(0), the inputs at 0.02
    EXPECT_NEAR(m.wIn(q)(0), before(0) + 0.02 * (0.05 - before(0)), 1e-12);
    EXPECT_NEAR(m.wIn(q + 1)(0), beforeNext(0) + 0.02 * m.neighbourhood(q + 1, q) * (0.05 - beforeNext(0)), 1e-12);
    EXPECT_GT(m.wOut(q).norm(), 0.5 * act.increment.norm()) << "the output still learns at eta(0) = 1";
    const std::string file = (dir / "rate_map.json").string();
    m.save(file);
    EXPECT_DOUBLE_EQ(MotorMap::load(file).params().inputRate, 0.02) << "saved with the map";
    p.inputRate = 1.5;
    EXPECT_THROW(MotorMap(p, 1), std::invalid_argument);
}

TEST(MotorMap, FixedInputWeightsStayWhileTheRewardedOutputsLearn) {
    const ScratchDir dir("mm-fixed");
    MotorMapParams p;
    p.inputFixed = true;
    p.inputAlwaysLearns = true;  // overridden: fixed wins
    MotorMap m(p, 7);
    for (int i = 0; i < 9; ++i)
        m.setWeights(i, v1(-0.4 + 0.1 * i), v2(0, 0));
    const MotorMap::Action act = m.propose(v1(0.05));
    const int q = act.winner;
    const MotorMap::Vec before = m.wIn(q);
    EXPECT_TRUE(m.learn(act, v1(0.05), 1.0)) << "a rewarded trial";
    EXPECT_EQ(m.wIn(q), before) << "the input weights never move";
    EXPECT_NEAR((m.wOut(q) - m.eta(0) * act.increment).norm(), 0.0, 1e-12) << "the output learns as before";
    const fs::path f = dir / "fixed.json";
    m.save(f.string());
    EXPECT_TRUE(MotorMap::load(f.string()).params().inputFixed) << "saved with the map";
    EXPECT_FALSE(MotorMapParams{}.inputFixed);
}

TEST(MotorMap, AFrozenMapThatSearchesExploresButNeverLearns) {
    MotorMapParams p;
    p.errorScaledSteps = true;
    p.errorScaleBlS = 0.25;
    MotorMap m(p, 8);
    m.setFrozen(true);
    EXPECT_DOUBLE_EQ(m.propose(v1(0.25)).lambda.norm(), 0.0) << "frozen: greedy";
    m.setSearchWhenFrozen(true);
    const MotorMap::Action act = m.propose(v1(0.25));
    EXPECT_GT(act.lambda.norm(), 0.0) << "frozen_search: explores";
    const MotorMap::Vec wOut = m.wOut(act.winner), wIn = m.wIn(act.winner);
    EXPECT_FALSE(m.learn(act, v1(0.25), 1.0));
    EXPECT_EQ(m.wOut(act.winner), wOut);
    EXPECT_EQ(m.wIn(act.winner), wIn);
    EXPECT_EQ(m.learningSteps(), 0);
}

TEST(MotorMap, AFixedStepLengthMakesTheOutputsDirectionsOnly) {
    const ScratchDir dir("mm-steplength");
    MotorMapParams p;
    p.errorScaledSteps = true;
    p.errorScaleBlS = 0.25;
    p.stepLengthDeg = 30;
    MotorMap m(p, 2);
    for (int i = 0; i < 9; ++i)
        m.setWeights(i, v1(-0.4 + 0.1 * i), v2(3, -4));  // length 5, direction (0.6, -0.8)
    m.setFrozen(true);
    const MotorMap::Action far = m.propose(v1(0.4));  // |e| >= scale: a full step
    EXPECT_DOUBLE_EQ(far.scale, 1.0);
    EXPECT_NEAR(far.increment(0), 18.0, 1e-12);
    EXPECT_NEAR(far.increment(1), -24.0, 1e-12);
    const MotorMap::Action half = m.propose(v1(0.125));  // s = 0.5: half the length
    EXPECT_NEAR(half.increment.norm(), 15.0, 1e-12);
    EXPECT_NEAR(half.increment(0) / half.increment(1), -0.75, 1e-12) << "the output's direction";
    p.stepLengthDeg = 0;  // the default: the output's own length
    MotorMap plain(p, 2);
    for (int i = 0; i < 9; ++i)
        plain.setWeights(i, v1(-0.4 + 0.1 * i), v2(3, -4));
    plain.setFrozen(true);
    EXPECT_NEAR(plain.propose(v1(0.4)).increment.norm(), 5.0, 1e-12);
    // Saved with the map, so that a frozen run steps as the map learned to.
    const fs::path f = dir / "steplength.json";
    m.save(f.string());
    EXPECT_DOUBLE_EQ(MotorMap::load(f.string()).params().stepLengthDeg, 30.0);
    p.stepLengthDeg = -1;
    EXPECT_THROW(validateMotorMapParams(p), std::invalid_argument);
}
