// Tests for the speed-control environment and the Motor Map as its agent
// (lab/envs/speed_control_env.h, motor_map_agent.h) on the real robot: a loop of reset, then
// step with each action the agent returns, is `learn` with that seed trial for trial and map
// for map, for both models, with falls that fail trials, with segments that start from phases
// of their own and with a phase box; the contract (steps before a reset, after the end; the
// same seed, the same episode).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "lab/envs/motor_map_agent.h"
#include "lab/envs/speed_control_env.h"
#include "lab/progress.h"
#include "lab/registry/registry.h"
#include "lab/runners/learning_experiments.h"
#include "physics/simulation.h"
#include "tests/falling_gait_map.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
namespace fs = std::filesystem;

namespace {

ExperimentSpec learnSpec(std::map<std::string, nlohmann::json> values, std::uint64_t seed, double durationS) {
    ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Learn);
    values["duration_s"] = durationS;
    applyParams(s, values);
    s.seed = seed;
    s.recordHz = 0;
    s.checkpointS = 0;
    return s;
}

std::string fileText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Loop {
    std::vector<LearnIteration> iterations;
    std::string mapJson;
    int events[5] = {0, 0, 0, 0, 0};  ///< by EnvEvent::Kind
    int reflected = 0;                ///< actions the phase box changed
};

// The environment driven by the Motor Map agent, as Python's loop drives it.
Loop agentLoop(const ExperimentSpec& spec, const fs::path& dir) {
    SpeedControlEnv env(spec);
    MotorMapAgent agent(spec);
    Loop out;
    EnvStep step = env.reset(spec.seed);
    for (;;) {
        for (const EnvEvent& e : step.events)
            ++out.events[int(e.kind)];
        const auto action = agent.observe(step.events);
        if (step.truncated || step.terminated)
            break;
        EXPECT_TRUE(action) << "every step that does not end the episode ends with a trial";
        if (!action)
            break;
        step = env.step(*action);
        const EnvEvent& applied = step.events.front();
        EXPECT_EQ(applied.kind, EnvEvent::Kind::Applied);
        out.reflected += applied.increment.dphi2 != action->dphi2 || applied.increment.dphi3 != action->dphi3;
    }
    EXPECT_THROW(env.step({0.0, 0.0}), std::logic_error) << "the episode is over";
    out.iterations = agent.iterations();
    agent.map().save((dir / "agent_map.json").string());
    out.mapJson = fileText(dir / "agent_map.json");
    return out;
}

// The same spec run by `learn`, and the agent's loop: equal to the last bit.
Loop expectTheLoopIsLearn(const ExperimentSpec& spec, const std::string& name) {
    const hexafly::testing::ScratchDir tmp("env-" + name);
    OutputDir out;
    out.prepare(tmp / "learn");
    const LearnResult learn = runLearnExperiment(spec, out);
    const Loop loop = agentLoop(spec, tmp);
    const auto& a = learn.history.iterations;
    const auto& b = loop.iterations;
    EXPECT_GE(a.size(), 10u) << name;
    EXPECT_EQ(a.size(), b.size()) << name;
    for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
        SCOPED_TRACE(name + ", trial " + std::to_string(k));
        EXPECT_EQ(a[k].tS, b[k].tS);
        EXPECT_EQ(a[k].speedBlS, b[k].speedBlS);
        EXPECT_EQ(a[k].refBlS, b[k].refBlS);
        EXPECT_EQ(a[k].drf, b[k].drf);
        EXPECT_EQ(a[k].winner, b[k].winner);
        EXPECT_EQ(a[k].dphi2, b[k].dphi2);
        EXPECT_EQ(a[k].dphi3, b[k].dphi3);
        EXPECT_EQ(a[k].improved, b[k].improved);
    }
    EXPECT_EQ(fileText(tmp / "learn" / "learn_map.json"), loop.mapJson) << name << ": the same map, weight for weight";
    return loop;
}

}  // namespace

TEST(SpeedControlEnv, TheMotorMapAgentsLoopIsLearnForBothModels) {
    for (const char* model : {"hexafly", "paper"}) {
        const Loop loop = expectTheLoopIsLearn(learnSpec({{"model", model}}, 5, 150.0), model);
        EXPECT_EQ(loop.events[int(EnvEvent::Kind::Trial)] + loop.events[int(EnvEvent::Kind::Stall)],
                  int(loop.iterations.size()));
    }
}

TEST(SpeedControlEnv, FallsFailTheTrialAsInLearn) {
    // The gait and turn of tst_learning_session's fall test: it falls at the walls.
    const ExperimentSpec spec = learnSpec(hexafly::testing::fallingGaitMap({{"learning.fall_fails_trial", true},
                                                                            {"learning.turn_whole_leg", false},
                                                                            {"learning.turn_in_swing", false},
                                                                            {"controller.phases_deg", {301.0, 222.0}},
                                                                            {"reference.speeds_bl_s", {0.50}}}),
                                          3, 200.0);
    const Loop loop = expectTheLoopIsLearn(spec, "falls");
    EXPECT_GE(loop.events[int(EnvEvent::Kind::FailedTrial)], 1) << "a trial failed, and the loop followed it";
}

TEST(SpeedControlEnv, SegmentsAndAPhaseBoxAsInLearn) {
    const ExperimentSpec spec =
        learnSpec({{"learning.segment_starts", "tiles"},
                   {"reference.speeds_bl_s", {0.57, 0.46, 0.71}},
                   {"learning.phase_box", {{"phi2", {225.0, 345.0}}, {"phi3", {135.0, 285.0}}}}},
                  6, 150.0);
    const Loop loop = expectTheLoopIsLearn(spec, "segments");
    EXPECT_EQ(loop.events[int(EnvEvent::Kind::Restart)], 3) << "each segment starts from its own phases";
    EXPECT_GE(loop.reflected, 1) << "the box reflected an action, and the agent learned the applied one";
}

TEST(SpeedControlEnv, ResetIsDeterministicAndStepsNeedAnEpisode) {
    const ExperimentSpec spec = learnSpec({}, 2, 15.0);
    SpeedControlEnv env(spec);
    EXPECT_THROW(env.step({0.0, 0.0}), std::logic_error) << "no episode before reset";
    EXPECT_THROW(SpeedControlEnv(ExperimentSpec::forKind(ExperimentKind::Walk)), std::invalid_argument);
    const EnvStep a = env.reset(11);
    ASSERT_NE(a.lastTrial(), nullptr);
    EXPECT_NEAR(a.lastTrial()->tS, 4.5, 0.011) << "settled one 1.5 s cycle, measured two";
    EXPECT_THROW(env.step({std::nan(""), 0.0}), std::invalid_argument);
    const EnvStep b = env.step({20.0, -20.0});
    ASSERT_NE(b.lastTrial(), nullptr);
    EXPECT_NEAR(b.lastTrial()->tS - a.lastTrial()->tS, 4.5, 0.011);
    EXPECT_EQ(b.events.front().increment.dphi2, 20.0);
    const double speed = b.lastTrial()->speedBlS;
    const EnvStep c = env.reset(11, ReferenceProfile::constant(0.3));
    EXPECT_EQ(c.lastTrial()->speedBlS, a.lastTrial()->speedBlS) << "the same seed, the same first trial";
    EXPECT_EQ(c.lastTrial()->refBlS, 0.3);
    EXPECT_EQ(env.step({20.0, -20.0}).lastTrial()->speedBlS, speed);
    EXPECT_NE(env.reset(12).lastTrial()->speedBlS, a.lastTrial()->speedBlS) << "another seed, another robot";
    int steps = 0;
    EnvStep s = env.reset(11);
    while (!s.truncated)
        s = env.step({0.0, 0.0}), ++steps;
    EXPECT_EQ(steps, 3) << "15 s: the first trial, two more, and the remainder";
    EXPECT_TRUE(env.episodeOver());
}
