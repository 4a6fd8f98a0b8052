// The work-sharing loop of studies and landscapes (lab/parallel_for.cpp), and what a
// study does with a run whose folder cannot be made or whose condition's name is too long for
// one (found 2026-12-21: `--vary map=` with 13 long paths ended the process in std::terminate).
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "lab/parallel_for.h"
#include "lab/studies/study.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
namespace fs = std::filesystem;

TEST(ParallelFor, EveryItemRunsOnce) {
    for (int threads : {1, 2, 7}) {
        std::vector<std::atomic<int>> hits(50);
        parallelFor(hits.size(), threads, [&](std::size_t n) { ++hits[n]; });
        for (std::size_t n = 0; n < hits.size(); ++n)
            EXPECT_EQ(hits[n], 1) << "item " << n << ", " << threads << " threads";
    }
    parallelFor(0, 2, [](std::size_t) { FAIL() << "no items"; });
}

TEST(ParallelFor, AnErrorComesBackToTheCallerAndStopsTheHandOut) {
    std::atomic<int> ran{0};
    try {
        parallelFor(1000, 2, [&](std::size_t n) {
            ++ran;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));  // (so the other thread cannot race through all)
            if (n == 3)
                throw std::runtime_error("item 3 failed");
        });
        ADD_FAILURE() << "the error was lost";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "item 3 failed");
    }
    EXPECT_LT(ran.load(), 100) << "no further items after the error";
}

namespace {
StudyDefinition walks(const std::vector<std::string>& texts) {
    StudyDefinition def;
    def.kind = ExperimentKind::Walk;
    def.base["duration_s"] = 0.5;
    def.seeds = {1, 2};
    StudyFactor f{"robot", "robot", {}, texts};
    for (const std::string& t : texts)
        f.values.push_back(t);
    def.factors.push_back(f);
    return def;
}
}  // namespace

TEST(StudyFolders, ALongConditionGetsAShortDistinctFolder) {
    const std::string a(300, 'a'), b = std::string(299, 'a') + "b";
    const StudyDefinition def = walks({a, b, "short.urdf"});
    const std::string fa = def.runFolder(0).parent_path().filename().string();
    const std::string fb = def.runFolder(2).parent_path().filename().string();
    EXPECT_LE(fa.size(), 200u);
    EXPECT_NE(fa, fb) << "two values that differ only at the end keep apart";
    EXPECT_EQ(def.runFolder(4).parent_path().filename().string(), "robot=short.urdf") << "short names as before";
}

TEST(StudyFolders, ARunWhoseFolderCannotBeMadeEndsTheStudyWithItsError) {
    const hexafly::testing::ScratchDir d("nofolder");
    std::ofstream(d / "runs") << "a file where the runs' folder belongs\n";
    SilentProgress quiet;
    EXPECT_THROW(runStudy(walks({"a.urdf", "b.urdf"}), d, 2, Shard{}, quiet), std::exception);
}
