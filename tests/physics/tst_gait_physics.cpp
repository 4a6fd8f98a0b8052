// The gaits issue's physics as tests: the gait speeds' order over seeds, no fall near the
// Table 5.1 gaits, and each ablation switch of the README's table doing what the table says.
// Short runs (4 cycles after the settling one); the 10-seed figures are in the README.
#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/cpg/gait.h"
#include "lab/registry/experiment_spec.h"
#include "lab/registry/registry.h"
#include "lab/runners/landscape_experiment.h"
#include "lab/runners/walking_experiments.h"
#include "physics/friction_basis.h"
#include "tests/physics/physics_test_util.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

struct Speeds {
    std::array<GaitMeasurement, 3> g;
    double v(int k) const { return g[k].speedBlS; }
};

Speeds gaitsWith(const std::map<std::string, json>& params, std::uint64_t seed = 1) {
    ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Gaits);
    s.seed = seed;
    s.cycles = 4;
    applyParams(s, params);
    const hexafly::testing::ScratchDir tmp("gaitphys");
    const fs::path d = tmp / "gaits";
    OutputDir out;
    out.prepare(d);
    const GaitsResult r = runGaitsExperiment(s, out);
    return {r.gaits};
}

using hexafly::testing::stickingRobot;

double heldSlip(const Speeds& s, int k) {
    return s.g[k].slipHeldMm;
}

}  // namespace

TEST(GaitPhysics, OrderAndRatioHoldOverThreeSeeds) {
    const double paper[3] = {0.60, 0.73, 0.77};
    for (std::uint64_t seed : {1, 2, 3}) {
        const Speeds s = gaitsWith({}, seed);
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(s.g[k].upright) << "seed " << seed << " gait " << k;
            EXPECT_NEAR(s.v(k), paper[k], 0.08) << "seed " << seed << " gait " << k << ": Table 5.1 +- 0.08 BL/s";
        }
        EXPECT_GT(s.v(1) - s.v(0), 0.03) << "seed " << seed << ": G2 faster than G1";
        EXPECT_GT(s.v(2) - s.v(1), 0.03) << "seed " << seed << ": G3 faster than G2";
        EXPECT_LE(s.v(0) / s.v(2), 0.85) << "seed " << seed;
    }
}

TEST(GaitPhysics, NoPhasePairWithin30DegOfAGaitFalls) {
    const SimulationConfig sim = ExperimentSpec::forKind(ExperimentKind::Landscape).sim;
    for (Gait g : {Gait::G1, Gait::G2, Gait::G3})
        for (double d2 = -30; d2 <= 30; d2 += 15)
            for (double d3 = -30; d3 <= 30; d3 += 15) {
                const PhasePair p = applyIncrement(gaitPhases(g), {d2, d3});
                const LandscapePoint pt = measureLandscapePoint(sim, p, 1);
                EXPECT_TRUE(pt.upright) << gaitName(g) << " + (" << d2 << ", " << d3 << ")";
            }
}

TEST(GaitPhysics, TheTripodsHeldFeetSlideLeast) {
    // The mechanism: stance feet at different points of their stance push at different
    // velocities; in G1 and G2 the held feet slide against each other, the tripod's agree.
    const Speeds s = gaitsWith({});
    EXPECT_LT(heldSlip(s, 2), 0.6 * heldSlip(s, 0));
    EXPECT_LT(heldSlip(s, 2), 0.6 * heldSlip(s, 1));
}

TEST(GaitPhysics, AdhesionOverTheWholeStanceLosesTheOrder) {
    // Feet the swing gate keeps down after PEP stay glued while their coxa swings forward.
    const Speeds s = gaitsWith({{"physics.adhesion_when", "stance"}});
    const Speeds base = gaitsWith({});
    EXPECT_LT(s.v(1) - s.v(0), 0.3 * (base.v(1) - base.v(0))) << "G2 falls to G1's speed";
    EXPECT_GT(heldSlip(s, 1), 1.3 * heldSlip(base, 1));
    const Speeds st = gaitsWith(stickingRobot({{"physics.adhesion_when", "stance"}}));
    EXPECT_LT(st.v(1), st.v(0)) << "the sticking robot: G2 falls below G1";
}

TEST(GaitPhysics, WithoutAdhesionTheTripodFalls) {
    const Speeds s = gaitsWith({{"physics.adhesion_nN", 0.0}});
    EXPECT_TRUE(s.g[0].upright);
    EXPECT_FALSE(s.g[2].upright) << "the tripod's support triangle is shorter than its stride";
    EXPECT_DOUBLE_EQ(heldSlip(s, 0), 0.0) << "nothing is held";
}

TEST(GaitPhysics, WithoutSwingGatesTheDutyFactorDropsToAHalf) {
    const Speeds off = gaitsWith({{"controller.swing_gates", json::array({0.0, 0.0, 0.0})}});
    const Speeds on = gaitsWith({});
    for (int k = 0; k < 3; ++k) {
        double dOff = 0, dOn = 0;
        for (int j = 0; j < kLegCount; ++j) {
            dOff += off.g[k].dutyFactor[j] / kLegCount;
            dOn += on.g[k].dutyFactor[j] / kLegCount;
        }
        EXPECT_LT(dOff, 0.58) << "gait " << k;
        EXPECT_GT(dOn, 0.62) << "gait " << k;
    }
}

TEST(GaitPhysics, WithoutFrictionTheRobotPaddlesOnTheSpot) {
    const Speeds s = gaitsWith({{"physics.friction", 0.0}});
    const Speeds base = gaitsWith({});
    for (int k = 0; k < 3; ++k) {
        EXPECT_LT(s.v(k), 0.01) << "gait " << k;
        EXPECT_GT(heldSlip(s, k), 1.5 * heldSlip(base, k)) << "gait " << k;
    }
}

TEST(GaitPhysics, ServoGainAndFrictionChangeSpeedsButNotTheOrder) {
    const Speeds base = gaitsWith({});
    for (const auto& [name, value] : std::vector<std::pair<std::string, json>>{
             {"physics.servo_gain_per_s", 30.0}, {"physics.servo_gain_per_s", 120.0}, {"physics.friction", 2.0}}) {
        const Speeds s = gaitsWith({{name, value}});
        EXPECT_NE(s.v(0), base.v(0)) << name << " = " << value << " changes the walk";
        EXPECT_LT(s.v(0), s.v(1)) << name << " = " << value;
        EXPECT_LT(s.v(1), s.v(2)) << name << " = " << value;
    }
    // The sticking robot's speeds do not depend on the friction coefficient (its held feet
    // slide at the Coulomb limit, whose forces balance whatever mu is)...
    const Speeds s1 = gaitsWith(stickingRobot()), s05 = gaitsWith(stickingRobot({{"physics.friction", 0.5}}));
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(s05.v(k), s1.v(k), 0.01) << "gait " << k;
    // ... the slipping robot's do: at mu = 0.5 more feet reach the Coulomb limit and G2
    // outruns the tripod (README, ablations).
    const Speeds p05 = gaitsWith({{"physics.friction", 0.5}});
    EXPECT_GT(p05.v(1), p05.v(2));
}

TEST(GaitPhysics, ASlidingContactsPyramidTurnsWithItsSlip) {
    const Eigen::Vector3d up(0, 0, 1);
    const auto d = slipDirection(up, {3, 4, 7}, 1e-3);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR((*d - Eigen::Vector3d(0.6, 0.8, 0)).norm(), 0, 1e-12) << "the normal part is not slip";
    EXPECT_FALSE(slipDirection(up, {1e-4, 0, 5}, 1e-3)) << "slower than the sliding speed: it sticks";
    EXPECT_FALSE(slipDirection(up, {std::nan(""), 1, 0}, 1e-3));
    const Eigen::Vector3d n = Eigen::Vector3d(1, 0, 1).normalized();
    const auto e = slipDirection(n, {0, 2, 0}, 1e-3);
    ASSERT_TRUE(e.has_value());
    EXPECT_NEAR(e->dot(n), 0, 1e-12);
    EXPECT_NEAR(e->norm(), 1, 1e-12);
}

TEST(GaitPhysics, ASlipAlignedPyramidDoesNotMakeTheRobotMonostable) {
    // The README's finding: with the pyramid along each foot's slip (no corners at the world's
    // axes), G1 from rest still walks in one of two modes, which one depending on the seed.
    const json slip = "slip_aligned";
    const Speeds a = gaitsWith(stickingRobot({{"physics.friction_pyramid", slip}}), 1);
    const Speeds b = gaitsWith(stickingRobot({{"physics.friction_pyramid", slip}}), 4);
    for (int k = 0; k < 3; ++k)
        EXPECT_TRUE(a.g[k].upright && b.g[k].upright) << "gait " << k;
    EXPECT_GT(std::abs(a.v(0) - b.v(0)), 0.08) << "G1 seeds 1 and 4: " << a.v(0) << ", " << b.v(0);
    EXPECT_LT(std::abs(a.v(2) - b.v(2)), 0.02) << "the tripod is one mode";
    const Speeds base1 = gaitsWith(stickingRobot(), 1), base4 = gaitsWith(stickingRobot(), 4);
    EXPECT_LT(std::abs(base1.v(0) - base4.v(0)), 0.01) << "world axes: G1 from rest is one mode";
}

TEST(GaitPhysics, WithPadSlipTheSpeedComesFromTheForceBalance) {
    // The README's "pad slip": a contact that slides at slip x its force below the friction
    // limit (the default, 3e-4). All three legs of a side in phase (0, 0) then barely walk,
    // where the sticking feet carry the robot at the usual speed; G1 < G2 < G3 holds.
    SimulationConfig sim = ExperimentSpec::forKind(ExperimentKind::Landscape).sim;
    ASSERT_EQ(sim.world.contact.slip, 3e-4);
    const LandscapePoint slipping = measureLandscapePoint(sim, {0, 0}, 1);
    sim.world.contact.slip = 0;
    const double stiff = measureLandscapePoint(sim, {0, 0}, 1).speedBlS;
    EXPECT_GT(stiff, 0.5);
    EXPECT_TRUE(slipping.upright);
    EXPECT_LT(slipping.speedBlS, 0.2);
    const Speeds s = gaitsWith({});
    EXPECT_GT(s.v(1) - s.v(0), 0.03);
    EXPECT_GT(s.v(2) - s.v(1), 0.03);
}
