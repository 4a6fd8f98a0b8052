// Tests for physics/simulation.cpp and lab/runners/walking_experiments.cpp:
// determinism, blow-up detection, long-walk stability, and the gait speeds as measured.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lab/registry/experiment_spec.h"
#include "lab/runners/walking_experiments.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
namespace fs = std::filesystem;

namespace {
std::string hashOf(std::uint64_t seed, double seconds, Gait gait = Gait::G2) {
    SimulationConfig c = defaultSimulationConfig();
    c.controller.phases = gaitPhases(gait);
    Simulation s(c, seed);
    TrajectoryHash h;
    while (s.time() < seconds)
        s.step(), h.add(s.snapshot());
    return h.hex();
}

double speedOf(const PhasePair& p, double cycles = 6, std::uint64_t seed = 1) {
    SimulationConfig c = defaultSimulationConfig();
    c.controller.phases = p;
    Simulation s(c, seed);
    s.runUntil(1.5);
    const Eigen::Vector3d p0 = s.snapshot().body.xyz;
    s.runUntil(1.5 * (1 + cycles));
    return (s.snapshot().body.xyz - p0).head<2>().norm() / (1.5 * cycles) / s.bodyLength();
}
}  // namespace

TEST(Simulation, SameSeedSameTrajectoryBitForBit) {
    const std::string a = hashOf(7, 6.0), b = hashOf(7, 6.0);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, hashOf(8, 6.0)) << "another seed starts the CPG elsewhere";
}

TEST(Simulation, TimeIsStepCountTimesDt) {
    SimulationConfig c = defaultSimulationConfig();
    Simulation s(c, 1);
    for (int i = 0; i < 777; ++i)
        s.step();
    EXPECT_EQ(s.stepCount(), 777);
    EXPECT_EQ(s.snapshot().step, 777);
    EXPECT_DOUBLE_EQ(s.time(), 777 * c.world.dt);
}

TEST(Simulation, BlowUpIsDetectedWithItsStepAndStops) {
    SimulationConfig c = defaultSimulationConfig();
    c.world.maxLinearSpeed = 0.5;  // mm/s: walking exceeds it within the first steps
    Simulation s(c, 1);
    try {
        for (int i = 0; i < 1000; ++i)
            s.step();
        FAIL() << "no blow-up detected";
    } catch (const SimulationBlowUp& e) {
        EXPECT_GT(e.step, 0);
        EXPECT_EQ(e.step, s.stepCount());
        EXPECT_NE(std::string(e.what()).find("at step " + std::to_string(e.step)), std::string::npos) << e.what();
    }
    EXPECT_TRUE(s.stopped());
    EXPECT_THROW(s.step(), std::logic_error);
}

TEST(Simulation, NonFiniteStateIsABlowUp) {
    SimulationConfig c = defaultSimulationConfig();
    c.world.gravity = 1e308;  // overflows to inf within a step
    Simulation s(c, 1);
    EXPECT_THROW(
        {
            for (int i = 0; i < 10; ++i)
                s.step();
        },
        SimulationBlowUp);
}

TEST(Simulation, InvalidConfigurationsNameTheField) {
    SimulationConfig c = defaultSimulationConfig();
    c.world.dt = 0.5;
    try {
        Simulation s(c, 1);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("world.dt"), std::string::npos) << e.what();
    }
    c = defaultSimulationConfig();
    c.world.dt = -0.001;
    EXPECT_THROW(Simulation(c, 1), std::invalid_argument);
    c = defaultSimulationConfig();
    c.arena.walls = true;
    c.arena.size = 60;
    c.arena.obstacles.push_back({100, 0, 5, 5, 3});
    EXPECT_THROW(Simulation(c, 1), std::invalid_argument);
    c = defaultSimulationConfig();
    c.robotFile = "/nonexistent.urdf";
    EXPECT_THROW(Simulation(c, 1), RobotFileError);
}

TEST(Simulation, LongWalkStaysUprightAndFinite) {
    SimulationConfig c = defaultSimulationConfig();
    c.controller.phases = gaitPhases(Gait::G1);
    Simulation s(c, 11);
    bool upright = true;
    double maxZ = 0;
    while (s.time() < 300.0) {
        s.step();
        upright = upright && s.snapshot().upright;
        maxZ = std::max(maxZ, s.snapshot().body.xyz.z());
    }
    EXPECT_TRUE(upright);
    EXPECT_LT(maxZ, 1.2) << "mm: the body never rears up";
    EXPECT_GT(s.snapshot().body.xyz.head<2>().norm(), 300.0 * 0.4 * 2.5) << "walked at least 0.4 BL/s";
}

TEST(Simulation, HeadRaysSeeAWall) {
    SimulationConfig c = defaultSimulationConfig();
    c.arena.walls = true;
    c.arena.size = 20;  // wall at x = 10 mm; head ray starts ~0.5 mm ahead of the thorax origin
    Simulation s(c, 1);
    ASSERT_EQ(s.snapshot().rayDistance.size(), 3u);
    s.step();
    EXPECT_NEAR(s.snapshot().rayDistance[1], 10.0 - 0.5, 0.1);
    c.arena.walls = false;
    c.arena.size = 1000;
    Simulation open(c, 1);
    open.step();
    EXPECT_DOUBLE_EQ(open.snapshot().rayDistance[1], c.sensors.rayLength) << "nothing in range";
}

TEST(Gaits, SpeedsOrderG1BelowG2BelowG3) {
    const hexafly::testing::ScratchDir tmp("sim-gaits");
    const fs::path d = tmp / "gaits";
    OutputDir out;
    out.prepare(d);
    ExperimentSpec cfg = ExperimentSpec::forKind(ExperimentKind::Gaits);
    cfg.cycles = 8;
    const GaitsResult r = runGaitsExperiment(cfg, out);
    for (const auto& g : r.gaits) {
        EXPECT_TRUE(g.upright);
        EXPECT_GT(g.stanceAgreement, 0.9);
        for (double duty : g.dutyFactor)
            EXPECT_GT(duty, 0.4);
    }
    EXPECT_LT(r.gaits[0].speedBlS, r.gaits[1].speedBlS);
    EXPECT_LT(r.gaits[1].speedBlS, r.gaits[2].speedBlS);
    // The paper's range is 0.60-0.77 BL/s; the robot's speeds are within 0.55-0.85.
    for (const auto& g : r.gaits) {
        EXPECT_GT(g.speedBlS, 0.55);
        EXPECT_LT(g.speedBlS, 0.85);
    }
    std::ifstream in(d / "summary.json");
    const auto j = nlohmann::json::parse(in);
    for (const char* g : {"G1", "G2", "G3"})
        for (const char* key : {"speed_bl_s", "duty_factor", "stance_agreement", "upright"})
            EXPECT_TRUE(j["gaits"][g].contains(key)) << g << "." << key;
    EXPECT_TRUE(fs::exists(d / "gaits.csv"));
}

TEST(Gaits, ThePhaseLandscapeIsNotFlat) {
    const double tripod = speedOf(gaitPhases(Gait::G3));
    const double slow = speedOf({45, 90});    // the landscape's slow slope (0.41 BL/s)
    const double fast = speedOf({135, 225});  // its fastest point (0.80 BL/s), off the gait line
    const double side = speedOf({0, 0});      // the three legs of a side in phase (0.11 BL/s)
    EXPECT_GT(tripod - slow, 0.2) << "BL/s";
    EXPECT_GT(fast, tripod) << "BL/s";
    EXPECT_LT(side, 0.2) << "BL/s";
}

// The feet's contact forces (ODE's joint feedback) carry the robot: averaged over whole
// stepping cycles, their vertical sum is its weight (adhesion off, so nothing else pulls the
// feet down; the body touching the floor now and then takes the rest); they vanish in the air.
TEST(Simulation, TheFeetsContactForcesCarryTheRobotsWeight) {
    SimulationConfig c = defaultSimulationConfig();
    c.world.adhesion.enabled = false;
    Simulation sim(c, 3);
    sim.runUntil(2 * c.controller.stepPeriodS);  // settled
    double sum = 0;
    int n = 0;
    bool airborneZero = true;
    while (sim.time() < 6 * c.controller.stepPeriodS) {
        sim.step();
        const SimSnapshot& s = sim.snapshot();
        for (int j = 0; j < kLegCount; ++j) {
            sum += s.footForce[j].z();
            if (!s.footContact[j] && s.footForce[j].norm() > 1e-9 && s.footPosition[j].z() > 0.2)
                airborneZero = false;
        }
        ++n;
    }
    const double weight = sim.robot().totalMass() * c.world.gravity;
    EXPECT_NEAR(sum / n, weight, 0.1 * weight) << "mean vertical foot force " << sum / n << " nN, weight " << weight;
    EXPECT_TRUE(airborneZero) << "a foot high in the air carries a force";
}
