// Tests for the Motor Map whose outputs are the mean of what was rewarded
// (MotorMapParams::outputMean, core/learning/motor_map.cpp): the output is exactly the
// neighbourhood-weighted mean of every rewarded direction, where Eq. 5.12's rate forgets the
// early ones; unrewarded trials leave it; the file, the checkpoint and the parameter checks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "io/state_archive.h"
#include "learning/motor_map.h"
#include "tiled_map.h"

using namespace hexafly;
namespace fs = std::filesystem;
using maptest::at;

namespace {
MotorMapParams tiled(bool mean) {
    MotorMapParams p = maptest::tiledMapParams();
    p.outputMean = mean;
    return p;
}

/// Tries `direction` at G1's tile's centre (neuron 5) and reports it with reward change drf.
void teach(MotorMap& m, double d2, double d3, double drf) {
    MotorMap::Action a = m.propose(at(300.0, 180.0));
    MotorMap::Vec d(2);
    d << d2, d3;
    a.increment = d * a.scale;
    m.learn(a, at(300.0, 180.0), drf);
}
}  // namespace

TEST(MotorMapMean, TheOutputIsTheMeanOfEveryRewardedDirection) {
    MotorMap mean(tiled(true), 5), recent(tiled(false), 5);
    for (int k = 0; k < 15; ++k) {  // ten trials rewarded up phi2, then five up phi3
        const double d2 = k < 10 ? 40.0 : 0.0, d3 = k < 10 ? 0.0 : 40.0;
        teach(mean, d2, d3, 1.0);
        teach(recent, d2, d3, 1.0);
    }
    // Neuron 5 won every trial (its neighbourhood factor 1): its output is the plain mean.
    EXPECT_NEAR(mean.wOut(5)(0), 400.0 / 15.0, 1e-9);
    EXPECT_NEAR(mean.wOut(5)(1), 200.0 / 15.0, 1e-9);
    EXPECT_NEAR(mean.outputMass(5), 15.0, 1e-12);
    // Eq. 5.12's rate (floor 0.2) keeps mostly the last five: up phi3 more than up phi2.
    EXPECT_GT(recent.wOut(5)(1), recent.wOut(5)(0));
    EXPECT_GT(recent.wOut(5)(1), mean.wOut(5)(1) + 10.0);
    // A neighbour moved only by neuron 5's trials holds the same mean (one shared factor).
    EXPECT_NEAR(mean.wOut(4)(0), 400.0 / 15.0, 1e-9);
    EXPECT_NEAR(mean.outputMass(4), 15.0 * mean.neighbourhood(4, 5), 1e-12);
    EXPECT_EQ(recent.outputMass(5), 0.0) << "no mass without outputMean";
}

TEST(MotorMapMean, AnUnrewardedTrialLeavesTheOutput) {
    MotorMap m(tiled(true), 5);
    teach(m, 40, 0, 1.0);
    const MotorMap::Vec before = m.wOut(5);
    teach(m, -40, 0, -1.0);  // worse: not learned
    EXPECT_EQ(m.wOut(5), before);
    EXPECT_NEAR(m.outputMass(5), 1.0, 1e-12);
    EXPECT_NEAR(before(0), 40.0, 1e-9) << "the first rewarded trial replaces the random start";
}

TEST(MotorMapMean, TheMeanSurvivesTheFileAndTheCheckpoint) {
    MotorMap m(tiled(true), 3);
    teach(m, 40, 0, 1.0);
    teach(m, 0, 40, 1.0);
    const fs::path f = fs::temp_directory_path() / ("hexafly-mmm-" + std::to_string(::getpid()) + ".json");
    m.save(f.string());
    MotorMap back = MotorMap::load(f.string());
    EXPECT_TRUE(back.params().outputMean);
    for (int i = 0; i < m.neurons(); ++i)
        EXPECT_EQ(back.outputMass(i), m.outputMass(i)) << "neuron " << i;
    teach(m, -40, 0, 1.0);
    teach(back, -40, 0, 1.0);
    EXPECT_NEAR(back.wOut(5)(0), m.wOut(5)(0), 1e-9) << "a loaded map goes on averaging where it was";

    nlohmann::json j = nlohmann::json::parse(std::ifstream(f));
    j["neurons"][2]["output_mass"] = -1.0;
    std::ofstream(f) << j.dump();
    try {
        MotorMap::load(f.string());
        ADD_FAILURE() << "a negative output_mass was accepted";
    } catch (const MotorMapFileError& e) {
        EXPECT_NE(std::string(e.what()).find("neuron 2: 'output_mass'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
    }
    MotorMap(tiled(false), 3).save(f.string());
    const nlohmann::json pj = nlohmann::json::parse(std::ifstream(f));
    EXPECT_FALSE(pj["params"].contains("output_mean")) << "other maps' files stay as they were";
    EXPECT_FALSE(pj["neurons"][0].contains("output_mass"));
    fs::remove(f);

    StateWriter w;
    m.state(w);
    MotorMap restored(tiled(true), 99);
    StateReader r(w.data());
    restored.state(r);
    EXPECT_TRUE(r.atEnd());
    EXPECT_EQ(restored.outputMass(5), m.outputMass(5));
    EXPECT_EQ(restored.wOut(5), m.wOut(5));
}

TEST(MotorMapMean, AMeanOutputIsNotALocalLinearMap) {
    MotorMapParams p = tiled(true);
    p.localLinear = true;
    EXPECT_THROW(MotorMap(p, 1), std::invalid_argument);
}
