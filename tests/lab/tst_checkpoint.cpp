// Checkpoints: a simulation's saved state loaded into a fresh one continues bit for bit as
// the original does (after a rebuild of the robot too), and bad states are refused.
#include <gtest/gtest.h>

#include "lab/registry/experiment_spec.h"
#include "physics/simulation.h"

using namespace hexafly;

namespace {
std::string stateOf(const Simulation& s) {
    StateWriter w;
    s.saveState(w);
    return w.data();
}

// Equal states, or where they first differ (not the bytes: they are binary).
::testing::AssertionResult sameState(const std::string& a, const std::string& b) {
    if (a == b)
        return ::testing::AssertionSuccess();
    std::size_t k = 0;
    while (k < a.size() && k < b.size() && a[k] == b[k])
        ++k;
    return ::testing::AssertionFailure() << "states of " << a.size() << " and " << b.size()
                                         << " bytes first differ at byte " << k;
}

void load(Simulation& s, const std::string& state) {
    StateReader r(state);
    s.loadState(r);
    EXPECT_TRUE(r.atEnd());
}
}  // namespace

TEST(Checkpoint, AFreshSimulationContinuesBitForBit) {
    const SimulationConfig config = learningSimulationConfig();
    Simulation a(config, 3);
    a.runUntil(4.0);
    const std::string saved = stateOf(a);
    a.runUntil(30.0);  // long enough for any difference to grow (contacts make the walk chaotic)
    Simulation b(config, 3);
    load(b, saved);
    EXPECT_TRUE(sameState(stateOf(b), saved)) << "loading and saving again changes nothing";
    EXPECT_EQ(b.stepCount(), std::llround(4.0 / config.world.dt));
    b.runUntil(30.0);
    EXPECT_TRUE(sameState(stateOf(a), stateOf(b))) << "the loaded simulation diverged from the original";
    EXPECT_EQ(a.snapshot().body.xyz.x(), b.snapshot().body.xyz.x());
}

TEST(Checkpoint, ARightedRobotIsRebuiltAsItWasBuilt) {
    const SimulationConfig config = learningSimulationConfig();
    Simulation a(config, 5);
    a.runUntil(2.0);
    a.rightRobot(true);
    a.runUntil(3.0);
    const std::string saved = stateOf(a);
    a.runUntil(6.0);
    Simulation b(config, 5);
    load(b, saved);
    b.runUntil(6.0);
    EXPECT_TRUE(sameState(stateOf(a), stateOf(b)));
}

TEST(Checkpoint, LoadingIntoTheSameSimulationRollsItBack) {
    const SimulationConfig config = learningSimulationConfig();
    Simulation a(config, 7);
    a.runUntil(2.0);
    const std::string saved = stateOf(a);
    a.runUntil(5.0);
    const std::string at5 = stateOf(a);
    load(a, saved);
    EXPECT_TRUE(sameState(stateOf(a), saved)) << "loading and saving again changes nothing";
    a.runUntil(5.0);
    EXPECT_TRUE(sameState(stateOf(a), at5));
}

TEST(Checkpoint, BadStatesAreRefused) {
    Simulation a(learningSimulationConfig(), 1);
    const std::string saved = stateOf(a);
    for (std::size_t cut : {std::size_t(0), std::size_t(10), saved.size() / 2, saved.size() - 1}) {
        StateReader r(std::string_view(saved).substr(0, cut));
        EXPECT_THROW(a.loadState(r), CheckpointError) << "truncated at " << cut;
    }
    std::string other = saved;
    other[20] ^= 0x5a;  // inside the format tag
    StateReader r(other);
    EXPECT_THROW(a.loadState(r), CheckpointError);
}

TEST(Checkpoint, SubstepsChangeThePhysicsUntilTheirEnd) {
    const SimulationConfig config = learningSimulationConfig();
    Simulation a(config, 2), b(config, 2);
    b.setSubsteps(4, 50);
    EXPECT_EQ(b.substeps(), 4);
    a.runUntil(1.0);
    b.runUntil(1.0);
    EXPECT_EQ(b.substeps(), 1);
    EXPECT_FALSE(sameState(stateOf(a), stateOf(b)));
    EXPECT_NEAR(a.snapshot().body.xyz.x(), b.snapshot().body.xyz.x(), 0.5) << "the same walk, finer physics";
    EXPECT_THROW(b.setSubsteps(0, 10), std::invalid_argument);
}

TEST(Checkpoint, AMotorMapStateOfAnotherShapeIsRefused) {
    MotorMapParams small;
    small.rows = small.cols = 2;
    MotorMap a(MotorMapParams{}, 1), b(small, 1);
    StateWriter w;
    a.state(w);
    StateReader r(w.data());
    EXPECT_THROW(b.state(r), CheckpointError) << "a 3x3 map's state loaded into a 2x2 map";
    StateReader again(w.data());
    MotorMap c(MotorMapParams{}, 2);
    c.state(again);
    EXPECT_EQ(c.wIn(4), a.wIn(4));
    EXPECT_EQ(c.wins(8), a.wins(8));
}
