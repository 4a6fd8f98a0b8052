// Where a run's wall time goes (lab/runners/run_summary.h runCosts, summary.json's
// timing.cost_ms_per_sim_s, `hexafly --headless bench`): every part measured, none negative,
// and the parts add up to the run's wall time.
#include <gtest/gtest.h>

#include "core/io/output_dir.h"
#include "lab/registry/registry.h"
#include "lab/runners/learning_experiments.h"
#include "tests/physics/physics_test_util.h"
#include "tests/scratch_dir.h"

using namespace hexafly;

TEST(RunCosts, ALearnRunSaysWhereItsTimeWent) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
    applyParams(spec, {{"duration_s", 20.0}});
    const hexafly::testing::ScratchDir tmp("costs");
    OutputDir out;
    out.prepare(tmp / "learn");
    const LearnResult r = runLearnExperiment(spec, out);
    const char* parts[] = {"sensors",           "controller",  "collision",
                           "world_step",        "bookkeeping", "motor_map_and_reflex",
                           "log_and_recording", "checkpoints", "other"};
    ASSERT_EQ(r.run.costSeconds.size(), std::size(parts));
    double sum = 0;
    for (std::size_t k = 0; k < std::size(parts); ++k) {
        EXPECT_EQ(r.run.costSeconds[k].first, parts[k]);
        EXPECT_GE(r.run.costSeconds[k].second, 0.0) << parts[k];
        sum += r.run.costSeconds[k].second;
    }
    EXPECT_GT(r.run.costSeconds[3].second, r.run.costSeconds[2].second) << "the world step is the dearest part";
    EXPECT_NEAR(sum, r.run.wallTimeS, 0.02 * r.run.wallTimeS) << "the parts and the rest are the wall time";
    EXPECT_DOUBLE_EQ(r.run.costSimS, 20.0);
    const auto j = hexafly::testing::readJsonFile(tmp / "learn" / "summary.json");
    const auto& c = j.at("timing").at("cost_ms_per_sim_s");
    EXPECT_EQ(c.size(), std::size(parts));
    EXPECT_NEAR(c.at("world_step").get<double>(), 1e3 * r.run.costSeconds[3].second / 20.0, 1e-9);
}
