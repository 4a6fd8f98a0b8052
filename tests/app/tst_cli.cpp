// Tests for app/cli.cpp and the hexafly program's headless cpg run: options, error paths
// (clear message, non-zero exit, nothing left behind) and the files a run writes.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "cli.h"
#include "experiments/cpg_experiment.h"
#include "experiments/learning_experiments.h"
#include "cnn/rotation.h"

using namespace hexafly;
namespace fs = std::filesystem;

namespace {
struct RunResult {
    int status = -1;
    std::string output;
};

RunResult runHexafly(const std::string& args) {
    RunResult r;
    const std::string cmd = std::string(HEXAFLY_EXE) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    char buf[4096];
    while (p && fgets(buf, sizeof buf, p))
        r.output += buf;
    const int st = p ? pclose(p) : -1;
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

fs::path scratch(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("hexafly-cli-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}
}  // namespace

TEST(CliParse, GaitAndPhases) {
    auto inv = cli::parse({"--headless", "cpg", "--gait", "G3"});
    EXPECT_EQ(inv.mode, cli::Mode::Headless);
    auto cfg = cli::cpgConfig(inv);
    EXPECT_DOUBLE_EQ(cfg.controller.phases.phi2, 180);
    EXPECT_DOUBLE_EQ(cfg.controller.phases.phi3, 0);
    inv = cli::parse({"--headless", "cpg", "--phases", "200,100", "--duration", "12.5", "--seed", "9"});
    cfg = cli::cpgConfig(inv);
    EXPECT_DOUBLE_EQ(cfg.controller.phases.phi2, 200);
    EXPECT_DOUBLE_EQ(cfg.controller.phases.phi3, 100);
    EXPECT_DOUBLE_EQ(cfg.durationS, 12.5);
    EXPECT_EQ(cfg.seed, 9u);
    EXPECT_FALSE(cfg.gait);
}

TEST(CliParse, LearningGateAndPhaseBox) {
    const LearnExperimentConfig d = cli::learnConfig(cli::parse({"--headless", "learn"}));
    EXPECT_TRUE(d.map.strictImprovement) << "the strict gate is the default";
    EXPECT_TRUE(d.phaseBox.enabled) << "the phase box is on by default";
    const LearnExperimentConfig p =
        cli::learnConfig(cli::parse({"--headless", "learn", "--gate", "paper", "--phase-box", "off"}));
    EXPECT_FALSE(p.map.strictImprovement);
    EXPECT_FALSE(p.phaseBox.enabled);
    const LearnExperimentConfig b = cli::learnConfig(cli::parse({"--headless", "track", "--phase-box", "330:390,100:200"}));
    EXPECT_TRUE(b.phaseBox.enabled);
    EXPECT_DOUBLE_EQ(b.phaseBox.phi2.lo, 330);
    EXPECT_DOUBLE_EQ(b.phaseBox.phi2.hi, 390);
    EXPECT_DOUBLE_EQ(b.phaseBox.phi3.hi, 200);
}

TEST(CliParse, BadValuesNameTheProblem) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--headless", "cpg", "--gait", "G4"}, "unknown gait 'G4'"},
        {{"--headless", "cpg", "--phases", "200"}, "two angles"},
        {{"--headless", "cpg", "--phases", "200,abc"}, "not a finite number"},
        {{"--headless", "cpg", "--phases", "200,360"}, "[0, 360)"},
        {{"--headless", "cpg", "--phases", "-5,100"}, "[0, 360)"},
        {{"--headless", "cpg", "--phases", "1,2,3"}, "two angles"},
        {{"--headless", "cpg", "--duration", "-3"}, "must be > 0"},
        {{"--headless", "cpg", "--duration", "nan"}, "not a finite number"},
        {{"--headless", "cpg", "--seed", "-1"}, "non-negative integer"},
        {{"--headless", "cpg", "--k", "0"}, "must be > 0"},
        {{"--headless", "cpg", "--frobnicate"}, "unknown option '--frobnicate'"},
        {{"--headless", "walkies"}, "unknown experiment 'walkies'"},
        {{"--headless", "cpg", "--cycles", "3"}, "does not apply to experiment 'cpg'"},
        {{"--headless", "gaits", "--phases", "10,20"}, "does not apply to experiment 'gaits'"},
        {{"--headless", "walk", "--dt", "0.04"}, "at most 0.02 s"},
        {{"--headless", "gaits", "--cycles", "0"}, "[1, 100000]"},
        {{"--headless", "learn", "--target", "0"}, "must be > 0"},
        {{"--headless", "track", "--profile", "0.7,x"}, "not a finite number"},
        {{"--headless", "landscape", "--step", "7"}, "must divide 360"},
        {{"--headless", "landscape", "--threads", "0"}, "[1, 64]"},
        {{"--headless", "learn", "--profile", "0.5"}, "does not apply to experiment 'learn'"},
        {{"--headless", "cpg", "--duration"}, "needs a value"},
        {{"--gait", "G1"}, "need --headless"},
        {{"--headless", "learn", "--gate", "loose"}, "strict or paper"},
        {{"--headless", "learn", "--phase-box", "200:100,0:90"}, "phi2 range"},
        {{"--headless", "learn", "--phase-box", "10:20"}, "PHI2LO:PHI2HI,PHI3LO:PHI3HI"},
        {{"--headless", "learn", "--phase-box", "10-20,30:40"}, "is not LO:HI"},
        {{"--headless", "walk", "--phase-box", "off"}, "does not apply to experiment 'walk'"},
    };
    for (const auto& [args, needle] : cases) {
        try {
            cli::parse(args);
            ADD_FAILURE() << "accepted: " << args.back();
        } catch (const cli::UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }
}

TEST(CliRun, HelpDocumentsEveryOption) {
    const auto r = runHexafly("--help");
    EXPECT_EQ(r.status, 0);
    for (const char* opt : {"--headless", "--gait", "--phases", "--duration", "--seed", "--out", "--k", "--period",
                            "--dt", "--sample", "--phase-sign", "--output", "--quiet", "--cycles", "--robot",
                            "--arena", "gaits", "walk", "cpg"})
        EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
}

TEST(CliRun, ErrorsExitNonZeroAndLeaveNothing) {
    const fs::path out = scratch("err");
    for (const std::string args : {"--gait G9", "--phases 400,10", "--phases x", "--duration -1", "--bogus"}) {
        const auto r = runHexafly("--headless cpg " + args + " --out " + out.string());
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_NE(r.output.find("hexafly: "), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(out)) << args;
    }
    // Unwritable output folders: under a regular file, and in /proc.
    fs::create_directories(out);
    std::ofstream(out / "file") << "x";
    auto r = runHexafly("--headless cpg --duration 1 --out " + (out / "file" / "sub").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("cannot create output folder"), std::string::npos) << r.output;
    r = runHexafly("--headless cpg --duration 1 --out /proc/hexafly-nope");
    EXPECT_EQ(r.status, 2);
    EXPECT_FALSE(fs::exists("/proc/hexafly-nope"));
    // An invalid combination found only when the run starts (sample < dt) also leaves nothing.
    r = runHexafly("--headless cpg --dt 0.01 --sample 0.001 --out " + (out / "run").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_FALSE(fs::exists(out / "run"));
    fs::remove_all(out);
}

TEST(CliRun, CpgRunWritesSummaryAndSeries) {
    const fs::path out = scratch("ok");
    const auto r = runHexafly("--headless cpg --phases 200,100 --duration 20 --seed 3 --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(out.string()), std::string::npos) << "prints where the results are";
    std::ifstream sin(out / "summary.json");
    const auto j = nlohmann::json::parse(sin);
    for (const char* key : {"experiment", "seed", "sim_time_s", "wall_time_s", "real_time_factor", "cell_period_model",
                            "step_period_s", "lambda1", "sup_lambda_max", "k_min", "k", "lags_deg"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["experiment"], "cpg");
    EXPECT_EQ(j["seed"], 3);
    EXPECT_GT(j["k"].get<double>(), j["k_min"].get<double>());
    const double expected[6] = {0, 180, 200, 20, 100, 280};
    const char* legs[6] = {"L1", "R1", "L2", "R2", "L3", "R3"};
    for (int i = 0; i < 6; ++i) {
        const double lag = j["lags_deg"][legs[i]].get<double>();
        EXPECT_GE(lag, 0.0);
        EXPECT_LT(lag, 360.0);
        EXPECT_LT(std::fabs(wrapDeg180(lag - expected[i])), 1.5) << legs[i];
    }
    std::ifstream cin(out / "cpg.csv");
    std::string header;
    std::getline(cin, header);
    EXPECT_EQ(header.rfind("t,B1.x1,B1.x2,B2.x1", 0), 0u) << header;
    for (const char* col : {"R3.x2", "L1.coxa", "L1.femur", "L1.tibia", "R3.tibia"})
        EXPECT_NE(header.find(col), std::string::npos) << col;
    std::size_t rows = 0;
    for (std::string line; std::getline(cin, line);)
        ++rows;
    EXPECT_EQ(rows, 2001u);  // t = 0 and every 10 ms for 20 s
    // No temporary files left beside the results.
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
    fs::remove_all(out);
}

TEST(CliRun, GaitPresetsReadAsTable51) {
    const fs::path out = scratch("g1");
    const auto r = runHexafly("--headless cpg --gait G1 --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream sin(out / "summary.json");
    const auto j = nlohmann::json::parse(sin);
    const double expected[6] = {0, 180, 270, 90, 180, 0};
    const char* legs[6] = {"L1", "R1", "L2", "R2", "L3", "R3"};
    for (int i = 0; i < 6; ++i)
        EXPECT_LT(std::fabs(wrapDeg180(j["lags_deg"][legs[i]].get<double>() - expected[i])), 0.05) << legs[i];
    EXPECT_EQ(j["gait"], "G1");
    fs::remove_all(out);
}

TEST(CliRun, LearnWritesSummaryMapAndFigures) {
    const fs::path out = scratch("learn");
    const auto r = runHexafly("--headless learn --duration 20 --seed 2 --arena 200 --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream sin(out / "summary.json");
    const auto j = nlohmann::json::parse(sin);
    for (const char* key : {"target_bl_s", "iterations", "final_speed_bl_s", "mean_abs_error_last_20",
                            "avoidance_events", "map_file"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["iterations"], 4);  // 20 s: windows end at 4.51, 9.01, 13.51, 18.01 s
    for (const char* f : {"learn.csv", "learn_trajectory.csv", "learn_map.json", "learn_speed.png",
                          "learn_weights_in.png", "learn_phases.png", "learn_stepping.png"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    // The saved map can be tracked with.
    const fs::path out2 = scratch("track");
    const auto t = runHexafly("--headless track --duration 30 --profile 0.7,0.6 --quiet --map " +
                              (out / "learn_map.json").string() + " --out " + out2.string());
    ASSERT_EQ(t.status, 0) << t.output;
    std::ifstream tin(out2 / "summary.json");
    const auto tj = nlohmann::json::parse(tin);
    ASSERT_EQ(tj["segments"].size(), 2u);
    EXPECT_EQ(tj["learning"], "frozen");
    fs::remove_all(out);
    fs::remove_all(out2);
}

TEST(CliRun, BadMapFileIsNamedAndLeavesNothing) {
    const fs::path out = scratch("badmap");
    const fs::path map = fs::temp_directory_path() / "hexafly-cli-broken-map.json";
    std::ofstream(map) << "{\"format\": \"hexafly-motor-map\", \"version\": 99}";
    const auto r = runHexafly("--headless track --duration 10 --quiet --map " + map.string() + " --out " + out.string());
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.output.find(map.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("version 99"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
    fs::remove(map);
}

TEST(CliRun, LandscapeDoesNotDependOnTheThreadCount) {
    const fs::path a = scratch("land1"), b = scratch("land2");
    ASSERT_EQ(runHexafly("--headless landscape --step 90 --threads 1 --quiet --out " + a.string()).status, 0);
    ASSERT_EQ(runHexafly("--headless landscape --step 90 --threads 2 --quiet --out " + b.string()).status, 0);
    auto read = [](const fs::path& p) {
        std::ifstream in(p);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    const std::string ca = read(a / "landscape.csv");
    EXPECT_EQ(std::count(ca.begin(), ca.end(), '\n'), 17);  // header + 4 x 4 points
    EXPECT_EQ(ca, read(b / "landscape.csv"));
    EXPECT_TRUE(fs::exists(a / "landscape.png"));
    fs::remove_all(a);
    fs::remove_all(b);
}

TEST(CliRun, BadRobotFileIsNamed) {
    const fs::path out = scratch("robot");
    const auto r = runHexafly("--headless walk --duration 1 --quiet --robot /nonexistent/fly.urdf --out " + out.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("/nonexistent/fly.urdf"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}
