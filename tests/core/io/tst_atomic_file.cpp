// Tests for core/io/atomic_file.cpp and core/io/output_dir.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.h"
#include "io/output_dir.h"

using namespace hexafly;
namespace fs = std::filesystem;

namespace {
fs::path freshDir(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("hexafly-test-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}
std::size_t entries(const fs::path& d) {
    return std::distance(fs::directory_iterator(d), fs::directory_iterator());
}
}  // namespace

TEST(AtomicFile, UncommittedWriteLeavesNothing) {
    const fs::path d = freshDir("atomic");
    fs::create_directories(d);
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
    fs::remove_all(d);
}

TEST(OutputDir, AbandonRemovesWhatTheRunCreated) {
    const fs::path d = freshDir("outdir") / "nested" / "run";
    OutputDir out;
    out.prepare(d);
    EXPECT_TRUE(fs::is_directory(d));
    writeFileAtomically(out.file("summary.json"), "{}");
    out.abandon();
    EXPECT_FALSE(fs::exists(d.parent_path().parent_path()));
}

TEST(OutputDir, ExistingFolderKeepsForeignFiles) {
    const fs::path d = freshDir("existing");
    fs::create_directories(d);
    std::ofstream(d / "mine.txt") << "keep";
    OutputDir out;
    out.prepare(d);
    writeFileAtomically(out.file("summary.json"), "{}");
    out.abandon();
    EXPECT_TRUE(fs::exists(d / "mine.txt"));
    EXPECT_FALSE(fs::exists(d / "summary.json"));
    fs::remove_all(d);
}

TEST(OutputDir, UnusableFoldersAreReported) {
    const fs::path d = freshDir("file");
    fs::create_directories(d);
    std::ofstream(d / "plain") << "x";
    OutputDir out;
    EXPECT_THROW(out.prepare(d / "plain"), std::runtime_error);
    EXPECT_THROW(out.prepare(d / "plain" / "sub"), std::runtime_error);
    EXPECT_THROW(out.prepare("/proc/hexafly-cannot-exist"), std::runtime_error);
    fs::remove_all(d);
}
