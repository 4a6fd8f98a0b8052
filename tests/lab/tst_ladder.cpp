// Ladder studies (study --ladder, lab/studies/study.cpp and study_files.cpp): each rung
// adds its change to the rung below on the same seeds, and ladder.csv counts each rung against
// the one below with McNemar's exact test; the statistics on hand cases.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "lab/studies/study.h"
#include "lab/studies/study_stats.h"
#include "tests/physics/physics_test_util.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
namespace fs = std::filesystem;
using hexafly::testing::ScratchDir;
using nlohmann::json;

namespace {
StudyDefinition paperLadder() {
    StudyDefinition def;
    def.kind = ExperimentKind::Learn;
    def.base = {{"model", "paper"}, {"duration_s", 10.0}};
    def.seeds = {1, 2};
    def.factors.push_back(ladderFactor({{"learning.gate", "strict", "learning.gate=strict"},
                                        {"learning.steps", "error", "learning.steps=error"},
                                        {"learning.gate", "paper", "learning.gate=paper"}}));
    return def;
}
}  // namespace

TEST(Ladder, EachRungAddsItsChangeToTheRungBelow) {
    const StudyDefinition def = paperLadder();
    ASSERT_EQ(def.conditionCount(), 4u);
    ASSERT_EQ(def.runCount(), 8u);
    const ExperimentSpec r0 = def.runSpec(0), r1 = def.runSpec(2), r2 = def.runSpec(4), r3 = def.runSpec(7);
    EXPECT_EQ(r0.model, "paper");
    EXPECT_FALSE(r0.map.strictImprovement);
    EXPECT_FALSE(r0.map.errorScaledSteps);
    EXPECT_TRUE(r1.map.strictImprovement);
    EXPECT_FALSE(r1.map.errorScaledSteps);
    EXPECT_TRUE(r2.map.strictImprovement && r2.map.errorScaledSteps);
    EXPECT_FALSE(r3.map.strictImprovement) << "a later change of the same parameter replaces it";
    EXPECT_TRUE(r3.map.errorScaledSteps);
    EXPECT_EQ(r3.seed, 2u);
    EXPECT_EQ(r3.map.inputDim, 1) << "the rest stays the base's";
    EXPECT_EQ(def.runFolder(4).parent_path().filename().string(), "rung=2_learning.steps=error");
    const StudyDefinition back = StudyDefinition::fromJson(json(def.toJson()));
    for (std::size_t k = 0; k < def.runCount(); ++k)
        EXPECT_EQ(json(settingsOf(back.runSpec(k))), json(settingsOf(def.runSpec(k)))) << k;
}

TEST(Ladder, McNemarAndClopperPearsonOnHandCases) {
    EXPECT_EQ(mcnemarExactP(0, 0), 1.0);
    EXPECT_NEAR(mcnemarExactP(5, 0), 2 * std::pow(0.5, 5), 1e-12);
    EXPECT_NEAR(mcnemarExactP(3, 14), 2.0 * (1 + 17 + 136 + 680) / 131072.0, 1e-12);  // 2 P(X <= 3), n = 17
    EXPECT_EQ(mcnemarExactP(4, 4), 1.0);
    const auto [lo0, hi0] = clopperPearson95(0, 5);
    EXPECT_EQ(lo0, 0.0);
    EXPECT_NEAR(hi0, 1 - std::pow(0.025, 0.2), 1e-9);
    const auto [lo5, hi5] = clopperPearson95(5, 5);
    EXPECT_NEAR(lo5, std::pow(0.025, 0.2), 1e-9);
    EXPECT_EQ(hi5, 1.0);
}

TEST(Ladder, TheTableCountsEachRungAgainstTheOneBelow) {
    const hexafly::testing::ScratchDir dir("ladder");
    StudyDefinition def = paperLadder();
    def.factors[0] = ladderFactor({{"learning.steps", "error", "learning.steps=error"},
                                   {"learning.tolerance_bl_s", 0.025, "learning.tolerance_bl_s=0.025"}});
    def.seeds = {1, 2, 3, 4, 5};
    // in band by rung: 0: 0,0,0,0,1; 1: 1,1,1,0,1 (3 fixed, 0 lost); 2: 1,0,1,1,1 (1 fixed, 1 lost)
    const int in[3][5] = {{0, 0, 0, 0, 1}, {1, 1, 1, 0, 1}, {1, 0, 1, 1, 1}};
    std::vector<StudyRow> rows;
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t k = 0; k < 5; ++k)
            rows.push_back({c * 5 + k, "ok", {{"in_band", std::to_string(in[c][k])}, {"falls", std::to_string(k)}}});
    const fs::path f = dir / "ladder.csv";
    writeLadderTable(def, rows, f);
    const std::string text = hexafly::testing::readFile(f.string());
    std::istringstream lines(text);
    std::string header, r0, r1, r2;
    std::getline(lines, header);
    std::getline(lines, r0);
    std::getline(lines, r1);
    std::getline(lines, r2);
    EXPECT_EQ(header,
              "rung,change,n,in_band,in_band_ci_low,in_band_ci_high,fixed_vs_below,lost_vs_below,mcnemar_p_vs_below,"
              "falls_median,kind,answers");
    EXPECT_EQ(r0.substr(0, 13), "0,0 base,5,1,");
    EXPECT_EQ(r0.substr(r0.size() - 6), ",,,2,,");
    EXPECT_EQ(r1.substr(0, 31), "1,1 learning.steps=error,5,4,0.");
    EXPECT_NE(r1.find(",3,0,0.25,2,mechanism,\"the step shrinks"), std::string::npos) << r1;
    EXPECT_NE(r2.find(",1,1,1,2,engineering,"), std::string::npos) << r2;
}

// study --maps-from with ladders: a track rung takes the map of the learn rung of the same
// rules; a change only a frozen map uses (the frozen gain) takes the rung below's map.
TEST(Ladder, ATrackLadderTakesTheMapsOfTheLearnLadderRungOfTheSameRules) {
    const ScratchDir tmp("ladder-maps");
    const std::vector<LadderChange> all = paperToHexaflyChanges();
    std::vector<LadderChange> learnChanges;
    for (const LadderChange& c : all)
        if (c.kinds & kindBit(ExperimentKind::Learn))
            learnChanges.push_back(c);
    ASSERT_LT(learnChanges.size(), all.size()) << "the built-in ladder has a change only a frozen map uses";
    StudyDefinition learn;
    learn.kind = ExperimentKind::Learn;
    learn.base = {{"model", "paper"}};
    learn.seeds = {3, 4};
    learn.factors.push_back(ladderFactor(learnChanges));
    const fs::path src = tmp / "learn";
    writeStudyPlan(learn, Shard{}, src);
    for (std::size_t k = 0; k < learn.runCount(); ++k) {
        fs::create_directories(src / learn.runFolder(k));
        std::ofstream(src / learn.runFolder(k) / "summary.json") << "{}";
        std::ofstream(src / learn.runFolder(k) / "learn_map.json") << "{}";
    }
    StudyDefinition track = learn;
    track.kind = ExperimentKind::Track;
    track.factors = {ladderFactor(all)};
    track.mapsFrom = src.string();
    ASSERT_EQ(track.conditionCount(), learn.conditionCount() + (all.size() - learnChanges.size()));
    for (std::size_t k = 0; k < track.runCount(); ++k) {
        const std::size_t rung = k / track.seeds.size(), seed = k % track.seeds.size();
        std::size_t learnRung = 0;  // the rung below every frozen-only change
        for (std::size_t i = 0; i < rung; ++i)
            learnRung += (all[i].kinds & kindBit(ExperimentKind::Learn)) ? 1 : 0;
        const auto map = mapLearnedFor(track, k);
        ASSERT_TRUE(map) << k;
        EXPECT_EQ(fs::path(*map), fs::absolute(src / learn.runFolder(learnRung * 2 + seed) / "learn_map.json"))
            << "track rung " << rung;
    }
    StudyDefinition other = track;  // a rung the learn ladder never learned: refused, named
    other.factors = {ladderFactor({{"learning.eta_floor", 0.5, "learning.eta_floor=0.5"}})};
    EXPECT_THROW(mapLearnedFor(other, 2), StudyMapsError);
}
