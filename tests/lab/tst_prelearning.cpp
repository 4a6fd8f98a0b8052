// Tests for learning.prelearn_rounds (lab/runners/prelearning.cpp): the map a test
// learns first, in rounds that each continue the last one's map until a frozen check on the
// validation profile passes (at most learning.prelearn_rounds); one round (the default) is the paper's
// learning, unchanged.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "lab/registry/registry.h"
#include "lab/runners/prelearning.h"
#include "lab/runners/run_experiment.h"
#include "tests/physics/physics_test_util.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {
nlohmann::json readJson(const fs::path& f) {
    return hexafly::testing::readJsonFile(f);
}

std::string readFile(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool holds(const nlohmann::json& summary) {
    for (const auto& s : summary["segments"])
        if (s["mean_speed_bl_s"].is_null() ||
            std::fabs(s["mean_speed_bl_s"].get<double>() - s["target_bl_s"].get<double>()) > 0.05)
            return false;
    return true;
}

// A short track (60 s) whose map learns for 100 s a round, checked on 4 x 30 s.
ExperimentSpec shortTrack(int rounds) {
    ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Track);
    applyParams(s, {{"seed", 13},
                    {"duration_s", 60.0},
                    {"learning.prelearn_rounds", rounds},
                    {"learning.prelearn_speeds_bl_s", kVaryingPreLearnBlS},
                    {"learning.prelearn_duration_s", 100.0},
                    {"learning.validation_segment_s", 30.0}});
    s.recordHz = 0;
    return s;
}
}  // namespace

TEST(PreLearning, ACheckHoldsEverySegmentWithinTheBand) {
    auto seg = [](double target, double mean) {
        SegmentResult s;
        s.targetBlS = target;
        s.meanSpeedLastThirdBlS = mean;
        return s;
    };
    EXPECT_TRUE(holdsEverySegment({seg(0.65, 0.61), seg(0.51, 0.555)}));
    EXPECT_FALSE(holdsEverySegment({seg(0.65, 0.61), seg(0.51, 0.565)})) << "one segment out of the band";
    EXPECT_FALSE(holdsEverySegment({seg(0.65, std::nan(""))})) << "a segment never measured";
    EXPECT_FALSE(holdsEverySegment({})) << "no segment: nothing was checked";
}

TEST(PreLearning, RoundsAndChecksHaveSpecsAndSeedsOfTheirOwn) {
    ExperimentSpec t = ExperimentSpec::forKind(ExperimentKind::Track);
    EXPECT_EQ(t.preLearnRounds, 1) << "learned once by default, as the paper does (docs/MODEL.md §2)";
    EXPECT_FALSE(learnsMapFirst(ExperimentSpec::forKind(ExperimentKind::Learn)));
    EXPECT_TRUE(learnsMapFirst(t));
    EXPECT_THROW(applyParams(t, {{"learning.prelearn_rounds", 0}}), ParamError);
    applyParams(t, {{"seed", 7}, {"learning.prelearn_rounds", 4}, {"learning.validation_speeds_bl_s", {0.6, 0.5}}});
    t.sim.controller.phases = gaitPhases(Gait::G3);  // the test's start, not its learning's

    const ExperimentSpec r2 = preLearningRoundSpec(t, 2, "/maps/round1.json");
    EXPECT_EQ(r2.kind, ExperimentKind::Learn);
    EXPECT_FALSE(r2.frozen);
    EXPECT_EQ(r2.mapFile.value_or(""), "/maps/round1.json") << "continues the last round's map";
    EXPECT_EQ(r2.durationS, t.preLearnDurationS);
    EXPECT_EQ(r2.profile.speedsBlS, t.preLearnSpeedsBlS);
    EXPECT_DOUBLE_EQ(r2.sim.controller.phases.phi2, gaitPhases(Gait::G1).phi2);

    const ExperimentSpec v2 = validationSpec(t, 2, "/maps/round2.json");
    EXPECT_EQ(v2.kind, ExperimentKind::Track);
    EXPECT_TRUE(v2.frozen);
    EXPECT_EQ(v2.mapFile.value_or(""), "/maps/round2.json");
    EXPECT_EQ(v2.profile.speedsBlS, (std::vector<double>{0.6, 0.5}));
    EXPECT_DOUBLE_EQ(v2.durationS, 2 * t.validationSegmentS);
    EXPECT_DOUBLE_EQ(v2.sim.controller.phases.phi3, gaitPhases(Gait::G1).phi3);

    EXPECT_EQ(preLearningSpec(t).seed, 7u) << "round 1 is the paper's learning, with the test's seed";
    std::set<std::uint64_t> seeds{t.seed,
                                  r2.seed,
                                  v2.seed,
                                  preLearningRoundSpec(t, 3, "m").seed,
                                  validationSpec(t, 3, "m").seed,
                                  validationSpec(t, 1, "m").seed};
    EXPECT_EQ(seeds.size(), 6u) << "every round and check has a seed of its own";
    EXPECT_EQ(preLearningRoundSpec(t, 3, "m").seed, preLearningRoundSpec(t, 3, "x").seed) << "derived, not drawn";
    for (std::uint64_t s : seeds)
        EXPECT_LE(s, 9000000000000000ull) << "inside the registry's range (a run plan can be read back)";
}

// Seed 13's short map misses its first check (so a second round runs); whatever the rounds,
// each check but the last missed, the last passed unless the rounds ran out, and the test
// acts with the last round's map: a track given that map with --map is the same run.
TEST(PreLearning, ATrackLearnsInRoundsUntilItsMapPassesTheCheck) {
    const ScratchDir tmp("prelearning-rounds");
    const int maxRounds = 3;
    const ExperimentSpec spec = shortTrack(maxRounds);
    const fs::path dir = tmp / "rounds";
    OutputDir out;
    out.prepare(dir);
    SilentProgress quiet;
    const ExperimentRun run = runExperiment(spec, out, quiet);
    const auto summary = readJson(dir / "summary.json");
    ASSERT_TRUE(summary.contains("prelearn_rounds"));
    const int rounds = summary["prelearn_rounds"].get<int>();
    EXPECT_GE(rounds, 2) << "seed 13's first short map misses its check";
    ASSERT_LE(rounds, maxRounds);
    EXPECT_EQ(run.preLearnRounds.value_or(0), rounds);
    for (int k = 1; k <= rounds; ++k) {
        SCOPED_TRACE(k);
        ASSERT_TRUE(fs::exists(dir / ("validation-" + std::to_string(k)) / "summary.json"));
        const bool passed = holds(readJson(dir / ("validation-" + std::to_string(k)) / "summary.json"));
        if (k < rounds) {
            EXPECT_FALSE(passed) << "a round follows only a missed check";
        } else {
            EXPECT_EQ(summary["prelearn_validated"].get<bool>(), passed);
        }
        if (k >= 2) {
            EXPECT_TRUE(fs::exists(dir / ("prelearn-" + std::to_string(k)) / "learn_map.json"));
        }
    }
    if (rounds < maxRounds) {
        EXPECT_TRUE(summary["prelearn_validated"].get<bool>()) << "rounds stop at the first check passed";
    }
    EXPECT_FALSE(fs::exists(dir / ("validation-" + std::to_string(rounds + 1))));
    const std::string map = summary["prelearn_map"].get<std::string>();
    EXPECT_EQ(map, "prelearn-" + std::to_string(rounds) + "/learn_map.json");
    EXPECT_EQ(run.summary.value("prelearn_rounds"), rounds) << "the record a study tabulates";

    ExperimentSpec given = spec;
    given.mapFile = (dir / map).string();
    const fs::path dir2 = tmp / "given";
    OutputDir out2;
    out2.prepare(dir2);
    runExperiment(given, out2, quiet);
    EXPECT_FALSE(fs::exists(dir2 / "learn_map.json")) << "a map given: nothing learned first";
    EXPECT_EQ(readFile(dir / "track.csv"), readFile(dir2 / "track.csv"));
}

TEST(PreLearning, OneRoundIsThePapersLearningWithNoCheck) {
    const ScratchDir tmp("prelearning-one");
    const fs::path dir = tmp / "one";
    OutputDir out;
    out.prepare(dir);
    SilentProgress quiet;
    const ExperimentRun run = runExperiment(shortTrack(1), out, quiet);
    EXPECT_FALSE(fs::exists(dir / "validation-1"));
    EXPECT_FALSE(fs::exists(dir / "prelearn-2"));
    EXPECT_FALSE(readJson(dir / "summary.json").contains("prelearn_rounds")) << "the summary as it was";
    EXPECT_FALSE(run.preLearnRounds);
    EXPECT_TRUE(fs::exists(dir / "learn_map.json"));
}

// A round or check that blows up ends the test: its summary, at the test's top level, says so
// and names the stage's folder (before, the top level kept round 1's learning summary).
TEST(PreLearning, ABlownUpRoundOrCheckIsTheTestsRecordAndNamesItsFolder) {
    const fs::path dir = "/runs/seed-3";
    PreLearning pre;
    RunSummary failed;
    failed.blewUp = true;
    failed.message = "a link ran away";
    failed.summaryFile = (dir / "validation-2" / "summary.json").string();
    failed.results["segments"] = nlohmann::ordered_json::array();
    pre.blewUp = failed;
    const RunSummary r = blownUpPreLearning(pre, dir);
    EXPECT_TRUE(r.blewUp);
    EXPECT_EQ(r.message, "a link ran away");
    EXPECT_EQ(r.results["blew_up_in"], "validation-2");
    EXPECT_TRUE(r.results.contains("segments")) << "the stage's own results kept";
    failed.summaryFile = (dir / "summary.json").string();  // round 1 learns in the test's folder
    pre.blewUp = failed;
    EXPECT_EQ(blownUpPreLearning(pre, dir).results["blew_up_in"], ".");
}

// study --maps-from: a learn study's maps serve a test study when the learning is the one the
// test would have done itself (the report's track ladder tests its learn ladder's maps).
TEST(PreLearning, ALearnOfTheSameRulesAndSeedLearnsTheMapATrackWouldLearnFirst) {
    const auto spec = [](ExperimentKind kind, std::map<std::string, nlohmann::json> v) {
        ExperimentSpec s = ExperimentSpec::forKind(kind);
        if (kind == ExperimentKind::Learn)
            v["reference.speeds_bl_s"] = nlohmann::json::array({0.57});
        applyParams(s, v);
        return s;
    };
    for (const char* model : {"paper", "hexafly"}) {
        const ExperimentSpec learn = spec(ExperimentKind::Learn, {{"model", model}, {"seed", 7}});
        EXPECT_TRUE(learnsTheMapOf(learn, spec(ExperimentKind::Track, {{"model", model}, {"seed", 7}}))) << model;
        EXPECT_TRUE(
            learnsTheMapOf(learn, spec(ExperimentKind::Track,
                                       {{"model", model}, {"seed", 7}, {"learning.frozen_error_scale_bl_s", 0.3}})))
            << "a frozen map's gain is not the learning's";
        EXPECT_FALSE(learnsTheMapOf(learn, spec(ExperimentKind::Track, {{"model", model}, {"seed", 8}})));
        EXPECT_FALSE(
            learnsTheMapOf(learn, spec(ExperimentKind::Track,
                                       {{"model", model}, {"seed", 7}, {"learning.prelearn_duration_s", 300}})));
        EXPECT_FALSE(learnsTheMapOf(
            learn, spec(ExperimentKind::Track, {{"model", model}, {"seed", 7}, {"learning.eta_floor", 0.5}})));
    }
    EXPECT_FALSE(learnsTheMapOf(spec(ExperimentKind::Learn, {{"model", "paper"}, {"seed", 7}}),
                                spec(ExperimentKind::Track, {{"model", "hexafly"}, {"seed", 7}})));
}
