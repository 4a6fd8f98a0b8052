// Tests for learning.segment_starts (physics/learning_session.cpp and
// learning_experiments.cpp) on the real robot: a segment with phases of its own begins
// from them and the learner starts afresh there; `tiles` walks the map's lattice in turn;
// the map that track learns first inherits the setting, the frozen run does not jump.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "lab/registry/registry.h"
#include "lab/runners/learning_experiments.h"
#include "lab/runners/run_experiment.h"
#include "physics/learning_session.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
namespace fs = std::filesystem;

TEST(SegmentStarts, ASegmentBeginsFromItsPhasesAndTheLearnerStartsAfresh) {
    ExperimentSpec cfg = ExperimentSpec::forKind(ExperimentKind::Learn);
    Simulation sim(cfg.sim, 4);
    const ReferenceProfile profile{{0.0, 10.0}, {0.57, 0.46}};
    LearningSession session(sim, MotorMap(cfg.map, 4), profile, cfg.avoidance);
    EXPECT_THROW(session.setSegmentStarts({gaitPhases(Gait::G1)}), std::invalid_argument) << "one per segment";
    session.setSegmentStarts({gaitPhases(Gait::G1), {60.0, 60.0}});
    bool jumped = false;
    while (sim.time() < 20.0) {
        sim.step();
        const std::size_t before = session.learner().iterations().size();
        session.afterStep();
        if (!jumped && sim.time() >= 10.0) {
            jumped = true;
            EXPECT_DOUBLE_EQ(sim.controller().phases().phi2, 60.0);
            EXPECT_DOUBLE_EQ(sim.controller().phases().phi3, 60.0);
            EXPECT_EQ(session.learner().iterations().size(), before) << "the window under way is dropped";
        }
    }
    const auto& its = session.learner().iterations();
    const auto after = std::find_if(its.begin(), its.end(), [](const LearnIteration& it) { return it.tS > 10.0; });
    ASSERT_NE(after, its.end());
    EXPECT_EQ(after->winner, -1) << "the first window from the new phases only sets the baseline";
    EXPECT_NEAR(after->tS, 10.0 + 4.5, 0.011) << "settled and measured from the jump";
    EXPECT_EQ(after->refBlS, 0.46);
    ASSERT_NE(after + 1, its.end());
    EXPECT_GE((after + 1)->winner, 0);
    EXPECT_NEAR((after + 1)->drf, (after + 1)->reward - after->reward, 1e-15);
    session.setReference(ReferenceProfile::constant(0.57));  // a new profile drops the starts
    EXPECT_NO_THROW(session.setSegmentStarts({}));
}

TEST(SegmentStarts, TilesVisitTheLatticeInTurnAndTrackHandsThemToItsPreLearning) {
    ExperimentSpec learn = ExperimentSpec::forKind(ExperimentKind::Learn);
    EXPECT_EQ(learn.segmentStarts, SegmentStarts::WalkOn) << "the paper's single run by default";
    applyParams(learn, {{"learning.segment_starts", "tiles"}});
    EXPECT_EQ(learn.segmentStarts, SegmentStarts::Tiles);
    EXPECT_THROW(applyParams(learn, {{"learning.segment_starts", "corners"}}), ParamError);
    std::vector<double> speeds(11, 0.57);
    const ReferenceProfile profile{{}, speeds};
    const auto starts = tileSegmentStarts(learn, profile, learn.map);
    ASSERT_EQ(starts.size(), 11u);
    EXPECT_EQ(starts[0].phi2, learn.sim.controller.phases.phi2) << "segment 0 from the start gait";
    EXPECT_EQ(starts[1].phi2, 60.0);
    EXPECT_EQ(starts[1].phi3, 60.0);
    EXPECT_EQ(starts[6].phi2, 300.0);  // tile 5: column 2, row 1
    EXPECT_EQ(starts[6].phi3, 180.0);
    EXPECT_EQ(starts[10].phi2, 60.0) << "round the lattice again after nine";

    ExperimentSpec track = ExperimentSpec::forKind(ExperimentKind::Track);
    applyParams(track, {{"learning.segment_starts", "tiles"}});
    EXPECT_EQ(preLearningSpec(track).segmentStarts, SegmentStarts::Tiles);
}

// The whole learn run: 10 s, the second segment from t = 6 s starts at tile 0's centre, and
// its first window (ending at 10.5 s) does not finish, so the run ends exactly there; with
// walk_on the phases are wherever the map took them from G1.
TEST(SegmentStarts, ALearnRunJumpsOnlyWhenAsked) {
    const hexafly::testing::ScratchDir tmp("segment-starts");
    for (const char* starts : {"walk_on", "tiles"}) {
        ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Learn);
        applyParams(s, {{"learning.segment_starts", starts},
                        {"reference.speeds_bl_s", {0.57, 0.46}},
                        {"reference.starts_s", {0.0, 6.0}}});
        s.durationS = 10.0;
        s.recordHz = 0;
        const fs::path dir = tmp / starts;
        OutputDir out;
        out.prepare(dir);
        const LearnResult r = runLearnExperiment(s, out);
        std::ifstream f(dir / "summary.json");
        const auto phases = nlohmann::json::parse(f)["final_phases_deg"];
        if (std::string(starts) == "tiles") {
            EXPECT_DOUBLE_EQ(phases["phi2"].get<double>(), 60.0);
            EXPECT_DOUBLE_EQ(phases["phi3"].get<double>(), 60.0);
            EXPECT_EQ(r.iterations, 1) << "one window before the jump, none completed after it";
        } else {
            EXPECT_GT(std::hypot(phases["phi2"].get<double>() - 60.0, phases["phi3"].get<double>() - 60.0), 100.0);
        }
    }
}
