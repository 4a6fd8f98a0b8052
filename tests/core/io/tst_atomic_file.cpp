// Tests for core/io/atomic_file.cpp and core/io/output_dir.cpp.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/io/atomic_file.h"
#include "core/io/output_dir.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {
std::size_t entries(const fs::path& d) {
    return std::distance(fs::directory_iterator(d), fs::directory_iterator());
}
}  // namespace

TEST(AtomicFile, UncommittedWriteLeavesNothing) {
    const ScratchDir d("atomic");
    {
        AtomicFileWriter w(d / "a.csv");
        w.stream() << "partial";
    }
    EXPECT_EQ(entries(d), 0u);
    {
        std::ofstream(d / "b.json") << "old";
        AtomicFileWriter w(d / "b.json");
        w.stream() << "new";
        // Before commit the old content is intact.
        std::ifstream in(d / "b.json");
        std::string s;
        in >> s;
        EXPECT_EQ(s, "old");
        w.commit();
    }
    std::ifstream in(d / "b.json");
    std::string s;
    in >> s;
    EXPECT_EQ(s, "new");
    EXPECT_EQ(entries(d), 1u);
}

TEST(OutputDir, AbandonRemovesWhatTheRunCreated) {
    const ScratchDir tmp("outdir");
    const fs::path d = tmp / "outdir" / "nested" / "run";
    OutputDir out;
    out.prepare(d);
    EXPECT_TRUE(fs::is_directory(d));
    writeFileAtomically(out.file("summary.json"), "{}");
    out.abandon();
    EXPECT_FALSE(fs::exists(d.parent_path().parent_path()));
}

TEST(OutputDir, ExistingFolderKeepsForeignFiles) {
    const ScratchDir d("existing");
    std::ofstream(d / "mine.txt") << "keep";
    OutputDir out;
    out.prepare(d);
    writeFileAtomically(out.file("summary.json"), "{}");
    out.abandon();
    EXPECT_TRUE(fs::exists(d / "mine.txt"));
    EXPECT_FALSE(fs::exists(d / "summary.json"));
}

TEST(OutputDir, UnusableFoldersAreReported) {
    const ScratchDir d("file");
    std::ofstream(d / "plain") << "x";
    OutputDir out;
    EXPECT_THROW(out.prepare(d / "plain"), std::runtime_error);
    EXPECT_THROW(out.prepare(d / "plain" / "sub"), std::runtime_error);
    EXPECT_THROW(out.prepare("/proc/hexafly-cannot-exist"), std::runtime_error);
}
