// Tests for app/cli.cpp and the hexafly program's headless cpg run: options, error paths
// (clear message, non-zero exit, nothing left behind) and the files a run writes.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "app/cli.h"
#include "core/cnn/rotation.h"
#include "core/learning/motor_map.h"
#include "lab/registry/registry.h"
#include "tests/app/hexafly_process.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
using hexafly::testing::readFile;
using hexafly::testing::runHexafly;
using hexafly::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {
// The length (deg) of the first step a track.csv records.
double firstStepDeg(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);  // iteration,t,speed_bl_s,v_ref,error,reward,drf,winner,dphi2,dphi3,...
    while (std::getline(in, line)) {
        std::vector<double> f;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');)
            f.push_back(std::stod(c));
        if (f.size() > 9 && std::hypot(f[8], f[9]) > 0)
            return std::hypot(f[8], f[9]);
    }
    return 0;
}
}  // namespace

TEST(CliParse, GaitAndPhases) {
    auto inv = cli::parse({"--headless", "cpg", "--gait", "G3"});
    EXPECT_EQ(inv.mode, cli::Mode::Headless);
    EXPECT_DOUBLE_EQ(inv.spec.sim.controller.phases.phi2, 180);
    EXPECT_DOUBLE_EQ(inv.spec.sim.controller.phases.phi3, 0);
    inv = cli::parse({"--headless", "cpg", "--phases", "200,100", "--duration", "12.5", "--seed", "9", "--gait", "G2"});
    EXPECT_DOUBLE_EQ(inv.spec.sim.controller.phases.phi2, 200) << "phases override a gait given anywhere";
    EXPECT_DOUBLE_EQ(inv.spec.sim.controller.phases.phi3, 100);
    EXPECT_DOUBLE_EQ(inv.spec.durationS, 12.5);
    EXPECT_EQ(inv.spec.seed, 9u);
    EXPECT_FALSE(inv.spec.gait);
}

TEST(CliParse, TheWorkbenchOpensARunAndComparesOthers) {
    auto inv = cli::parse({"results/learn-1"});
    EXPECT_EQ(inv.mode, cli::Mode::Gui);
    EXPECT_EQ(inv.openPath.value_or(""), "results/learn-1");
    EXPECT_FALSE(inv.atS);
    inv = cli::parse({"--at", "350.5", "run.hxrec"});
    EXPECT_EQ(inv.openPath.value_or(""), "run.hxrec");
    EXPECT_DOUBLE_EQ(inv.atS.value_or(-1), 350.5);
    inv = cli::parse({"a.hxrec", "results/learn-2", "--at", "3", "study-1"});
    EXPECT_EQ(inv.openPath.value_or(""), "a.hxrec");
    EXPECT_EQ(inv.comparePaths, (std::vector<std::string>{"results/learn-2", "study-1"}));
    EXPECT_DOUBLE_EQ(inv.atS.value_or(-1), 3.0);
    for (const std::vector<std::string>& bad : {std::vector<std::string>{"--at", "3"},
                                                {"s.json", "b.hxrec"},
                                                {"a.hxrec", "--at", "-1"},
                                                {"a.hxrec", "--at", "x"},
                                                {"a.hxrec", "--at"},
                                                {"a.hxrec", "--seed", "3"},
                                                {"--headless", "walk", "a.hxrec"},
                                                {"--headless", "walk", "--at", "3"}})
        EXPECT_THROW(cli::parse(bad), cli::UsageError) << bad.front() << " " << bad.back();
}

TEST(CliParse, BenchRunsAnExperimentAndSaysWhereTheTimeWent) {
    const auto inv = cli::parse({"--headless", "bench", "learn", "--duration", "30"});
    EXPECT_EQ(inv.command, cli::Command::Bench);
    EXPECT_EQ(inv.kind, ExperimentKind::Learn);
    EXPECT_EQ(inv.label, "bench-learn");
    EXPECT_DOUBLE_EQ(inv.spec.durationS, 30.0);
    EXPECT_THROW(cli::parse({"--headless", "bench"}), cli::UsageError);
    EXPECT_THROW(cli::parse({"--headless", "bench", "gaits"}), cli::UsageError);
    EXPECT_THROW(cli::parse({"--headless", "bench", "walk", "--threads", "2"}), cli::UsageError);
}

TEST(CliParse, LearningGateAndPhaseBox) {
    const ExperimentSpec d = cli::parse({"--headless", "learn"}).spec;
    EXPECT_FALSE(d.map.strictImprovement) << "the printed gate is the default";
    EXPECT_TRUE(cli::parse({"--headless", "learn", "--gate", "strict"}).spec.map.strictImprovement)
        << "the strict gate stays selectable";
    EXPECT_FALSE(d.phaseBox.enabled) << "no phase box by default: the whole torus";
    EXPECT_TRUE(d.map.errorScaledSteps) << "error-scaled steps by default";
    EXPECT_DOUBLE_EQ(d.map.toleranceBlS, 0.025);
    EXPECT_EQ(d.map.confirmWindows, 1) << "each trial judged by its own window, as the paper's";
    EXPECT_DOUBLE_EQ(d.map.stepLengthDeg, 40) << "full steps of Table 5.2's exploration bound";
    EXPECT_DOUBLE_EQ(cli::parse({"--headless", "learn", "--set", "learning.step_length_deg=0"}).spec.map.stepLengthDeg,
                     0)
        << "the output's own length stays selectable";
    EXPECT_FALSE(d.map.inputAlwaysLearns);
    EXPECT_DOUBLE_EQ(d.map.aThreshold, 0.2) << "the search amplitude decays to the paper's a_thr by default";
    EXPECT_DOUBLE_EQ(cli::parse({"--headless", "learn", "--set", "learning.search_floor=0.8"}).spec.map.aThreshold, 0.8)
        << "a search that never decays stays selectable";
    const ExperimentSpec p = cli::parse({"--headless", "learn", "--gate", "paper", "--phase-box", "off", "--steps",
                                         "paper", "--set", "learning.search_floor=0.2"})
                                 .spec;
    EXPECT_FALSE(p.map.strictImprovement);
    EXPECT_FALSE(p.phaseBox.enabled);
    EXPECT_FALSE(p.map.errorScaledSteps) << "the printed rule stays selectable";
    EXPECT_DOUBLE_EQ(p.map.aThreshold, MotorMapParams{}.aThreshold);
    const ExperimentSpec x = cli::parse({"--headless", "track", "--set", "learning.mode=frozen_search"}).spec;
    EXPECT_TRUE(x.frozen && x.frozenSearch);
    EXPECT_FALSE(cli::parse({"--headless", "track"}).spec.frozenSearch) << "frozen, greedy by default";
    const ExperimentSpec g = cli::parse({"--headless", "generalize", "--gait", "G3"}).spec;
    EXPECT_FALSE(g.phaseBox.enabled) << "a G3 start is kept as given";
    const ExperimentSpec b = cli::parse({"--headless", "track", "--phase-box", "330:390,100:200"}).spec;
    EXPECT_TRUE(b.phaseBox.enabled);
    EXPECT_DOUBLE_EQ(b.phaseBox.phi2.lo, 330);
    EXPECT_DOUBLE_EQ(b.phaseBox.phi2.hi, 390);
    EXPECT_DOUBLE_EQ(b.phaseBox.phi3.hi, 200);
}

TEST(CliParse, SetReachesAnyRegisteredParameterAndShortFormsAgree) {
    const ExperimentSpec a = cli::parse({"--headless", "learn", "--target", "0.46", "--period", "1.2"}).spec;
    const ExperimentSpec b = cli::parse({"--headless", "learn", "--set", "reference.speeds_bl_s=0.46", "--set",
                                         "controller.step_period_s=1.2"})
                                 .spec;
    EXPECT_EQ(settingsOf(a), settingsOf(b));
    EXPECT_DOUBLE_EQ(a.profile.speedsBlS.at(0), 0.46);
    const ExperimentSpec f =
        cli::parse({"--headless", "walk", "--set", "physics.friction=0.5", "--set", "physics.adhesion_nN=0"}).spec;
    EXPECT_DOUBLE_EQ(f.sim.world.contact.friction, 0.5);
    EXPECT_FALSE(f.sim.world.adhesion.enabled);
    // The ablation switches reach the model: servo compliance, feed-forward, swing gates (refit).
    const ExperimentSpec g = cli::parse({"--headless", "gaits", "--set", "physics.servo_damping=10000", "--set",
                                         "physics.servo_feed_forward=false", "--set", "controller.swing_gates=0,0,0.5",
                                         "--set", "physics.servo_compliant_joints=femur_tibia"})
                                 .spec;
    EXPECT_DOUBLE_EQ(g.sim.world.servo.damping, 10000);
    EXPECT_FALSE(g.sim.world.servo.feedForward);
    EXPECT_EQ(g.sim.world.servo.compliant, ServoParams::Compliant::FemurTibia);
    EXPECT_DOUBLE_EQ(g.sim.controller.primitives[0].swingGate, 0.0);
    EXPECT_DOUBLE_EQ(g.sim.controller.primitives[2].swingGate, 0.5);
    const ExperimentSpec d = cli::parse({"--headless", "gaits"}).spec;
    EXPECT_EQ(d.sim.world.servo.compliant, ServoParams::Compliant::All) << "the default softens every joint";
    const ExperimentSpec s = cli::parse({"--headless", "gaits", "--set", "controller.stride_mm=1.2"}).spec;
    EXPECT_LT(std::fabs(s.sim.controller.primitives[1].coxaYaw.c1),
              std::fabs(d.sim.controller.primitives[1].coxaYaw.c1))
        << "a shorter stride refits a smaller coxa sweep";
}

TEST(CliParse, StudiesTakeSeedsVariesAndShards) {
    const auto inv = cli::parse({"--headless", "study", "learn", "--seeds", "1-3,7", "--vary", "target=0.46,0.57",
                                 "--vary", "gate=strict,paper", "--shard", "2/3", "--duration", "30"});
    EXPECT_EQ(inv.command, cli::Command::Study);
    EXPECT_EQ(inv.kind, ExperimentKind::Learn);
    EXPECT_EQ(inv.seeds, (std::vector<std::uint64_t>{1, 2, 3, 7}));
    ASSERT_EQ(inv.vary.size(), 2u);
    EXPECT_EQ(inv.vary[0].param, "reference.speeds_bl_s");
    EXPECT_EQ(inv.vary[0].texts, (std::vector<std::string>{"0.46", "0.57"}));
    EXPECT_EQ(inv.vary[1].param, "learning.gate");
    EXPECT_EQ(inv.shard.index, 2);
    EXPECT_EQ(inv.shard.count, 3);
    EXPECT_DOUBLE_EQ(inv.spec.durationS, 30);
}

TEST(CliParse, ThePaperReportTakesSeedsForItsStudies) {
    const auto inv = cli::parse({"--headless", "paper", "--seeds", "3-5", "--seed", "2"});
    EXPECT_EQ(inv.command, cli::Command::Paper);
    EXPECT_EQ(inv.seeds, (std::vector<std::uint64_t>{3, 4, 5}));
    EXPECT_EQ(inv.spec.seed, 2u);
    EXPECT_TRUE(cli::parse({"--headless", "paper"}).seeds.empty()) << "the report's own default (seeds 1-5)";
    EXPECT_THROW(cli::parse({"--headless", "learn", "--seeds", "1-3"}), cli::UsageError) << "a single run";
}

// A model lies under a scenario's values, and the command line's lie over both: model <
// scenario < --set (a --model on the command line replaces the scenario's model, not its values).
TEST(CliParse, AModelLiesUnderTheScenarioAndTheCommandLine) {
    const ScratchDir dir("cli-model");
    auto inv = cli::parse({"--headless", "learn", "--model", "paper", "--set", "learning.gate=strict"});
    EXPECT_EQ(inv.spec.model, "paper");
    EXPECT_TRUE(inv.spec.map.strictImprovement);
    EXPECT_FALSE(inv.spec.map.errorScaledSteps) << "the paper's steps";
    const fs::path file = dir / "paper_learn.json";
    std::ofstream(file) << R"({"format": "hexafly-scenario", "version": 1, "experiment": "learn",
                               "model": "paper", "learning": {"gate": "strict"}})";
    inv = cli::parse({"--headless", file.string()});
    EXPECT_EQ(inv.spec.model, "paper");
    EXPECT_TRUE(inv.spec.map.strictImprovement) << "the scenario over its model";
    EXPECT_EQ(inv.spec.map.inputDim, 1);
    inv = cli::parse({"--headless", file.string(), "--set", "learning.gate=paper", "--model", "hexafly"});
    EXPECT_EQ(inv.spec.model, "hexafly");
    EXPECT_FALSE(inv.spec.map.strictImprovement) << "--set over the scenario";
    EXPECT_TRUE(inv.spec.map.errorScaledSteps) << "the command line's model in place of the scenario's";
    try {
        cli::parse({"--headless", "learn", "--model", "printed"});
        ADD_FAILURE() << "an unknown model was accepted";
    } catch (const cli::UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("--model"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("hexafly|paper|gait_line"), std::string::npos) << e.what();
    }
    EXPECT_EQ(cli::parse({"--headless", "models"}).mode, cli::Mode::Models);
    EXPECT_THROW(cli::parse({"--headless", "models", "--model", "paper"}), cli::UsageError);
    const auto study = cli::parse({"--headless", "study", "learn", "--seeds", "1-2", "--vary", "model=hexafly,paper"});
    ASSERT_EQ(study.vary.size(), 1u);
    EXPECT_EQ(study.vary[0].param, "model");
}

TEST(CliParse, ALadderTakesItsChangesInOrderAndIsAStudysOnlyFactor) {
    const auto inv = cli::parse({"--headless", "study", "track", "--seeds", "1-3", "--model", "paper", "--ladder",
                                 "learning.gate=strict", "steps=error", "--quiet"});
    ASSERT_EQ(inv.ladder.size(), 2u);
    EXPECT_EQ(inv.ladder[0].param, "learning.gate");
    EXPECT_EQ(inv.ladder[1].param, "learning.steps") << "short names too";
    EXPECT_EQ(inv.ladder[1].text, "steps=error");
    EXPECT_TRUE(inv.quiet);
    EXPECT_THROW(cli::parse({"--headless", "learn", "--ladder", "learning.gate=strict"}), cli::UsageError)
        << "a single run";
    EXPECT_THROW(cli::parse({"--headless", "study", "learn", "--seeds", "1-2", "--ladder", "learning.gate=strict",
                             "--vary", "seed=1"}),
                 cli::UsageError);
    EXPECT_THROW(cli::parse({"--headless", "study", "learn", "--seeds", "1-2", "--ladder", "learning.bogus=1"}),
                 cli::UsageError);
    EXPECT_THROW(cli::parse({"--headless", "study", "learn", "--seeds", "1-2", "--ladder", "learning.gate=never"}),
                 cli::UsageError);
    EXPECT_THROW(cli::parse({"--headless", "study", "learn", "--seeds", "1-2", "--ladder", "--quiet"}),
                 cli::UsageError);
}

TEST(CliParse, ThePaperReportTakesItsModelsSeedsLadderAndSetValues) {
    const auto inv = cli::parse({"--headless", "paper", "--model", "paper,gait_line", "--ladder", "--seeds", "3-4",
                                 "--set", "duration_s=30", "--seed", "9"});
    EXPECT_EQ(inv.command, cli::Command::Paper);
    EXPECT_EQ(inv.reportModels, std::vector<std::string>({"paper", "gait_line"}));
    EXPECT_TRUE(inv.reportLadder);
    EXPECT_EQ(inv.seeds, std::vector<std::uint64_t>({3, 4}));
    EXPECT_EQ(inv.spec.seed, 9u) << "the single runs' seed";
    ASSERT_EQ(inv.values.size(), 1u) << "the seed is not a --set value";
    EXPECT_EQ(inv.values.at("duration_s"), 30.0);
    EXPECT_FALSE(cli::parse({"--headless", "paper"}).reportLadder);
    EXPECT_TRUE(cli::parse({"--headless", "paper"}).reportModels.empty()) << "every model by default";
    for (const auto& bad : std::vector<std::vector<std::string>>{{"--headless", "paper", "--model", "paper,nope"},
                                                                 {"--headless", "paper", "--model", "hexafly,hexafly"},
                                                                 {"--headless", "paper", "--set", "model=paper"},
                                                                 {"--headless", "paper", "--phase-sign", "lead"},
                                                                 {"--headless", "paper", "--duration", "-1"},
                                                                 {"--headless", "paper", "--maps-from", "x"}})
        EXPECT_THROW(cli::parse(bad), cli::UsageError) << bad.back();
}

TEST(CliParse, BadValuesNameTheProblem) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--headless", "cpg", "--gait", "G4"}, "G1|G2|G3"},
        {{"--headless", "cpg", "--phases", "200"}, "2 values"},
        {{"--headless", "cpg", "--phases", "200,abc"}, "not a finite number"},
        {{"--headless", "cpg", "--phases", "200,360"}, "[0, 360)"},
        {{"--headless", "cpg", "--phases", "-5,100"}, "[0, 360)"},
        {{"--headless", "cpg", "--phases", "1,2,3"}, "2 values"},
        {{"--headless", "cpg", "--duration", "-3"}, "option --duration: must be in (0, "},
        {{"--headless", "cpg", "--duration", "nan"}, "not a finite number"},
        {{"--headless", "cpg", "--seed", "-1"}, "non-negative integer"},
        {{"--headless", "cpg", "--k", "0"}, "[0.1, 20]"},
        {{"--headless", "cpg", "--frobnicate"}, "unknown option '--frobnicate'"},
        {{"--headless", "walkies"}, "unknown experiment 'walkies'"},
        {{"--headless", "cpg", "--cycles", "3"}, "does not apply to experiment 'cpg'"},
        {{"--headless", "gaits", "--phases", "10,20"}, "does not apply to experiment 'gaits'"},
        {{"--headless", "walk", "--dt", "0.04"}, "(0, 0.02] s"},
        {{"--headless", "walk", "--dt", "0.01", "--sample", "0.001"}, ">= the time step"},
        {{"--headless", "gaits", "--cycles", "0"}, "[1, 100000]"},
        {{"--headless", "learn", "--target", "0"}, "[0.05, 2]"},
        {{"--headless", "learn", "--target", "0.5,0.6"}, "takes one speed"},
        {{"--headless", "track", "--profile", "0.7,x"}, "not a finite number"},
        {{"--headless", "landscape", "--step", "7"}, "must divide 360"},
        {{"--headless", "landscape", "--threads", "0"}, "[1, 64]"},
        {{"--headless", "walk", "--threads", "2"}, "does not apply to experiment 'walk'"},
        {{"--headless", "cpg", "--duration"}, "needs a value"},
        {{"--gait", "G1"}, "need --headless"},
        {{"--headless", "learn", "--gate", "loose"}, "paper|strict"},
        {{"--headless", "learn", "--phase-box", "200:100,0:90"}, "phi2 range"},
        {{"--headless", "learn", "--phase-box", "10:20"}, "PHI2LO:PHI2HI,PHI3LO:PHI3HI"},
        {{"--headless", "learn", "--phase-box", "10-20,30:40"}, "is not LO:HI"},
        {{"--headless", "walk", "--phase-box", "off"}, "does not apply to experiment 'walk'"},
        {{"--headless", "walk", "--set", "physics.frictoin=1"}, "unknown parameter 'physics.frictoin'"},
        {{"--headless", "walk", "--set", "controller.step_period_s=0.1"}, "[0.3, 10] s"},
        {{"--headless", "walk", "--seeds", "1-3"}, "does not apply to a single run"},
        {{"--headless", "study", "walk"}, "needs --seeds"},
        {{"--headless", "study", "walk", "--seeds", "3-1"}, "must go up"},
        {{"--headless", "study", "walk", "--seeds", "1-2", "--shard", "3/2"}, "[1, 2]"},
        {{"--headless", "study", "walk", "--seeds", "1-2", "--vary", "periodd=1,2"}, "unknown parameter 'periodd'"},
        {{"--headless", "study", "walk", "--seeds", "1-2", "--vary", "period=1.5,0.1"}, "[0.3, 10] s"},
        {{"--headless", "learn", "--map-input", "error", "--set", "learning.local_linear=true"},
         "learning.local_linear"},
        {{"--headless", "learn", "--map-input", "error,phases", "--set", "learning.local_linear=true", "--set",
          "learning.output_mean=true"},
         "learning.output_mean"},
        {{"--headless", "learn", "--set", "learning.eta_floor=0"}, "(0, 1]"},
        {{"--headless", "learn", "--steps", "error", "--set", "learning.output_slope=true"}, "learning.output_slope"},
        {{"--headless", "track", "--duration", "100", "--set", "reference.starts_s=0,50,120"}, "not before the end"},
        {{"--headless", "merge", "a"}, "needs shard folders and --out"},
        // Found by tests/fuzz: invalid UTF-8 (the JSON writer threw outside any handler) and a
        // seed list whose duplicate check took minutes.
        {{"--headless", "walk", "--set", "learning.mode=f\xe3rozen"}, "argument 4 is not valid UTF-8"},
        {{"--headless", "walk", "--out",
          "a\xc0\xaf"
          "b"},
         "argument 4 is not valid UTF-8"},
        {{"--headless", "study", "learn", "--seeds", "1-99999,0-99999"}, "at most 100000 seeds in all"},
        {{"--headless", "study", "learn", "--seeds", "1-99999,5"}, "seed 5 is given twice"},
        {{"--headless", "walk", "--set", "arena.obstacles=1e999"}, "is not valid JSON"},
        {{"--headless", "--resume", "/nonexistent-study"}, "is not a folder"},
        {{"--headless", "--resume", "/tmp", "--seed", "3"}, "does not apply to --resume"},
        {{"--headless", "--resume", "/tmp", "--out", "x"}, "it takes --threads and --quiet"},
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
    for (const char* opt : {"--headless", "--out", "--quiet", "--threads", "--seeds", "--vary", "--shard", "--set",
                            "--target", "study", "merge", "paper"})
        EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
    int listed = 0;
    for (const ExperimentParam& p : experimentParams()) {  // every registered parameter, with its range
        EXPECT_NE(r.output.find(" " + p.info.name + "\n"), std::string::npos) << p.info.name;
        if (!p.info.cli.empty()) {
            EXPECT_NE(r.output.find("--" + p.info.cli + " "), std::string::npos) << p.info.cli;
        }
        EXPECT_NE(r.output.find(p.info.rangeText()), std::string::npos) << p.info.name;
        ++listed;
    }
    EXPECT_GE(listed, 30);
    for (ExperimentKind k : allExperimentKinds())
        EXPECT_NE(r.output.find(std::string("  ") + experimentName(k) + " "), std::string::npos) << experimentName(k);
    EXPECT_NE(r.output.find("learning.gate = paper"), std::string::npos) << "the paper model's values";
    const auto m = runHexafly("--headless models");
    EXPECT_EQ(m.status, 0) << m.output;
    EXPECT_NE(m.output.find("paper: "), std::string::npos) << m.output;
    EXPECT_NE(m.output.find("Eq. 5.12"), std::string::npos) << "where each value comes from";
    EXPECT_NE(m.output.find("where the paper is silent"), std::string::npos);
    EXPECT_EQ(runHexafly("--headless learn --model printed --duration 1").status, 2);
}

TEST(CliRun, ErrorsExitNonZeroAndLeaveNothing) {
    const ScratchDir tmp("cli-err");
    const fs::path out = tmp / "out";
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
}

TEST(CliRun, CpgRunWritesSummaryAndSeries) {
    const ScratchDir tmp("cli-ok");
    const fs::path out = tmp / "out";
    const auto r = runHexafly("--headless cpg --phases 200,100 --duration 20 --seed 3 --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(out.string()), std::string::npos) << "prints where the results are";
    std::ifstream sin(out / "summary.json");
    const auto j = nlohmann::json::parse(sin);
    for (const char* key : {"experiment", "seed", "status", "timing", "settings", "cell_period_model", "step_period_s",
                            "lambda1", "sup_lambda_max", "k_min", "k", "lags_deg"})
        EXPECT_TRUE(j.contains(key)) << key;
    for (const char* key : {"sim_time_s", "wall_time_s", "real_time_factor"})
        EXPECT_TRUE(j["timing"].contains(key)) << key;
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
}

TEST(CliRun, GaitPresetsReadAsTable51) {
    const ScratchDir tmp("cli-g1");
    const fs::path out = tmp / "out";
    const auto r = runHexafly("--headless cpg --gait G1 --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream sin(out / "summary.json");
    const auto j = nlohmann::json::parse(sin);
    const double expected[6] = {0, 180, 270, 90, 180, 0};
    const char* legs[6] = {"L1", "R1", "L2", "R2", "L3", "R3"};
    for (int i = 0; i < 6; ++i)
        EXPECT_LT(std::fabs(wrapDeg180(j["lags_deg"][legs[i]].get<double>() - expected[i])), 0.05) << legs[i];
    EXPECT_EQ(j["settings"]["controller.gait"], "G1");
}

TEST(CliRun, LearnWritesSummaryMapAndFigures) {
    const ScratchDir tmp("cli-learn");
    const fs::path out = tmp / "learn";
    const auto r = runHexafly("--headless learn --duration 20 --seed 2 --arena 200 --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream sin(out / "summary.json");
    const auto j = nlohmann::json::parse(sin);
    EXPECT_EQ(j["settings"]["reference.speeds_bl_s"], nlohmann::json::array({0.57}));
    for (const char* key : {"iterations", "final_speed_bl_s", "mean_abs_error_last_20", "avoidance_events", "map_file"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["iterations"], 4);  // 20 s: windows end at 4.51, 9.01, 13.51, 18.01 s
    for (const char* f : {"learn.csv", "learn_trajectory.csv", "learn_map.json", "learn_speed.png",
                          "learn_weights_in.png", "learn_phases.png", "learn_stepping.png"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    // The saved map can be tracked with.
    const fs::path out2 = tmp / "track";
    const auto t = runHexafly("--headless track --duration 30 --profile 0.7,0.6 --quiet --map " +
                              (out / "learn_map.json").string() + " --out " + out2.string());
    ASSERT_EQ(t.status, 0) << t.output;
    std::ifstream tin(out2 / "summary.json");
    const auto tj = nlohmann::json::parse(tin);
    ASSERT_EQ(tj["segments"].size(), 2u);
    EXPECT_EQ(tj["settings"]["learning.mode"], "frozen");
    EXPECT_EQ(readFile(out2 / "track_map.json"), readFile(out / "learn_map.json")) << "a frozen test changes nothing";
    // Frozen, the map steps with the run's gain (full at 0.125 BL/s), not the 0.25 it learned with.
    const fs::path own = tmp / "track_own_gain";
    const auto o = runHexafly("--headless track --duration 30 --profile 0.7,0.6 --quiet --map " +
                              (out / "learn_map.json").string() + " --set learning.frozen_error_scale_bl_s=0 --out " +
                              own.string());
    ASSERT_EQ(o.status, 0) << o.output;
    EXPECT_DOUBLE_EQ(tj["settings"]["learning.frozen_error_scale_bl_s"].get<double>(), 0.125);
    EXPECT_EQ(readFile(own / "track_map.json"), readFile(out / "learn_map.json")) << "the gain is not the map's";
    EXPECT_NEAR(firstStepDeg(out2 / "track.csv"), 2 * firstStepDeg(own / "track.csv"), 1e-6)
        << "the same first error (0.62 BL/s of G1 against 0.7), twice the step";
    // A test that goes on learning (not the paper's): the same map, its weights move.
    const fs::path out3 = tmp / "track_on";
    const auto on =
        runHexafly("--headless track --duration 30 --profile 0.7,0.6 --quiet --set learning.mode=on --map " +
                   (out / "learn_map.json").string() + " --out " + out3.string());
    ASSERT_EQ(on.status, 0) << on.output;
    std::ifstream oin(out3 / "summary.json");
    const auto oj = nlohmann::json::parse(oin);
    EXPECT_EQ(oj["settings"]["learning.mode"], "on");
    ASSERT_EQ(oj["segments"].size(), 2u);
    const auto learned = nlohmann::json::parse(readFile(out3 / "track_map.json"));
    EXPECT_GT(learned["learning_steps"].get<int>(),
              nlohmann::json::parse(readFile(out / "learn_map.json"))["learning_steps"].get<int>());
    // Without a map it learns one first, as the frozen test does (its checks short).
    const fs::path out4 = tmp / "track_on_fresh";
    const auto fresh = runHexafly("--headless track --duration 10 --quiet --set learning.mode=on --set "
                                  "learning.prelearn_duration_s=10 --set learning.validation_segment_s=10 --out " +
                                  out4.string());
    ASSERT_EQ(fresh.status, 0) << fresh.output;
    EXPECT_TRUE(fs::exists(out4 / "learn_map.json"));
    EXPECT_TRUE(fs::exists(out4 / "track_map.json"));
}

TEST(CliRun, BadMapFileIsNamedAndLeavesNothing) {
    const ScratchDir tmp("cli-badmap");
    const fs::path out = tmp / "out";
    const fs::path map = tmp / "broken-map.json";
    std::ofstream(map) << "{\"format\": \"hexafly-motor-map\", \"version\": 99}";
    const auto r =
        runHexafly("--headless track --duration 10 --quiet --map " + map.string() + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << "a bad input file";
    EXPECT_NE(r.output.find(map.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("version 99"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
    // Truncated JSON, a string where a weight belongs, an absurd lattice: exit 2, file named.
    const std::string head = R"({"format": "hexafly-motor-map", "version": 1, "params": {"rows": )";
    for (
        const std::string& body :
        {std::string(R"({"format": "hexafly-motor-map", "vers)"),
         head +
             R"(1, "cols": 1, "input_dim": 1, "output_dim": 2}, "neurons": [{"w_in": ["x"], "w_out": [1, 2], "a": 0.5, "b": 0}]})",
         head + R"(2147483647, "cols": 2, "input_dim": 1, "output_dim": 2}, "neurons": []})"}) {
        std::ofstream(map) << body;
        const auto b =
            runHexafly("--headless track --duration 10 --quiet --map " + map.string() + " --out " + out.string());
        EXPECT_EQ(b.status, 2) << body << "\n" << b.output;
        EXPECT_NE(b.output.find(map.string()), std::string::npos) << b.output;
        EXPECT_FALSE(fs::exists(out));
    }
    // A study's map files are read before any run starts: one missing among several is a bad
    // input (exit 2, named, no study folder), not a study of failed runs.
    const fs::path good = tmp / "good-map.json";
    MotorMap(ExperimentSpec::defaultMapParams(), 1).save(good.string());
    fs::remove(map);  // missing
    const auto s = runHexafly("--headless study track --seeds 1-2 --duration 10 --quiet --vary map=" + good.string() +
                              "," + map.string() + " --out " + out.string());
    EXPECT_EQ(s.status, 2) << s.output;
    EXPECT_NE(s.output.find(map.string()), std::string::npos) << s.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(CliRun, LandscapeDoesNotDependOnTheThreadCount) {
    const ScratchDir tmp("cli-land");
    const fs::path a = tmp / "land1", b = tmp / "land2";
    ASSERT_EQ(runHexafly("--headless landscape --step 90 --threads 1 --quiet --out " + a.string()).status, 0);
    ASSERT_EQ(runHexafly("--headless landscape --step 90 --threads 2 --quiet --out " + b.string()).status, 0);
    const std::string ca = readFile(a / "landscape.csv");
    EXPECT_EQ(std::count(ca.begin(), ca.end(), '\n'), 17);  // header + 4 x 4 points
    EXPECT_EQ(ca, readFile(b / "landscape.csv"));
    EXPECT_TRUE(fs::exists(a / "landscape.png"));
}

TEST(CliRun, BadRobotFileIsNamed) {
    const ScratchDir tmp("cli-robot");
    const fs::path out = tmp / "out";
    const auto r =
        runHexafly("--headless walk --duration 1 --quiet --robot /nonexistent/fly.urdf --out " + out.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("/nonexistent/fly.urdf"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

namespace {
// summary.json without its timing block (wall times differ from run to run).
nlohmann::json summaryWithoutTiming(const fs::path& dir) {
    auto j = nlohmann::json::parse(readFile(dir / "summary.json"));
    j.erase("timing");
    return j;
}
}  // namespace

TEST(CliRun, ACommandLineAndItsScenarioGiveTheSameRun) {
    const ScratchDir d("cli-same");
    struct Case {
        std::string args, scenario;
    };
    const std::vector<Case> cases{
        {"walk --duration 3 --seed 4 --phases 240,120 --period 1.2 --set physics.friction=0.8",
         R"({"format": "hexafly-scenario", "version": 1, "experiment": "walk", "seed": 4, "duration_s": 3,
             "controller": {"phases_deg": [240, 120], "step_period_s": 1.2}, "physics": {"friction": 0.8}})"},
        {"learn --duration 12 --seed 2 --target 0.5 --gate paper --phase-box off --no-avoidance",
         R"({"format": "hexafly-scenario", "version": 1, "experiment": "learn", "seed": 2, "duration_s": 12,
             "reference": {"speeds_bl_s": [0.5]}, "learning": {"gate": "paper", "phase_box": false, "avoidance": false}})"},
    };
    int k = 0;
    for (const Case& c : cases) {
        const fs::path file = d / ("s" + std::to_string(k) + ".json");
        std::ofstream(file) << c.scenario;
        const fs::path a = d / ("cli" + std::to_string(k)), b = d / ("file" + std::to_string(k));
        ASSERT_EQ(runHexafly("--headless " + c.args + " --quiet --out " + a.string()).status, 0) << c.args;
        ASSERT_EQ(runHexafly("--headless " + file.string() + " --quiet --out " + b.string()).status, 0) << c.scenario;
        const std::string kind = c.args.substr(0, c.args.find(' '));
        EXPECT_EQ(cli::parse({"--headless", file.string()}).spec.seed, 4u - 2u * k);
        EXPECT_EQ(summaryWithoutTiming(a), summaryWithoutTiming(b)) << c.args;
        EXPECT_EQ(readFile(a / (kind + ".csv")), readFile(b / (kind + ".csv")));
        ++k;
    }
}

TEST(CliRun, StudyTableDoesNotDependOnThreadsAndMergedShardsEqualOneProcess) {
    const ScratchDir tmp("cli-study");
    const fs::path d = tmp / "study";
    const std::string study = "--headless study gaits --cycles 1 --seeds 1-3 --vary period=1.5,1.2 --quiet ";
    ASSERT_EQ(runHexafly(study + "--threads 1 --out " + (d / "one").string()).status, 0);
    ASSERT_EQ(runHexafly(study + "--threads 2 --out " + (d / "two").string()).status, 0);
    ASSERT_EQ(runHexafly(study + "--shard 2/2 --out " + (d / "s2").string()).status, 0);
    // Incomplete shard sets are refused with a clear message and exit status 2.
    auto r = runHexafly("--headless merge " + (d / "s2").string() + " --out " + (d / "m").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("shard 1/2 is missing"), std::string::npos) << r.output;
    ASSERT_EQ(runHexafly(study + "--shard 1/2 --out " + (d / "s1").string()).status, 0);
    r = runHexafly("--headless merge " + (d / "s1").string() + " " + (d / "s2").string() + " --out " +
                   (d / "m").string());
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string csv = readFile(d / "one" / "study.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);  // header + 2 conditions x 3 seeds
    EXPECT_EQ(csv.rfind("period,seed,status,G1.speed_bl_s", 0), 0u) << csv.substr(0, 80);
    EXPECT_EQ(csv, readFile(d / "two" / "study.csv"));
    EXPECT_EQ(csv, readFile(d / "m" / "study.csv"));
    EXPECT_EQ(summaryWithoutTiming(d / "one"), summaryWithoutTiming(d / "m"));
    const auto j = summaryWithoutTiming(d / "one");
    ASSERT_EQ(j["conditions"].size(), 2u);
    const auto& g1 = j["conditions"][0]["metrics"]["G1.speed_bl_s"];
    EXPECT_EQ(g1["n"], 3);
    EXPECT_LE(g1["ci95"][0].get<double>(), g1["mean"].get<double>());
    EXPECT_TRUE(fs::exists(d / "m" / "runs" / "period=1.2" / "seed-3" / "summary.json"));
    EXPECT_TRUE(fs::exists(d / "m" / "figures" / "box_G1.speed_bl_s.png"));
    // A shard of another study is refused.
    ASSERT_EQ(
        runHexafly("--headless study gaits --cycles 2 --seeds 1-3 --vary period=1.5,1.2 --quiet --shard 1/2 --out " +
                   (d / "x1").string())
            .status,
        0);
    r = runHexafly("--headless merge " + (d / "x1").string() + " " + (d / "s2").string() + " --out " +
                   (d / "m2").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("belongs to another study"), std::string::npos) << r.output;
}

TEST(CliRun, MergedLandscapeShardsEqualOneProcess) {
    const ScratchDir tmp("cli-lshard");
    const fs::path d = tmp / "lshard";
    const std::string base = "--headless landscape --step 90 --quiet --threads 1 ";
    ASSERT_EQ(runHexafly(base + "--out " + (d / "one").string()).status, 0);
    for (int i = 1; i <= 3; ++i)
        ASSERT_EQ(
            runHexafly(base + "--shard " + std::to_string(i) + "/3 --out " + (d / ("s" + std::to_string(i))).string())
                .status,
            0);
    const auto r = runHexafly("--headless merge " + (d / "s3").string() + " " + (d / "s1").string() + " " +
                              (d / "s2").string() + " --out " + (d / "m").string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(readFile(d / "one" / "landscape.csv"), readFile(d / "m" / "landscape.csv"));
    EXPECT_FALSE(fs::exists(d / "s1" / "landscape.png")) << "a shard holds part of the grid";
    EXPECT_TRUE(fs::exists(d / "m" / "landscape.png"));
    auto a = summaryWithoutTiming(d / "one"), b = summaryWithoutTiming(d / "m");
    EXPECT_EQ(a, b);
}
