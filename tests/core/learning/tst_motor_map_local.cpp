// Tests for the local linear Motor Map (MotorMapParams::localLinear, core/learning/motor_map.cpp):
// each neuron's output w_out + A u, u the phases' offset from the neuron's own phases; a fresh
// one acts as the constant map; NLMS learns a direction that turns inside a tile, which the
// constant map cannot; the file, the checkpoint and the parameter checks.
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
MotorMapParams tiled(bool local) {
    MotorMapParams p = maptest::tiledMapParams();
    p.localLinear = local;
    return p;
}

/// A landscape whose slower direction turns inside G1's tile (centre 300, 180 deg): towards a
/// valley floor at phi2 = 280 from either side, and up phi3. Tries directions there, rewarded
/// when they point the landscape's way, as the speed learner would report them.
void teachTheValley(MotorMap& m, int trials) {
    for (int k = 0; k < trials; ++k) {
        const double phi2 = 250.0 + 60.0 * double(k % 7) / 6.0;  // 250..310 deg, both sides of the floor
        const double phi3 = 160.0 + 40.0 * double(k % 5) / 4.0;
        MotorMap::Action a = m.propose(at(phi2, phi3));
        MotorMap::Vec valley(2);
        valley << (280.0 - phi2) * 0.8, 20.0;  // what improved
        a.increment = valley * a.scale;
        m.learn(a, at(phi2, phi3), 1.0);
    }
}
}  // namespace

TEST(MotorMapLocal, AFreshLocalMapProposesWhatTheConstantMapDoes) {
    MotorMap plain(tiled(false), 7), local(tiled(true), 7);
    for (double phi2 : {10.0, 170.0, 295.0})
        for (double phi3 : {40.0, 200.0}) {
            const MotorMap::Action a = plain.propose(at(phi2, phi3)), b = local.propose(at(phi2, phi3));
            EXPECT_EQ(a.winner, b.winner);
            EXPECT_EQ(a.increment, b.increment) << "A = 0: the same step, the same draws";
        }
    for (int i = 0; i < local.neurons(); ++i)
        EXPECT_EQ(local.jacobian(i), Eigen::Matrix2d::Zero());
}

TEST(MotorMapLocal, TheOffsetIsMeasuredFromTheNeuronsPhasesRoundTheTorus) {
    const MotorMap m(tiled(true), 1);
    // Neuron 0 sits at (60, 60) deg, neuron 5 at (300, 180).
    const Eigen::Vector2d u = m.phaseOffset(0, at(30.0, 90.0));
    EXPECT_NEAR(u(0), -1.0, 1e-9) << "30 deg below, in units of 30 deg";
    EXPECT_NEAR(u(1), 1.0, 1e-9);
    const Eigen::Vector2d w = m.phaseOffset(5, at(15.0, 180.0));  // 300 + 75 = 375 = 15 deg
    EXPECT_NEAR(w(0), 2.5, 1e-9) << "the offset wraps round 360 deg";
    EXPECT_NEAR(w(1), 0.0, 1e-9);
    EXPECT_EQ(MotorMap(tiled(false), 1).phaseOffset(5, at(15.0, 180.0)), Eigen::Vector2d::Zero())
        << "a constant map has no offsets";
}

TEST(MotorMapLocal, ALocalMapLearnsADirectionThatTurnsInsideATile) {
    MotorMap plain(tiled(false), 3), local(tiled(true), 3);
    teachTheValley(plain, 400);
    teachTheValley(local, 400);
    plain.setFrozen(true);
    local.setFrozen(true);
    // Either side of the floor (phi2 = 280), inside the same tile (neuron 5: 240-360 deg).
    const MotorMap::Action left = local.propose(at(255.0, 180.0)), right = local.propose(at(305.0, 180.0));
    ASSERT_EQ(left.winner, 5);
    ASSERT_EQ(right.winner, 5);
    EXPECT_GT(left.increment(0), 5.0) << "left of the floor: towards it, up phi2";
    EXPECT_LT(right.increment(0), -5.0) << "right of the floor: towards it, down phi2";
    EXPECT_GT(left.increment(1), 10.0);
    EXPECT_GT(right.increment(1), 10.0);
    EXPECT_NEAR(local.jacobian(5)(0, 0), -0.8 * 30.0, 3.0) << "d(dphi2)/du2: -0.8 deg per deg, per 30 deg";
    // The constant map proposes one direction for the whole tile: wrong on one side.
    const double pl = plain.propose(at(255.0, 180.0)).increment(0), pr = plain.propose(at(305.0, 180.0)).increment(0);
    EXPECT_DOUBLE_EQ(pl, pr);
}

TEST(MotorMapLocal, TheJacobiansSurviveTheFileAndTheCheckpoint) {
    const ScratchDir dir("mml");
    MotorMap m(tiled(true), 3);
    teachTheValley(m, 60);
    const fs::path f = dir / "map.json";
    m.save(f.string());
    const MotorMap back = MotorMap::load(f.string());
    EXPECT_TRUE(back.params().localLinear);
    for (int i = 0; i < m.neurons(); ++i)
        EXPECT_EQ(back.jacobian(i), m.jacobian(i)) << "neuron " << i;
    EXPECT_NE(m.jacobian(5), Eigen::Matrix2d::Zero());

    maptest::expectBadNeuronField(f.string(), 4, "jacobian", {1.0, 2.0, 3.0});
    fs::remove(f);

    MotorMap plain(tiled(false), 3);
    plain.save(f.string());
    const nlohmann::json pj = nlohmann::json::parse(std::ifstream(f));
    EXPECT_FALSE(pj["params"].contains("local_linear")) << "other maps' files stay as they were";
    EXPECT_FALSE(pj["neurons"][0].contains("jacobian"));

    MotorMap restored(tiled(true), 99);
    EXPECT_TRUE(maptest::restoreState(m, restored));
    EXPECT_EQ(restored.jacobian(5), m.jacobian(5));
    MotorMap constant(tiled(false), 99);
    EXPECT_FALSE(maptest::restoreState(m, constant))
        << "a local map's state is longer than a constant map's (the checkpoint's end check)";
}

TEST(MotorMapLocal, ALocalMapNeedsThePhasesAsInput) {
    MotorMapParams p;
    p.localLinear = true;
    EXPECT_THROW(MotorMap(p, 1), std::invalid_argument);
    EXPECT_THROW(MotorMap(tiled(false), 1).setJacobian(0, Eigen::Matrix2d::Identity()), std::invalid_argument);
}

TEST(MotorMapLocal, BlendedStepsChangeSmoothlyAcrossATileBoundary) {
    MotorMapParams p = tiled(false);
    p.blendDeg = 20.0;
    MotorMap m(p, 1);
    MotorMap::Vec left(2), right(2);
    left << 10.0, 0.0;
    right << -10.0, 4.0;
    for (int i = 0; i < m.neurons(); ++i)
        m.setWeights(i, m.wIn(i), i % 3 == 1 ? left : right);  // tile 4 (120-240 deg) points up phi2, tile 5 down
    m.setFrozen(true);
    // Tiles 4 and 5 meet at phi2 = 240: there the step is their average, only the shared phi3 part.
    const MotorMap::Vec atBoundary = m.blendedOutput(m.winner(at(240.0, 180.0)), at(240.0, 180.0));
    EXPECT_NEAR(atBoundary(0), 0.0, 1e-9);
    EXPECT_NEAR(atBoundary(1), 2.0, 1e-9);
    const MotorMap::Vec inside = m.blendedOutput(4, at(180.0, 180.0));  // a tile's centre: its own output
    EXPECT_NEAR(inside(0), 10.0, 1e-6);
    EXPECT_NEAR(inside(1), 0.0, 1e-6);
    double last = 11.0;  // from tile 4's centre to tile 5's, the phi2 step falls steadily
    for (double phi2 = 180.0; phi2 <= 300.0; phi2 += 5.0) {
        const double now = m.blendedOutput(m.winner(at(phi2, 180.0)), at(phi2, 180.0))(0);
        EXPECT_LT(now, last) << "at " << phi2;
        last = now;
    }
    p.blendDeg = 0.0;
    MotorMap plain(p, 1);
    for (int i = 0; i < plain.neurons(); ++i)
        plain.setWeights(i, plain.wIn(i), i % 3 == 1 ? left : right);
    EXPECT_DOUBLE_EQ(plain.blendedOutput(4, at(239.0, 180.0))(0), 10.0) << "winner-take-all: a jump at the boundary";

    MotorMapParams bad;
    bad.blendDeg = 20.0;  // the error alone as input: no phases to blend by
    EXPECT_THROW(MotorMap(bad, 1), std::invalid_argument);
}
