// A run's recording read back: every frame gives the sample the live plots had (as float32
// holds it) and the snapshot the 3D view drew; iterations and events survive; a recording
// describes its own robot and arena.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "lab/registry/experiment_spec.h"
#include "physics/recording/recording_reader.h"
#include "physics/recording/run_recorder.h"
#include "physics/simulation.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {

bool sameAsFloat(double recorded, double live) {
    return (std::isnan(recorded) && std::isnan(live)) || recorded == double(float(live));
}

}  // namespace

TEST(Recording, EveryFrameGivesTheLiveSampleAndSnapshotBack) {
    const ScratchDir dir("recording-frames");
    SimulationConfig config = defaultSimulationConfig();
    config.arena.obstacles.push_back({10, 5, 4, 3, 2});
    Simulation sim(config, 7);
    const fs::path file = dir / "walk.hxrec";
    std::vector<SimSample> live;
    std::vector<SimSnapshot> shots;
    {
        RunRecorder rec(file, sim, {{"experiment", "walk"}, {"seed", 7}}, 50.0, PartFile::Open::Fresh);
        for (int k = 0; k < 300; ++k) {
            sim.step();
            const SimSample smp = sampleOf(sim, k < 150 ? 0.5 : 0.7, k >= 200 && k < 220 ? 1 : 0);
            rec.step(sim, smp);
            if (sim.stepCount() % framesEverySteps(config.world.dt, 50.0) == 0) {
                live.push_back(smp);
                shots.push_back(sim.snapshot());
            }
        }
        LearnSample it;
        it.it.index = 1;
        it.it.tS = 2.5;
        it.it.speedBlS = 0.61;
        it.it.winner = 4;
        it.wIn = {0.1, 0.2};
        it.wOut2 = {1, 2};
        it.wOut3 = {3, 4};
        rec.iteration(it);
        rec.note(2.6, "recovery", "rolled back");
        rec.commit();
    }
    const Recording r = Recording::open(dir);  // a result folder finds its recording
    EXPECT_EQ(r.file(), file);
    EXPECT_EQ(r.title(), "walk seed 7");
    EXPECT_TRUE(r.truncated().empty());
    EXPECT_EQ(r.robot().links.size(), sim.robot().description().links.size());
    ASSERT_EQ(r.arena().obstacles.size(), 1u);
    EXPECT_EQ(r.arena().obstacles[0].sizeY, 3);
    EXPECT_DOUBLE_EQ(r.bodyLengthMm(), sim.snapshot().bodyLengthMm);
    ASSERT_EQ(r.frames(), live.size());
    ASSERT_GT(r.frames(), 100u);
    for (std::size_t f = 0; f < r.frames(); ++f) {
        const SimSample& a = r.sample(f);
        const SimSample& b = live[f];
        ASSERT_DOUBLE_EQ(a.t, b.t) << f;
        EXPECT_EQ(r.time(f), b.t);
        EXPECT_EQ(a.contact, b.contact);
        EXPECT_EQ(a.stanceCommanded, b.stanceCommanded);
        EXPECT_EQ(a.turning, b.turning);
        EXPECT_TRUE(sameAsFloat(a.x, b.x) && sameAsFloat(a.y, b.y) && sameAsFloat(a.vRef, b.vRef));
        EXPECT_TRUE(sameAsFloat(a.phi2, b.phi2) && sameAsFloat(a.phi3, b.phi3));
        for (int c = 0; c < kCommandCells; ++c)
            EXPECT_TRUE(sameAsFloat(a.cellX1[c], b.cellX1[c]) && sameAsFloat(a.cellX2[c], b.cellX2[c])) << f;
        for (int l = 0; l < kLegCount; ++l)
            EXPECT_TRUE(sameAsFloat(a.legX1[l], b.legX1[l]) && sameAsFloat(a.doubleX1[l], b.doubleX1[l])) << f;
        SimSnapshot s;
        SimSample smp;
        int iterations = -1;
        r.frame(f, &s, &smp, &iterations);
        EXPECT_EQ(s.step, shots[f].step);
        EXPECT_EQ(s.body.xyz, shots[f].body.xyz.cast<float>().cast<double>()) << "the body's position is exact";
        EXPECT_EQ(iterations, 0);
        ASSERT_EQ(s.links.size(), shots[f].links.size());
        for (std::size_t l = 0; l < s.links.size(); ++l) {
            EXPECT_LT((s.links[l].xyz - shots[f].links[l].xyz).norm(), 1e-3) << "on the 1/1024 mm grid";
            EXPECT_LT((s.links[l].rot - shots[f].links[l].rot).norm(), 2e-4) << "quaternion on a 2^-15 grid";
        }
        EXPECT_EQ(s.upright, shots[f].upright);
        EXPECT_EQ(s.footContact, shots[f].footContact);
        for (int j = 0; j < kLegCount; ++j)
            EXPECT_LT((s.footForce[j] - shots[f].footForce[j]).norm(), 0.2) << "on the 1/8 nN grid";
        EXPECT_EQ(s.rayDistance.size(), shots[f].rayDistance.size());
    }
    EXPECT_EQ(r.frameAt(r.time(10)), 10u);
    EXPECT_EQ(r.frameAt(r.time(10) + 0.5 * (r.time(11) - r.time(10))), 10u);
    EXPECT_EQ(r.frameAt(-5), 0u);
    EXPECT_EQ(r.frameAt(1e9), r.frames() - 1);
    ASSERT_EQ(r.iterations().size(), 1u);
    EXPECT_EQ(r.iterations()[0].winner, 4);
    EXPECT_EQ(r.iterations()[0].wOut3[1], 4);
    EXPECT_EQ(r.iterationsAt(2.4), 0u);
    EXPECT_EQ(r.iterationsAt(2.5), 1u);
    int segments = 0, reflexes = 0, recoveries = 0;
    for (const RecordedEvent& e : r.events()) {
        segments += e.kind == "segment";
        reflexes += e.kind == "reflex";
        recoveries += e.kind == "recovery";
    }
    EXPECT_EQ(segments, 2) << "the reference's two values";
    EXPECT_EQ(reflexes, 1);
    EXPECT_EQ(recoveries, 1);
}

TEST(Recording, AFolderWithoutARecordingAndAForeignFileAreRefusedByName) {
    const ScratchDir dir("recording-empty");
    EXPECT_THROW(Recording::open(dir), RecordingFileError);
    const fs::path f = dir / "x.hxrec";
    {
        RecordingWriter w(f, {{"experiment", "x"}}, {"a", "b"}, PartFile::Open::Fresh);
        w.frame({1, 2});
        w.commit();
    }
    try {
        Recording::open(f);
        FAIL();
    } catch (const RecordingFileError& e) {
        EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
    }
}
