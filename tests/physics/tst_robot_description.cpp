// Tests for physics/robot_description.cpp: the shipped robot loads with the morphology of
// SPEC §4, and bad files are rejected with a message naming the file, line and field.
#include <fstream>
#include <tuple>

#include <gtest/gtest.h>
#include <ode/ode.h>

#include "lab/registry/experiment_spec.h"
#include "physics/hexapod.h"
#include "physics/ode_runtime.h"
#include "physics/robot_description.h"
#include "physics/simulation.h"
#include "tests/physics/physics_test_util.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::robotVariant;

namespace {
RobotDescription load(const std::string& f) {
    return loadRobotDescription(f, jointChannelNames());
}

void expectError(const std::string& file, const std::string& needle) {
    try {
        load(file);
        ADD_FAILURE() << "accepted " << file;
    } catch (const RobotFileError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(needle), std::string::npos) << msg;
        EXPECT_NE(msg.find(file), std::string::npos) << "names the file: " << msg;
    }
}
}  // namespace

TEST(RobotDescription, DefaultRobotMatchesTheSpecMorphology) {
    const RobotDescription d = load(defaultRobotFile());
    EXPECT_EQ(d.links.size(), 19u);
    EXPECT_EQ(d.joints.size(), 18u);
    EXPECT_EQ(d.links[0].name, "body");
    double mass = 0;
    for (const auto& l : d.links)
        mass += l.mass;
    EXPECT_NEAR(mass, 1.0, 1e-9);  // mg
    EXPECT_DOUBLE_EQ(d.bodyLength, 2.5);
    // Front, middle and hind legs differ (femur lengths 0.705, 0.784, 0.836 mm).
    const auto femurJointX = [&](const char* leg) {
        for (const auto& j : d.joints)
            if (j.name == std::string(leg) + "_tibia")
                return j.origin.xyz.norm();
        return 0.0;
    };
    EXPECT_NEAR(femurJointX("L1"), 0.705, 1e-6);
    EXPECT_NEAR(femurJointX("L2"), 0.784, 1e-6);
    EXPECT_NEAR(femurJointX("R3"), 0.836, 1e-6);
    for (const auto& j : d.joints) {
        EXPECT_FALSE(j.command.empty()) << j.name;
        EXPECT_GT(j.effort, 0) << j.name;
    }
}

TEST(RobotDescription, MissingAndMalformedFiles) {
    expectError("/nonexistent/robot.urdf", "not found");
    const auto broken = robotVariant("broken", "</robot>", "<link name=\"x\">");
    expectError(broken, "malformed XML");
}

TEST(RobotDescription, NonPositiveMassNamesTheLink) {
    const auto f = robotVariant("mass", "<mass value=\"0.005\"/>", "<mass value=\"-0.005\"/>");
    expectError(f, "link 'L1_coxa': mass must be in [1e-6, 1e9] mg");
    try {
        load(f);
    } catch (const RobotFileError& e) {
        EXPECT_NE(std::string(e.what()).find(f.path() + ":"), std::string::npos) << "names the line: " << e.what();
    }
}

TEST(RobotDescription, UnknownAndMissingCommands) {
    expectError(robotVariant("cmd", "name=\"L1.coxa\"", "name=\"L7.coxa\""), "unknown command 'L7.coxa'");
    expectError(robotVariant("nocmd", "<hexafly:command name=\"R3.tibia\"", "<hexafly:ignored name=\"R3.tibia\""),
                "no joint is driven by controller command 'R3.tibia'");
}

TEST(RobotDescription, StructuralErrors) {
    expectError(robotVariant("parent", "<parent link=\"body\"/><child link=\"L1_coxa\"/>",
                             "<parent link=\"thorax\"/><child link=\"L1_coxa\"/>"),
                "unknown parent link 'thorax'");
    expectError(robotVariant("geom", "<sphere radius=\"0.25\"/>", "<torus radius=\"0.25\"/>"),
                "unknown geometry <torus>");
    expectError(robotVariant("limit", "lower=\"-1.01788\"", "lower=\"2.5\""), "limits need");
    expectError(robotVariant("num", "<mass value=\"0.91\"/>", "<mass value=\"heavy\"/>"), "not a finite number");
    expectError(robotVariant("type", "type=\"revolute\"", "type=\"prismatic\""), "not supported");
}

namespace fs = std::filesystem;

TEST(RobotDescription, HugeNumbersAreRefusedBeforeTheyReachOde) {
    const hexafly::testing::ScratchDir dir("huge");
    // Mutations that once aborted the program inside ODE (dxNormalize3/4 assertions).
    const std::string text = [] {
        std::ifstream in(defaultRobotFile());
        return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    const fs::path f = dir / "huge.urdf";
    for (const auto& [from, to, needle] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"<inertial><origin xyz=\"", "<inertial><origin xyz=\"1e308 ", "<origin xyz> = '1e308"},
             {"<axis xyz=\"", "<axis xyz=\"1e308 ", "<axis xyz> = '1e308"},
             {"<mass value=\"", "<mass value=\"1e300", "out of range"}}) {
        std::string mutated = text;
        const auto at = mutated.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        // Replace the first number after `from` with the huge one.
        const auto end = mutated.find_first_of(" \"", at + from.size());
        mutated.replace(at, end - at, to.substr(0, to.size() - (to.back() == ' ' ? 1 : 0)));
        std::ofstream(f) << mutated;
        try {
            loadRobotDescription(f.string(), jointChannelNames());
            ADD_FAILURE() << "accepted " << to;
        } catch (const RobotFileError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
        }
    }
}

TEST(RobotDescription, NumbersOutsideTheirPhysicalRangeAreRefused) {
    // Each once passed the reader and made ODE fault inside a step, or could (tests/fuzz).
    expectError(robotVariant("tinymass", "<mass value=\"0.005\"/>", "<mass value=\"1e-9\"/>"),
                "mass must be in [1e-6, 1e9] mg");
    expectError(robotVariant("flat", "iyy=\"5.0625e-06\"", "iyy=\"5.0625e-12\""), "inertia is degenerate");
    expectError(robotVariant("gyration", "<mass value=\"0.005\"/>", "<mass value=\"1e9\"/>"),
                "inertia does not fit the mass");
    expectError(robotVariant("speed", "velocity=\"12\"", "velocity=\"1e6\""), "rad/s is out of range");
    expectError(robotVariant("thin", "radius=\"0.03\"", "radius=\"1e-9\""), "out of range ([1e-4, 1e4])");
    expectError(robotVariant("zero", "zero_deg=\"10\"", "zero_deg=\"1e5\""), "zero_deg> must be in [-360, 360]");
}

TEST(RobotDescription, ARobotTheBuilderRefusesLeavesNothingAllocated) {
    // The reader accepts it; building its legs fails (no foot to sense contacts with). The
    // world, spaces and bodies made before that are freed (the sanitizer suite checks leaks).
    SimulationConfig c;
    const auto file = robotVariant("nofoot", "<collision name=\"foot\">", "<collision name=\"hand\">");
    c.robotFile = file;
    c.cpgWarmupS = 0;
    try {
        Simulation s(c, 1);
        ADD_FAILURE() << "built a robot without a foot";
    } catch (const RobotFileError& e) {
        EXPECT_NE(std::string(e.what()).find("needs a <collision name=\"foot\">"), std::string::npos) << e.what();
    }
}

TEST(RobotDescription, TextAndFileReadTheSame) {
    std::ifstream in(defaultRobotFile());
    const std::string text(std::istreambuf_iterator<char>(in), {});
    const RobotDescription a = load(defaultRobotFile());
    const RobotDescription b = parseRobotDescription(text, "given.urdf", jointChannelNames());
    ASSERT_EQ(a.links.size(), b.links.size());
    for (std::size_t i = 0; i < a.links.size(); ++i) {
        EXPECT_EQ(a.links[i].name, b.links[i].name);
        EXPECT_EQ(a.links[i].mass, b.links[i].mass);
    }
    try {
        parseRobotDescription(text.substr(0, text.size() / 2), "given.urdf", jointChannelNames());
        ADD_FAILURE() << "accepted half a file";
    } catch (const RobotFileError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("given.urdf:", 0), 0u) << e.what();
    }
}

TEST(OdeRuntime, OdeAssertionsThrowInsteadOfAborting) {
    ensureOdeForThisThread();
    EXPECT_THROW(dDebug(1, "forced by a test"), OdeError);
    EXPECT_THROW(dError(2, "forced by a test"), OdeError);
}
