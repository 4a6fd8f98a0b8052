// A result folder belongs to one run (lab/result_folder.h, app/dispatch.cpp): --out into a
// folder that holds results is refused before any work (naming them) unless --overwrite, which
// removes hexafly's own files only; one process writes a folder (an OS lock that dies with its
// holder); merge refuses a shard still being written.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/cli.h"
#include "lab/result_folder.h"
#include "tests/app/hexafly_process.h"
#include "tests/scratch_dir.h"

extern char** environ;

using namespace hexafly;
using hexafly::testing::readFile;
using hexafly::testing::runHexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {

const std::string kWalk = "--headless walk --duration 1 --quiet --out ";

nlohmann::json summaryOf(const fs::path& dir) {
    return nlohmann::json::parse(readFile(dir / "summary.json"));
}

}  // namespace

TEST(ResultFolder, ASecondRunIntoAFolderWithResultsIsRefusedAndTheFirstStays) {
    const ScratchDir tmp("rf-twice");
    const fs::path d = tmp / "walk";
    ASSERT_EQ(runHexafly(kWalk + d.string()).status, 0);
    const std::string csv = readFile(d / "walk.csv"), summary = readFile(d / "summary.json");
    const auto r = runHexafly("--headless walk --duration 2 --seed 7 --quiet --out " + d.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("holds the results of a walk run (seed 1, status ok, written "), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("--overwrite"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--out OTHER"), std::string::npos) << r.output;
    EXPECT_EQ(readFile(d / "walk.csv"), csv) << "the first run's files are untouched";
    EXPECT_EQ(readFile(d / "summary.json"), summary);
    EXPECT_FALSE(fs::exists(d / FolderLock::kFileName)) << "a finished run leaves no lock file";
}

TEST(ResultFolder, AStudyOverAStudyIsRefused) {
    const ScratchDir tmp("rf-study");
    const fs::path s = tmp / "study";
    ASSERT_EQ(runHexafly("--headless study walk --seeds 1-2 --duration 1 --quiet --out " + s.string()).status, 0);
    const std::string table = readFile(s / "study.csv");
    const auto r = runHexafly("--headless study walk --seeds 5-5 --duration 1 --quiet --out " + s.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("a study of walk (2 seeds, 1-2"), std::string::npos) << r.output;
    EXPECT_EQ(readFile(s / "study.csv"), table);
    EXPECT_FALSE(fs::exists(s / "runs" / "seed-5"));
}

TEST(ResultFolder, OverwriteReplacesTheResults) {
    const ScratchDir tmp("rf-overwrite");
    const fs::path d = tmp / "walk";
    ASSERT_EQ(runHexafly(kWalk + d.string()).status, 0);
    const auto r = runHexafly("--headless walk --duration 2 --seed 7 --quiet --overwrite --out " + d.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(summaryOf(d)["seed"], 7);
    EXPECT_EQ(summaryOf(d)["settings"]["duration_s"], 2.0);
}

TEST(ResultFolder, OverwriteLeavesAFolderWithSomeoneElsesFileAlone) {
    const ScratchDir tmp("rf-foreign");
    const fs::path d = tmp / "walk";
    ASSERT_EQ(runHexafly(kWalk + d.string()).status, 0);
    std::ofstream(d / "my_notes.txt") << "mine\n";
    const std::string summary = readFile(d / "summary.json");
    const auto r = runHexafly("--headless walk --duration 2 --quiet --overwrite --out " + d.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("my_notes.txt, which hexafly did not write"), std::string::npos) << r.output;
    EXPECT_EQ(readFile(d / "summary.json"), summary) << "nothing removed";
    EXPECT_TRUE(fs::exists(d / "walk.csv"));
    EXPECT_EQ(readFile(d / "my_notes.txt"), "mine\n");
}

TEST(ResultFolder, AFolderWithoutResultsIsWrittenAsBefore) {
    const ScratchDir tmp("rf-other");
    std::ofstream(tmp / "my_notes.txt") << "mine\n";
    const auto r = runHexafly(kWalk + tmp.path().string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(tmp / "walk.csv"));
    EXPECT_EQ(readFile(tmp / "my_notes.txt"), "mine\n");
}

TEST(ResultFolder, OverwriteNeedsOut) {
    EXPECT_THROW(cli::parse({"--headless", "walk", "--overwrite"}), cli::UsageError);
    EXPECT_THROW(cli::parse({"--headless", "--resume", "/tmp/x", "--overwrite"}), cli::UsageError);
}

TEST(ResultFolder, OneProcessWritesAFolder) {
    const ScratchDir tmp("rf-lock");
    {
        const FolderLock held(tmp);
        EXPECT_EQ(FolderLock::holder(tmp), std::optional<long>(long(::getpid())));
        EXPECT_THROW(FolderLock again(tmp), ResultFolderError) << "even a second lock of this process";
        const auto r = runHexafly(kWalk + tmp.path().string());
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find("is being written by another hexafly process (pid " + std::to_string(::getpid())),
                  std::string::npos)
            << r.output;
        EXPECT_FALSE(fs::exists(tmp / "walk.csv"));
    }
    EXPECT_FALSE(FolderLock::holder(tmp)) << "released";
    EXPECT_FALSE(fs::exists(tmp / FolderLock::kFileName));
    EXPECT_EQ(runHexafly(kWalk + tmp.path().string()).status, 0);
}

TEST(ResultFolder, AKilledHolderLeavesNoLockAndTheRunResumesAtOnce) {
    const ScratchDir tmp("rf-killed");
    const fs::path d = tmp / "learn";
    const std::string exe = HEXAFLY_EXE, out = d.string();
    const char* argv[] = {exe.c_str(), "--headless", "learn", "--duration", "300",  "--checkpoint",
                          "20",        "--quiet",    "--out", out.c_str(),  nullptr};
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, const_cast<char**>(argv), environ), 0);
    // Wait for its first checkpoint, then check that a second writer is refused while it runs.
    bool checkpointed = false;
    for (int k = 0; k < 600 && !checkpointed; ++k) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        checkpointed = fs::exists(d / "checkpoint_learn.bin");
    }
    ASSERT_TRUE(checkpointed) << "the run wrote no checkpoint in 60 s";
    EXPECT_EQ(FolderLock::holder(d), std::optional<long>(long(pid)));
    const auto second = runHexafly(kWalk + out);
    EXPECT_EQ(second.status, 2) << second.output;
    EXPECT_NE(second.output.find("(pid " + std::to_string(pid) + ")"), std::string::npos) << second.output;
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    EXPECT_FALSE(FolderLock::holder(d)) << "the lock died with its holder (its file may stay)";
    const auto again = runHexafly("--headless walk --duration 1 --quiet --out " + out);
    EXPECT_EQ(again.status, 2) << "an unfinished run's folder is not written over: " << again.output;
    EXPECT_NE(again.output.find("--resume " + out), std::string::npos) << again.output;
    const auto resumed = runHexafly("--headless --resume " + out + " --quiet");
    EXPECT_EQ(resumed.status, 0) << resumed.output;
    EXPECT_EQ(summaryOf(d)["status"], "ok");
}

TEST(ResultFolder, MergeRefusesAShardStillBeingWritten) {
    const ScratchDir tmp("rf-merge");
    const fs::path a = tmp / "a", b = tmp / "b", m = tmp / "merged";
    for (const auto& [dir, shard] : {std::pair{a, "1/2"}, std::pair{b, "2/2"}})
        ASSERT_EQ(runHexafly("--headless study walk --seeds 1-2 --duration 1 --quiet --shard " + std::string(shard) +
                             " --out " + dir.string())
                      .status,
                  0);
    {
        const FolderLock writing(a);
        const auto r = runHexafly("--headless merge " + a.string() + " " + b.string() + " --out " + m.string());
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find("cannot merge " + a.string() + ": it is still being written"), std::string::npos)
            << r.output;
        EXPECT_FALSE(fs::exists(m));
    }
    const auto r = runHexafly("--headless merge " + a.string() + " " + b.string() + " --out " + m.string());
    EXPECT_EQ(r.status, 0) << r.output;
    const auto again = runHexafly("--headless merge " + a.string() + " " + b.string() + " --out " + m.string());
    EXPECT_EQ(again.status, 2) << "merge --out is a result folder too: " << again.output;
}

TEST(ResultFolder, TheNamesHexaflyWritesAreItsOwn) {
    for (const char* f : {"summary.json", "learn_map.json", "track.hxrec", "learn_weights_out_phi2.png",
                          "checkpoint_track.bin", ".learn.csv.part", ".summary.json.tmp-123", ".hexafly.lock",
                          "landscape_physics.friction_slip=0.0001.csv", "fig_5_2_hind_loop.png"})
        EXPECT_TRUE(isHexaflyEntry(f, false)) << f;
    for (const char* f : {"notes.txt", "data.csv", "learn_notes.txt", ".bashrc", "summary.json.bak"})
        EXPECT_FALSE(isHexaflyEntry(f, false)) << f;
    for (const char* d : {"runs", "figures", "study_learn_g1", "prelearn-2"})
        EXPECT_TRUE(isHexaflyEntry(d, true)) << d;
    EXPECT_FALSE(isHexaflyEntry("mine", true));
}
