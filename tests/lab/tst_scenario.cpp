// Tests for lab/registry/scenario.cpp: the built-in scenarios load, and bad files are
// rejected with the file and the field named.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/learning/motor_map.h"
#include "lab/registry/registry.h"
#include "lab/registry/scenario.h"
#include "physics/hexapod.h"
#include "physics/robot_description.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {
fs::path scenarioDir() {
    return fs::path(defaultRobotFile()).parent_path().parent_path() / "scenarios";
}

void expectError(const std::string& body, const std::string& needle) {
    const ScratchDir dir("scenario");
    const fs::path f = dir / "scenario.json";
    std::ofstream(f) << body;
    try {
        loadScenario(f.string());
        ADD_FAILURE() << "accepted: " << body;
    } catch (const ScenarioError& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
    }
}
const std::string head = R"("format": "hexafly-scenario", "version": 1, )";
}  // namespace

TEST(Scenario, BuiltInsLoad) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(scenarioDir())) {
        if (e.path().extension() != ".json")
            continue;
        const Scenario s = loadScenario(e.path().string());
        EXPECT_FALSE(s.values.empty()) << e.path();
        EXPECT_EQ(s.spec.kind, s.kind) << e.path();
        ++n;
    }
    EXPECT_GE(n, 4);
    const Scenario t = loadScenario((scenarioDir() / "track_paper.json").string());
    EXPECT_EQ(t.kind, ExperimentKind::Track);
    EXPECT_TRUE(t.spec.frozen);
    ASSERT_EQ(t.spec.profile.speedsBlS.size(), 3u);
    EXPECT_DOUBLE_EQ(t.spec.referenceProfile().startsS[1], 150);
    const Scenario w = loadScenario((scenarioDir() / "walk_obstacles.json").string());
    EXPECT_EQ(w.spec.sim.arena.obstacles.size(), 2u);
    EXPECT_TRUE(w.spec.sim.arena.walls);
    EXPECT_DOUBLE_EQ(w.spec.sim.controller.phases.phi2, 180);
    EXPECT_DOUBLE_EQ(w.spec.durationS, 30);
    EXPECT_DOUBLE_EQ(t.spec.sim.world.contact.slip, 3e-4) << "the default robot's pads slip";
    const Scenario stick = loadScenario((scenarioDir() / "track_sticking.json").string());
    EXPECT_DOUBLE_EQ(stick.spec.sim.world.contact.slip, 0);
    EXPECT_DOUBLE_EQ(stick.spec.design.stride, 1.5);
    EXPECT_EQ(stick.spec.preLearnSpeedsBlS, std::vector<double>({0.57}));
    EXPECT_EQ(stick.spec.seed, 11u);
    const Scenario tiled = loadScenario((scenarioDir() / "track_tiled_map.json").string());
    EXPECT_EQ(tiled.spec.map.inputDim, 5) << "error and the two phases on their circles";
    EXPECT_TRUE(tiled.spec.map.inputFixed);
    EXPECT_TRUE(tiled.spec.map.signedSteps);
    EXPECT_EQ(tiled.spec.map.rows * tiled.spec.map.cols, 16);
    EXPECT_TRUE(MotorMap(tiled.spec.map, 1).tilesTheTorus());
    const Scenario paper = loadScenario((scenarioDir() / "track_paper_map.json").string());
    EXPECT_EQ(paper.spec.map.inputDim, 1) << "the paper's map: the speed error alone";
    EXPECT_FALSE(paper.spec.map.inputFixed);
    EXPECT_FALSE(paper.spec.map.signedSteps);
    EXPECT_FALSE(MotorMap(paper.spec.map, 1).tilesTheTorus());
    EXPECT_EQ(paper.spec.preLearnRounds, 1) << "learned once, as its description's counts were measured";
    EXPECT_EQ(tiled.spec.preLearnRounds, 1);
    EXPECT_EQ(t.spec.preLearnRounds, 1) << "the default: learned once, as the paper does";
    EXPECT_DOUBLE_EQ(paper.spec.frozenErrorScaleBlS, 0)
        << "frozen, the gain it learned with, as its counts were measured";
    EXPECT_DOUBLE_EQ(tiled.spec.frozenErrorScaleBlS, 0);
    EXPECT_DOUBLE_EQ(t.spec.frozenErrorScaleBlS, 0.125) << "the default: frozen, full steps at 0.125 BL/s of error";
    EXPECT_DOUBLE_EQ(t.spec.map.errorScaleBlS, 0.25) << "... and learning at 0.25";
    for (const Scenario* s : {&paper, &tiled}) {
        EXPECT_FALSE(s->spec.avoidance.strideChange.wholeLeg) << "the reversed-coxa turn, as its counts were measured";
        EXPECT_FALSE(s->spec.avoidance.strideChange.inSwing);
    }
    EXPECT_TRUE(t.spec.avoidance.strideChange.wholeLeg) << "the default turn: the whole leg, in swing";
    EXPECT_TRUE(t.spec.avoidance.strideChange.inSwing);
}

TEST(Scenario, ErrorsNameTheField) {
    expectError("{", "not valid JSON");
    expectError(R"({"format": "other", "version": 1, "experiment": "walk"})", "'format'");
    expectError("{" + head + R"("experiment": "fly"})", "'experiment': must be one of");
    expectError("{" + head + R"("experiment": "walk", "sed": 3})", "'sed': unknown field");
    expectError("{" + head + R"("experiment": "walk", "dt_s": 0.5})", "'dt_s': must be in");
    expectError("{" + head + R"("experiment": "walk", "controller": {"gait": "G7"}})", "'controller.gait'");
    expectError("{" + head + R"("experiment": "walk", "controller": {"phases_deg": [10]}})", "'controller.phases_deg'");
    expectError("{" + head + R"("experiment": "learn", "reference": {"speeds_bl_s": [-1]}})",
                "'reference.speeds_bl_s'");
    expectError(
        "{" + head +
            R"("experiment": "walk", "arena": {"walls": true, "obstacles": [{"x_mm": 0, "y_mm": 0, "size_x_mm": -2, "size_y_mm": 1}]}})",
        "'arena.obstacles': [0].size_x_mm must be in");
    expectError("{" + head + R"("experiment": "walk", "robot": "nowhere/fly.urdf"})",
                "'robot': file 'nowhere/fly.urdf' not found");
    expectError("{" + head + R"("experiment": "learn", "learning": {"mode": "sometimes"}})", "'learning.mode'");
    expectError("{" + head + R"("experiment": "learn", "learning": {"phase_box": true}})", "'learning.phase_box'");
    expectError("{" + head + R"("experiment": "learn", "learning": {"map_input": "error", "local_linear": true}})",
                "'learning.local_linear': a local linear map needs the phases");
    expectError("{" + head + R"("experiment": "learn", "learning": {"map_input": "error", "blend_deg": 20}})",
                "'learning.blend_deg': blending the map's outputs needs the phases");
    expectError("{" + head + R"("experiment": "learn", "learning": {"map_input": "error,phases", "local_linear": true,
                               "output_mean": true}})",
                "'learning.output_mean': a mean output and a local linear map");
    expectError("{" + head + R"("experiment": "learn", "learning": {"steps": "signed_error", "output_slope": true,
                               "output_mean": true}})",
                "'learning.output_slope': slope outputs cannot be combined");
    expectError("{" + head + R"("experiment": "learn", "learning": {"phase_box": {"phi2": [10]}}})",
                "'learning.phase_box': must be false or");
    expectError("{" + head + R"("experiment": "learn", "learning": {"strict": true}})", "renamed");
    expectError(
        "{" + head +
            R"("experiment": "track", "duration_s": 100, "reference": {"speeds_bl_s": [0.6, 0.7], "starts_s": [0, 150]}})",
        "not before the end of the run");
    expectError("{" + head + R"("experiment": "walk", "arena": 5})", "'arena': must be an object");
    expectError("{" + head +
                    R"("experiment": "learn", "learning": {"phase_box": {"phi2": [10, 20], "phi3": [50, 40]}}})",
                "phi3 range");
}

TEST(Scenario, PhaseBoxAndGate) {
    const ScratchDir dir("scenario-box");
    const fs::path f = dir / "box.json";
    std::ofstream(f)
        << "{" + head +
               R"("experiment": "learn", "learning": {"gate": "strict", "phase_box": {"phi2": [200, 300], "phi3": [100, 250]}}})";
    const ExperimentSpec c = loadScenario(f.string()).spec;
    EXPECT_TRUE(c.map.strictImprovement);
    EXPECT_TRUE(c.phaseBox.enabled);
    EXPECT_DOUBLE_EQ(c.phaseBox.phi2.lo, 200);
    EXPECT_DOUBLE_EQ(c.phaseBox.phi3.hi, 250);
    std::ofstream(f) << "{" + head + R"("experiment": "learn", "learning": {"phase_box": false}})";
    EXPECT_FALSE(loadScenario(f.string()).spec.phaseBox.enabled);
    std::ofstream(f) << "{" + head + R"("experiment": "learn"})";
    const ExperimentSpec d = loadScenario(f.string()).spec;
    EXPECT_FALSE(d.phaseBox.enabled) << "defaults as on the command line";
    EXPECT_FALSE(d.map.strictImprovement);
    EXPECT_EQ(settingsOf(d), settingsOf(ExperimentSpec::forKind(ExperimentKind::Learn)));
}

TEST(Scenario, AFolderIsNotAScenario) {
    // Found by tests/fuzz: reading a folder threw std::ios_base::failure past every handler.
    const ScratchDir tmp("scenario-folder");
    const fs::path d = tmp / "folder.json";
    fs::create_directories(d);
    try {
        loadScenario(d.string());
        ADD_FAILURE() << "read a folder";
    } catch (const ScenarioError& e) {
        EXPECT_NE(std::string(e.what()).find("is a folder, not a scenario file"), std::string::npos) << e.what();
    }
    EXPECT_THROW(MotorMap::load(d.string()), MotorMapFileError);
    EXPECT_THROW(loadRobotDescription(d.string(), jointChannelNames()), RobotFileError);
}
