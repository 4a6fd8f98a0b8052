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

namespace {
// Sets the flag once `after` runs of the study have finished.
class CancelAfter : public SilentProgress {
public:
    CancelAfter(std::atomic<bool>& flag, double after) : m_flag(flag), m_after(after) {}
    void update(double, double done) override {
        if (done >= m_after)
            m_flag = true;
    }

private:
    std::atomic<bool>& m_flag;
    double m_after;
};

std::string text(const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
}  // namespace

// A cancelled study stops its runs where they are (no row for them), starts no other, and a
// resumed one finishes with the table a study run straight writes.
TEST(StudyCancel, ACancelledStudyStopsAndResumesToTheSameTable) {
    StudyDefinition def;
    def.kind = ExperimentKind::Learn;
    def.base = {{"duration_s", 20.0}, {"record_hz", 0.0}};
    def.seeds = {1, 2, 3, 4};
    const hexafly::testing::ScratchDir straight("study-straight"), cancelled("study-cancelled");
    SilentProgress quiet;
    runStudy(def, straight, 1, Shard{}, quiet);
    std::atomic<bool> cancel{false};
    CancelAfter after(cancel, 1);
    EXPECT_THROW(runStudy(def, cancelled, 1, Shard{}, after, {}, false, &cancel), StudyCancelled);
    EXPECT_FALSE(std::filesystem::exists(cancelled / "study.csv"));
    int rows = 0;
    for (std::size_t k = 0; k < def.runCount(); ++k)
        rows += std::filesystem::exists(cancelled / def.runFolder(k) / "row.json");
    EXPECT_EQ(rows, 1) << "one run finished before the cancel; the next stopped, none started";
    runStudy(def, cancelled, 2, Shard{}, quiet, {}, true);
    EXPECT_EQ(text(cancelled / "study.csv"), text(straight / "study.csv"));
}
