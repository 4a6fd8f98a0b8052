// A blow-up in a learning run rolls it back to its last checkpoint and replays from there with
// finer physics: the files go on from the checkpoint as if the failed stretch never happened.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/io/output_dir.h"
#include "lab/registry/registry.h"
#include "lab/runners/learning_experiments.h"
#include "lab/runners/walking_experiments.h"
#include "tests/physics/physics_test_util.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {
std::vector<std::string> lines(const fs::path& f) {
    std::ifstream in(f);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);)
        out.push_back(l);
    return out;
}

double firstField(const std::string& line) {
    return std::stod(line.substr(0, line.find(',')));
}

LearnResult learn(const fs::path& dir, double maxLinkSpeed) {
    ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Learn);
    s.durationS = 60;
    s.seed = 1;
    s.checkpointS = 5;
    // The paper's error-only map and the reversed-coxa turn, as when the limit below was found.
    applyParams(s, {{"learning.map_input", "error"},
                    {"learning.steps", "error"},
                    {"learning.input_update", "rewarded"},
                    {"learning.turn_whole_leg", false},
                    {"learning.turn_in_swing", false},
                    {"learning.search_floor", 0.8},
                    {"learning.gate", "strict"},
                    {"learning.tolerance_bl_s", 0.025},
                    {"learning.confirm_windows", 2}});
    s.map.stepLengthDeg = 0;  // the trajectory the speed limit below was found on (the rule is not under test)
    applyParams(s, hexafly::testing::stickingRobot());  // ... on the sticking robot
    // A limit a fast leg exceeds once (a tibia at 156 mm/s at t = 18.96 s): a "blow-up".
    s.sim.world.maxLinearSpeed = maxLinkSpeed;
    OutputDir out;
    out.prepare(dir);
    return runLearnExperiment(s, out);
}
}  // namespace

TEST(Rollback, ABlowUpGoesBackToTheLastCheckpointAndTheRunGoesOn) {
    const ScratchDir base("rollback");
    const LearnResult plain = learn(base / "plain", 1000.0);
    const LearnResult rolled = learn(base / "rolled", 150.0);
    ASSERT_TRUE(plain.run.recoveries.empty());
    ASSERT_EQ(rolled.run.recoveries.size(), 1u);
    const Recovery& r = rolled.run.recoveries.front();
    EXPECT_NE(r.action.find("rolled back to the checkpoint at t = 15 s"), std::string::npos) << r.action;
    EXPECT_NEAR(r.timeS, 18.96, 0.05);
    EXPECT_STREQ(rolled.run.status(), "ok");
    EXPECT_DOUBLE_EQ(rolled.run.simTimeS, 60.0);

    // The trajectory has one row per sample, in order: the rows of the failed stretch are gone.
    const auto a = lines(base / "plain" / "learn_trajectory.csv"), b = lines(base / "rolled" / "learn_trajectory.csv");
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 2; k < b.size(); ++k)
        ASSERT_NEAR(firstField(b[k]) - firstField(b[k - 1]), 0.05, 1e-9) << "row " << k;
    // Up to the checkpoint the run is the plain one; after it the replay's finer physics differs.
    std::size_t same = 1;
    while (same < a.size() && a[same] == b[same])
        ++same;
    EXPECT_NEAR(firstField(a[same]), 15.0, 0.051) << "the runs part at the checkpoint";
    // The iterations are numbered without a gap and the learner saw no time twice.
    const auto its = rolled.history.iterations;
    for (std::size_t k = 1; k < its.size(); ++k) {
        EXPECT_EQ(its[k].index, its[k - 1].index + 1);
        EXPECT_GT(its[k].tS, its[k - 1].tS);
    }
    // And it is deterministic, rollback included.
    const LearnResult again = learn(base / "again", 150.0);
    EXPECT_EQ(lines(base / "again" / "learn.csv"), lines(base / "rolled" / "learn.csv"));
}

TEST(Rollback, AWalkRollsBackInMemory) {
    const ScratchDir base("rollback-walk");
    auto walk = [&](const std::string& name, double limit) {
        ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Walk);
        s.durationS = 30;
        s.sim = learningSimulationConfig();                 // the walled arena: the robot meets a wall
        applyParams(s, hexafly::testing::stickingRobot());  // whose legs outrun 150 mm/s after the start
        s.sim.world.maxLinearSpeed = limit;
        OutputDir out;
        out.prepare(base / name);
        return runWalkExperiment(s, out);
    };
    const WalkResult plain = walk("plain", 1000.0);
    // A limit the walk exceeds after its start (on the default robot the fastest link moves in the
    // first step, so no limit gives a rollback mid-walk): 150 mm/s, passed at t = 28.23 s.
    WalkResult rolled = walk("rolled", 150.0);
    ASSERT_TRUE(plain.run.recoveries.empty());
    ASSERT_FALSE(rolled.run.recoveries.empty()) << "no link of this walk exceeded 150 mm/s: the rollback is untested";
    EXPECT_NE(rolled.run.recoveries.front().action.find("rolled back"), std::string::npos)
        << rolled.run.recoveries.front().action;
    EXPECT_STREQ(rolled.run.status(), "ok");
    const auto a = lines(base / "plain" / "walk.csv"), b = lines(base / "rolled" / "walk.csv");
    ASSERT_EQ(a.size(), b.size()) << "one row per sample, the failed stretch's rows gone";
    for (std::size_t k = 2; k < b.size(); ++k)
        ASSERT_NEAR(firstField(b[k]) - firstField(b[k - 1]), firstField(a[2]) - firstField(a[1]), 1e-9) << "row " << k;
}
