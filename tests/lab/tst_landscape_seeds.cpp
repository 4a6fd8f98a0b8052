// A landscape over seeds (`study landscape --seeds A-B`): the per-point table and summary.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/io/csv.h"
#include "lab/studies/landscape_seeds.h"
#include "lab/studies/study.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {
StudyDefinition coarseLandscape() {
    StudyDefinition def;
    def.kind = ExperimentKind::Landscape;
    def.base["landscape.step_deg"] = 90.0;  // 16 points
    def.seeds = {1, 2};
    return def;
}
}  // namespace

TEST(LandscapeSeeds, AStudyWritesEveryPointOverItsSeeds) {
    const ScratchDir tmp("lseeds-study");
    const fs::path d = tmp / "study";
    SilentProgress quiet;
    const StudyDefinition def = coarseLandscape();
    runStudy(def, d, 2, Shard{}, quiet);
    const CsvTable t = readCsvTable(d / "landscape_base.csv");
    ASSERT_EQ(t.rows.size(), 16u);
    const int cs = t.column("seeds"), cm = t.column("speed_mean_bl_s"), cd = t.column("speed_sd_bl_s");
    ASSERT_GE(cs, 0);
    const CsvTable s1 = readCsvTable(d / def.runFolder(0) / "landscape.csv");
    const CsvTable s2 = readCsvTable(d / def.runFolder(1) / "landscape.csv");
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        EXPECT_EQ(t.rows[i][cs], "2");
        const double a = std::stod(s1.rows[i][2]), b = std::stod(s2.rows[i][2]);
        EXPECT_NEAR(std::stod(t.rows[i][cm]), 0.5 * (a + b), 1e-12);
        EXPECT_NEAR(std::stod(t.rows[i][cd]), std::fabs(a - b) / std::sqrt(2.0), 1e-12);
    }
    std::ifstream in(d / "summary.json");
    const auto j = nlohmann::json::parse(in);
    const auto& l = j["conditions"][0]["landscape"];
    EXPECT_EQ(l["points"], 16);
    EXPECT_EQ(l["csv"], "landscape_base.csv");
    EXPECT_TRUE(l["fallen_near_gaits"].is_array());
    EXPECT_GT(l["upright_speed_max_bl_s"].get<double>(), l["upright_speed_min_bl_s"].get<double>());
}

TEST(LandscapeSeeds, AMissingSeedTableIsNamed) {
    const ScratchDir tmp("lseeds-missing");
    const fs::path d = tmp / "missing";
    const StudyDefinition def = coarseLandscape();
    fs::create_directories(d / def.runFolder(0));
    std::ofstream(d / def.runFolder(0) / "landscape.csv") << "phi2,phi3,speed_bl_s,upright\n0,0,0.5,1\n";
    try {
        combineLandscapeSeeds(def, 0, d);
        FAIL() << "no error for the missing seed-2 table";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("seed-2"), std::string::npos) << e.what();
    }
}

TEST(LandscapeSeeds, FallsNearTheGaitsAreListed) {
    LandscapeSeedTable t;
    t.points = {{270, 150, 2, 1, 0.5, std::nan("")},  // 30 deg from G1: near
                {90, 90, 2, 1, 0.5, std::nan("")},    // far from every gait
                {180, 0, 2, 2, 0.77, 0.01}};          // G3, upright
    const auto s = landscapeSeedSummary(t);
    EXPECT_EQ(s["points_fallen"], 2);
    ASSERT_EQ(s["fallen_near_gaits"].size(), 1u);
    EXPECT_EQ(s["fallen_near_gaits"][0][0], 270.0);
    EXPECT_DOUBLE_EQ(s["upright_speed_min_bl_s"].get<double>(), 0.77);
}
