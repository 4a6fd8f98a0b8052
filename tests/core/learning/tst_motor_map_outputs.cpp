// Tests for the Motor Map outputs that keep more than the last few rewarded trials
// (core/learning/motor_map.cpp). outputMean: the output is exactly the neighbourhood-weighted
// mean of every rewarded direction, where Eq. 5.12's rate forgets the early ones; unrewarded
// trials leave it. outputSlope: the output points down the least-squares slope of the speed
// changes of every trial, rewarded or not. Files, checkpoints and parameter checks of both.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/state_archive.h"
#include "core/learning/motor_map.h"
#include "tests/core/learning/tiled_map.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;
using maptest::at;

namespace {
MotorMapParams tiled(bool mean) {
    MotorMapParams p = maptest::tiledMapParams();
    p.outputMean = mean;
    return p;
}

/// Tries `direction` at G1's tile's centre (neuron 5) and reports it with reward change drf.
void teach(MotorMap& m, double d2, double d3, double drf) {
    MotorMap::Action a = m.propose(at(300.0, 180.0));
    MotorMap::Vec d(2);
    d << d2, d3;
    a.increment = d * a.scale;
    m.learn(a, at(300.0, 180.0), drf);
}
}  // namespace

TEST(MotorMapMean, TheOutputIsTheMeanOfEveryRewardedDirection) {
    MotorMap mean(tiled(true), 5), recent(tiled(false), 5);
    for (int k = 0; k < 15; ++k) {  // ten trials rewarded up phi2, then five up phi3
        const double d2 = k < 10 ? 40.0 : 0.0, d3 = k < 10 ? 0.0 : 40.0;
        teach(mean, d2, d3, 1.0);
        teach(recent, d2, d3, 1.0);
    }
    // Neuron 5 won every trial (its neighbourhood factor 1): its output is the plain mean.
    EXPECT_NEAR(mean.wOut(5)(0), 400.0 / 15.0, 1e-9);
    EXPECT_NEAR(mean.wOut(5)(1), 200.0 / 15.0, 1e-9);
    EXPECT_NEAR(mean.outputMass(5), 15.0, 1e-12);
    // Eq. 5.12's rate (floor 0.2) keeps mostly the last five: up phi3 more than up phi2.
    EXPECT_GT(recent.wOut(5)(1), recent.wOut(5)(0));
    EXPECT_GT(recent.wOut(5)(1), mean.wOut(5)(1) + 10.0);
    // A neighbour moved only by neuron 5's trials holds the same mean (one shared factor).
    EXPECT_NEAR(mean.wOut(4)(0), 400.0 / 15.0, 1e-9);
    EXPECT_NEAR(mean.outputMass(4), 15.0 * mean.neighbourhood(4, 5), 1e-12);
    EXPECT_EQ(recent.outputMass(5), 0.0) << "no mass without outputMean";
}

TEST(MotorMapMean, AnUnrewardedTrialLeavesTheOutput) {
    MotorMap m(tiled(true), 5);
    teach(m, 40, 0, 1.0);
    const MotorMap::Vec before = m.wOut(5);
    teach(m, -40, 0, -1.0);  // worse: not learned
    EXPECT_EQ(m.wOut(5), before);
    EXPECT_NEAR(m.outputMass(5), 1.0, 1e-12);
    EXPECT_NEAR(before(0), 40.0, 1e-9) << "the first rewarded trial replaces the random start";
}

TEST(MotorMapMean, TheMeanSurvivesTheFileAndTheCheckpoint) {
    const ScratchDir dir("mmm");
    MotorMap m(tiled(true), 3);
    teach(m, 40, 0, 1.0);
    teach(m, 0, 40, 1.0);
    const fs::path f = dir / "map.json";
    m.save(f.string());
    MotorMap back = MotorMap::load(f.string());
    EXPECT_TRUE(back.params().outputMean);
    for (int i = 0; i < m.neurons(); ++i)
        EXPECT_EQ(back.outputMass(i), m.outputMass(i)) << "neuron " << i;
    teach(m, -40, 0, 1.0);
    teach(back, -40, 0, 1.0);
    EXPECT_NEAR(back.wOut(5)(0), m.wOut(5)(0), 1e-9) << "a loaded map goes on averaging where it was";

    maptest::expectBadNeuronField(f.string(), 2, "output_mass", -1.0);
    MotorMap(tiled(false), 3).save(f.string());
    const nlohmann::json pj = nlohmann::json::parse(std::ifstream(f));
    EXPECT_FALSE(pj["params"].contains("output_mean")) << "other maps' files stay as they were";
    EXPECT_FALSE(pj["neurons"][0].contains("output_mass"));

    MotorMap restored(tiled(true), 99);
    EXPECT_TRUE(maptest::restoreState(m, restored));
    EXPECT_EQ(restored.outputMass(5), m.outputMass(5));
    EXPECT_EQ(restored.wOut(5), m.wOut(5));
}

TEST(MotorMapMean, AMeanOutputIsNotALocalLinearMap) {
    MotorMapParams p = tiled(true);
    p.localLinear = true;
    EXPECT_THROW(MotorMap(p, 1), std::invalid_argument);
}

namespace {
MotorMapParams slopeParams() {
    MotorMapParams p = maptest::tiledMapParams();
    p.outputSlope = true;
    p.stepLengthDeg = 40;
    return p;
}

/// Tries steps in many directions at G1's tile's centre on a plane v = g . phi, reporting each
/// step's speed change; the reward gate fails for all of them (drf = -1).
void probePlane(MotorMap& m, const Eigen::Vector2d& g, int trials) {
    for (int k = 0; k < trials; ++k) {
        MotorMap::Action a = m.propose(at(300.0, 180.0));
        const double angle = 2.0 * 3.14159265358979323846 * double(k) / double(trials) + 0.3;
        a.increment = MotorMap::Vec(2);
        a.increment << 20.0 * std::cos(angle), 20.0 * std::sin(angle);
        a.scale = 0.5;
        m.learn(a, at(300.0, 180.0), -1.0, g.dot(a.increment.head<2>()));
    }
}
}  // namespace

TEST(MotorMapSlope, TheOutputPointsDownTheFittedSlopeFromEveryTrial) {
    MotorMap m(slopeParams(), 4);
    const Eigen::Vector2d g(-0.004, 0.002);  // BL/s per deg
    probePlane(m, g, 12);
    EXPECT_NEAR(m.slope(5)(0), g(0), 1e-5) << "least squares recovers the plane (ridge 1 deg^2)";
    EXPECT_NEAR(m.slope(5)(1), g(1), 1e-5);
    const Eigen::Vector2d down = -40.0 * g.normalized();
    EXPECT_NEAR(m.wOut(5)(0), down(0), 0.01) << "no trial was rewarded: the slope is learned anyway";
    EXPECT_NEAR(m.wOut(5)(1), down(1), 0.01);
    EXPECT_NEAR(m.wOut(4).head<2>().normalized().dot(down.normalized()), 1.0, 1e-6)
        << "a neighbour with no trial of its own takes the winner's slope";
}

TEST(MotorMapSlope, AnUnmeasuredTrialTeachesNoSlope) {
    MotorMap m(slopeParams(), 4);
    const MotorMap::Vec before = m.wOut(5);
    MotorMap::Action a = m.propose(at(300.0, 180.0));
    m.learn(a, at(300.0, 180.0), 1.0);  // no speed change given (a failed trial)
    EXPECT_EQ(m.wOut(5), before);
    EXPECT_EQ(m.slope(5), Eigen::Vector2d::Zero());
}

TEST(MotorMapSlope, TheFitSurvivesTheFileAndTheCheckpoint) {
    const ScratchDir dir("mms");
    MotorMap m(slopeParams(), 4);
    probePlane(m, Eigen::Vector2d(0.003, 0.001), 5);
    const fs::path f = dir / "map.json";
    m.save(f.string());
    MotorMap back = MotorMap::load(f.string());
    EXPECT_TRUE(back.params().outputSlope);
    EXPECT_NEAR((back.slope(5) - m.slope(5)).norm(), 0.0, 1e-15);
    maptest::expectBadNeuronField(f.string(), 3, "slope_moments", {-1.0, 0.0, 1.0, 0.0, 0.0});  // Sxx < 0
    MotorMap restored(slopeParams(), 99);
    EXPECT_TRUE(maptest::restoreState(m, restored));
    EXPECT_EQ(restored.slope(5), m.slope(5));
}

TEST(MotorMapSlope, SlopeOutputsNeedSignedSteps) {
    MotorMapParams p = slopeParams();
    p.signedSteps = false;
    EXPECT_THROW(MotorMap(p, 1), std::invalid_argument);
    p = slopeParams();
    p.outputMean = true;
    EXPECT_THROW(MotorMap(p, 1), std::invalid_argument);
}
