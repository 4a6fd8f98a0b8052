// The recording container: values come back bit for bit, blocks check themselves, and a file
// cut anywhere (a killed run) reads up to its last whole block.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "core/io/recording_file.h"
#include "core/io/state_archive.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {

std::uint32_t bits(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, 4);
    return b;
}

// Three channels, 10 frames, blocks of 4: three blocks, one event in the second; written into
// the test's folder.
fs::path writeSample(const ScratchDir& dir, const std::string& name) {
    const fs::path f = dir / name;
    RecordingWriter w(f, {{"experiment", "test"}}, {"a", "b", "c"}, PartFile::Open::Fresh, {}, 4);
    for (int k = 0; k < 10; ++k) {
        if (k == 5)
            w.event({{"t", 0.5}, {"kind", "fall"}});
        w.frame({float(k), float(k) * 0.1f, k == 3 ? std::numeric_limits<float>::quiet_NaN() : -1e30f});
    }
    w.commit();
    return f;
}

}  // namespace

TEST(RecordingFile, BlockValuesComeBackBitForBit) {
    const std::vector<float> v{0.f,
                               1.f,
                               -0.f,
                               std::numeric_limits<float>::infinity(),
                               3.25f,
                               1e-40f,
                               std::numeric_limits<float>::quiet_NaN(),
                               7.f,
                               123456.789f};
    const std::vector<double> exact(3, 0.0);
    const std::vector<float> back = decodeBlockValues(encodeBlockValues(v, exact), exact, 3);
    ASSERT_EQ(back.size(), v.size());
    for (std::size_t k = 0; k < v.size(); ++k)
        EXPECT_EQ(bits(back[k]), bits(v[k])) << k;
}

TEST(RecordingFile, AQuantisedChannelComesBackOnItsGrid) {
    const double q = 1.0 / 1024;
    const std::vector<float> v{0.f, 3.f, 12.3456f, -2.f, 5.f, -7.77f, std::numeric_limits<float>::quiet_NaN(),
                               1.f, 4.f, 1e12f,    1.f,  1.f};  // two channels: quantised and exact
    const std::vector<double> quanta{q, 0.0};
    const std::vector<float> back = decodeBlockValues(encodeBlockValues(v, quanta), quanta, 6);
    for (std::size_t f = 0; f < 6; ++f) {
        const float in = v[2 * f], out = back[2 * f];
        if (std::isnan(in) || std::fabs(in) > 1e9f)
            EXPECT_TRUE(std::isnan(out)) << "off the grid's range: NaN, not a wrong number";
        else
            EXPECT_NEAR(out, in, q / 2 + 1e-9) << f;
        EXPECT_EQ(bits(back[2 * f + 1]), bits(v[2 * f + 1]));
    }
}

TEST(RecordingFile, AWrittenFileReadsBackWithItsHeaderFramesAndEvents) {
    const ScratchDir dir("rec-whole");
    const fs::path f = writeSample(dir, "whole");
    const RecordingData d = readRecording(f);
    EXPECT_EQ(d.header["experiment"], "test");
    EXPECT_EQ(d.header["version"], kRecordingFormatVersion);
    EXPECT_EQ(d.channels, (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(d.blocks, 3u);
    ASSERT_EQ(d.frames(), 10u);
    EXPECT_TRUE(d.truncated.empty());
    for (int k = 0; k < 10; ++k) {
        EXPECT_EQ(d.columns[d.channel("a")][k], float(k));
        EXPECT_EQ(d.columns[1][k], float(k) * 0.1f);
    }
    EXPECT_TRUE(std::isnan(d.columns[2][3]));
    ASSERT_EQ(d.events.size(), 1u);
    EXPECT_EQ(d.events[0]["kind"], "fall");
    EXPECT_THROW(d.channel("nope"), RecordingFileError);
}

TEST(RecordingFile, AFileCutAnywhereReadsUpToItsLastWholeBlock) {
    const ScratchDir dir("rec-cut");
    const fs::path f = writeSample(dir, "cut");
    std::ifstream in(f, std::ios::binary);
    const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const RecordingData whole = readRecording(f);
    std::size_t lastFrames = 0;
    int shortReads = 0, cleanCuts = 0;
    for (std::size_t cut = 0; cut < all.size(); ++cut) {
        const fs::path g = dir / "cut-part";
        std::ofstream(g, std::ios::binary).write(all.data(), std::streamsize(cut));
        try {
            const RecordingData d = readRecording(g);
            cleanCuts += d.truncated.empty() ? 1 : 0;  // a cut between blocks leaves a whole file
            EXPECT_TRUE(d.frames() == 0 || d.frames() == 4 || d.frames() == 8) << cut;
            EXPECT_GE(d.frames(), lastFrames) << "a longer file never reads fewer frames";
            lastFrames = d.frames();
            for (std::size_t k = 0; k < d.frames(); ++k)
                EXPECT_EQ(d.columns[0][k], whole.columns[0][k]);
            ++shortReads;
        } catch (const RecordingFileError& e) {
            EXPECT_NE(std::string(e.what()).find(g.string()), std::string::npos) << "the error names the file";
            EXPECT_EQ(lastFrames, 0u) << "only a cut inside the header is refused";
        }
        fs::remove(g);
    }
    EXPECT_GT(shortReads, 0);
    EXPECT_EQ(lastFrames, 8u);
    EXPECT_EQ(cleanCuts, 3) << "after the header and after blocks 1 and 2; every other cut says where it stopped";
}

TEST(RecordingFile, ACorruptBlockStopsTheReadingThereAndSaysSo) {
    const ScratchDir dir("rec-corrupt");
    const fs::path f = writeSample(dir, "corrupt");
    std::fstream io(f, std::ios::binary | std::ios::in | std::ios::out);
    io.seekg(0, std::ios::end);
    const auto size = std::size_t(io.tellg());
    io.seekp(std::streamoff(size - 3));
    io.put('\x55');
    io.close();
    const RecordingData d = readRecording(f);
    EXPECT_EQ(d.frames(), 8u);
    EXPECT_NE(d.truncated.find("block 3"), std::string::npos) << d.truncated;
}

TEST(RecordingFile, WhatIsNotARecordingIsRefusedNamingTheFile) {
    const ScratchDir dir("rec-notrec");
    const fs::path f = dir / "notrec";
    std::ofstream(f) << "{\"hello\": 1}";
    try {
        readRecording(f);
        FAIL();
    } catch (const RecordingFileError& e) {
        EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos);
    }
    EXPECT_THROW(readRecording(dir / "missing"), RecordingFileError);
}

TEST(RecordingFile, ACheckpointCutsTheFileBackOnResume) {
    const ScratchDir dir("rec-resume");
    const fs::path f = dir / "resume";
    std::string saved;
    {
        RecordingWriter w(f, {}, {"a"}, PartFile::Open::Fresh, {}, 100);
        for (int k = 0; k < 5; ++k)
            w.frame({float(k)});
        StateWriter s;
        w.state(s);
        saved = s.data();
        for (int k = 5; k < 9; ++k)
            w.frame({float(100 + k)});
        w.endBlock();  // written after the checkpoint, then the run is killed
    }
    {
        RecordingWriter w(f, {}, {"a"}, PartFile::Open::Resume, {}, 100);
        StateReader r(saved);
        w.state(r);
        for (int k = 5; k < 9; ++k)
            w.frame({float(k)});
        w.commit();
    }
    const RecordingData d = readRecording(f);
    ASSERT_EQ(d.frames(), 9u);
    for (int k = 0; k < 9; ++k)
        EXPECT_EQ(d.columns[0][k], float(k));
}
