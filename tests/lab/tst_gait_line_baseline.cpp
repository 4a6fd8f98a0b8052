// Tests for learning.controller=gait_line on the walking robot (core/learning/gait_line_controller.h,
// lab/runners/learning_experiments.cpp): a track run with the baseline learns no map
// first, keeps its phases on the gait line, writes no map, and its record says where on the
// line it ended (its resumption: tests/scripts/tst_run_resume.sh).
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/learning/gait_line_controller.h"
#include "lab/registry/registry.h"
#include "lab/runners/run_experiment.h"
#include "tests/physics/physics_test_util.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
namespace fs = std::filesystem;

namespace {
ExperimentSpec gaitLineTrack(double durationS) {
    ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Track);
    applyParams(s, {{"seed", 5},
                    {"duration_s", durationS},
                    {"reference.speeds_bl_s", {0.71}},
                    {"learning.controller", "gait_line"}});
    s.recordHz = 0;
    return s;
}
}  // namespace

TEST(GaitLineBaseline, ATrackRunsAtOnceWithThePhasesOnTheLine) {
    const hexafly::testing::ScratchDir tmp("gait-line");
    const fs::path dir = tmp / "track";
    OutputDir out;
    out.prepare(dir);
    SilentProgress quiet;
    const ExperimentRun run = runExperiment(gaitLineTrack(90.0), out, quiet);
    ASSERT_TRUE(run.learn);
    EXPECT_FALSE(run.preLearn) << "no map is learned first";
    EXPECT_FALSE(fs::exists(dir / "learn.csv"));
    EXPECT_FALSE(fs::exists(dir / "track_map.json"));
    const auto summary = hexafly::testing::readJsonFile(dir / "summary.json");
    EXPECT_FALSE(summary.contains("map_file"));
    EXPECT_EQ(summary["settings"]["learning.controller"], "gait_line");
    const double u = summary["gait_line_u"].get<double>();
    // From G1 (on the line, u = 1/2) the phases only move along it, towards G3 for more speed.
    const auto& its = run.learn->history;
    ASSERT_GE(its.phi2.size(), 10u);
    for (std::size_t k = 0; k < its.phi2.size(); ++k) {
        const PhasePair p{its.phi2[k], its.phi3[k]};
        const PhasePair on = gaitLinePoint(nearestGaitLineU(p));
        EXPECT_NEAR(std::remainder(p.phi2 - on.phi2, 360.0), 0.0, 1e-6) << k;
        EXPECT_NEAR(std::remainder(p.phi3 - on.phi3, 360.0), 0.0, 1e-6) << k;
    }
    EXPECT_LT(u, 0.5) << "G1 walks slower than 0.71 BL/s: the controller moves towards G3";
    EXPECT_GT(u, 0.0);
}
