// hexafly: the program. With --headless EXPERIMENT it runs a scripted experiment and writes
// its results; without it, it opens the workbench (not built yet: it says so and runs the
// headless reproduction instead).
#include <QApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <thread>
#include <vector>

#include "cli.h"
#include "console_progress.h"
#include "learn_figures.h"
#include "paper_report.h"
#include "experiments/cpg_experiment.h"
#include "experiments/landscape_experiment.h"
#include "experiments/learning_experiments.h"
#include "experiments/scenario.h"
#include "plots/figure_export.h"
#include "workbench/main_window.h"
#include "experiments/walking_experiments.h"
#include "io/output_dir.h"

#ifndef HEXAFLY_VERSION
#define HEXAFLY_VERSION "unknown"
#endif

namespace {

using namespace hexafly;

// learn, track and generalize: a frozen map without a --map first learns one with learn's
// defaults (same seed and robot), then runs with it.
int runLearning(LearnExperimentConfig cfg, OutputDir& out, bool show) {
    if (cfg.frozen && !cfg.mapFile) {
        LearnExperimentConfig lc;
        lc.sim = cfg.sim;
        lc.sim.controller.phases = gaitPhases(Gait::G1);
        lc.seed = cfg.seed;
        lc.map = cfg.map;
        lc.avoidance = cfg.avoidance;
        ConsoleProgress lp(cfg.experiment + ": learning a map first", lc.durationS, show);
        const auto learned = runLearnExperiment(lc, out, [&](double f, double t) { lp.update(f, t); });
        lp.finish();
        writeLearnFigures(learned, lc, out.path().string());
        cfg.mapFile = learned.mapFile;
    }
    ConsoleProgress progress(cfg.experiment, cfg.durationS, show);
    const auto r = runLearnExperiment(cfg, out, [&](double f, double t) { progress.update(f, t); });
    progress.finish();
    if (r.blewUp) {
        std::cerr << "hexafly: " << r.message << "\n  results up to that step: " << r.summaryFile << "\n";
        return 3;
    }
    std::printf("hexafly: %s done: %d iterations, final speed %.3f BL/s, mean |error| over the last 20 %.3f BL/s, "
                "%d avoidance events, %d falls\n",
                cfg.experiment.c_str(), r.iterations, r.finalSpeedBlS, r.meanAbsErrorLast20, r.avoidanceEvents, r.falls);
    if (r.segments.size() > 1)
        for (const auto& s : r.segments)
            std::printf("  segment %.2f BL/s: mean speed over its last third %.3f BL/s, time to band %s\n", s.targetBlS,
                        s.meanSpeedLastThirdBlS, s.timeToBandS ? (std::to_string(*s.timeToBandS) + " s").c_str() : "never");
    for (const std::string& f : writeLearnFigures(r, cfg, out.path().string()))
        std::cout << "  figure:  " << out.file(std::filesystem::path(f).filename().string()).string() << "\n";
    std::cout << "  summary: " << r.summaryFile << "\n  map:     " << r.mapFile << "\n";
    return 0;
}

int runScenario(const std::string& file, OutputDir& out, bool show) {
    const Scenario s = loadScenario(file);
    std::cout << "hexafly: scenario '" << s.name << "' (" << s.experiment << ") from " << file << "\n";
    if (s.experiment == "learn" || s.experiment == "track" || s.experiment == "generalize")
        return runLearning(learnConfigOf(s), out, show);
    if (s.experiment == "gaits") {
        GaitsExperimentConfig cfg;
        cfg.sim = s.sim;
        cfg.seed = s.seed;
        cfg.cycles = s.cycles;
        const auto r = runGaitsExperiment(cfg, out);
        for (int g = 0; g < 3; ++g)
            std::printf("  %s: %.3f BL/s\n", gaitName(static_cast<Gait>(g)), r.gaits[g].speedBlS);
        std::cout << "  summary: " << r.summaryFile << "\n";
        return 0;
    }
    WalkExperimentConfig cfg;
    cfg.sim = s.sim;
    cfg.seed = s.seed;
    cfg.gait = s.gait;
    cfg.durationS = s.durationS;
    ConsoleProgress progress("walk", cfg.durationS, show);
    const auto r = runWalkExperiment(cfg, out, [&](double f, double t) { progress.update(f, t); });
    progress.finish();
    std::printf("hexafly: walk done: %.3f BL/s, %.1f BL\n", r.speedBlS, r.distanceBl);
    return r.blewUp ? 3 : 0;
}

int runExperiment(const cli::Invocation& inv, OutputDir& out) {
    const bool show = !inv.quiet;
    if (inv.experiment == "cpg") {
        const CpgExperimentConfig cfg = cli::cpgConfig(inv);
        ConsoleProgress progress("cpg", cfg.durationS, show);
        const auto r = runCpgExperiment(cfg, out, [&](double f, double t) { progress.update(f, t); });
        progress.finish();
        std::cout << "hexafly: cpg experiment done\n  summary: " << r.summaryFile << "\n  series:  " << r.csvFile << "\n";
        if (r.lagsMeasured)
            std::printf("  worst lag error vs imposed phases: %.3f deg\n", r.maxLagErrorDeg);
        return 0;
    }
    if (inv.experiment == "gaits") {
        const GaitsExperimentConfig cfg = cli::gaitsConfig(inv);
        const double total = 3 * (cfg.cycles + 1) * cfg.sim.controller.stepPeriodS;
        ConsoleProgress progress("gaits", total, show);
        const auto r = runGaitsExperiment(cfg, out, [&](double f, double t) { progress.update(f, t); });
        progress.finish();
        std::cout << "hexafly: gaits experiment done\n";
        for (int g = 0; g < 3; ++g)
            std::printf("  %s: %.3f BL/s, stance agreement %.3f, %s\n", gaitName(static_cast<Gait>(g)),
                        r.gaits[g].speedBlS, r.gaits[g].stanceAgreement, r.gaits[g].upright ? "upright" : "FELL");
        std::cout << "  summary: " << r.summaryFile << "\n";
        return 0;
    }
    if (inv.experiment == "landscape") {
        const LandscapeConfig cfg = cli::landscapeConfig(inv);
        const double points = std::pow(360.0 / cfg.stepDeg, 2);
        ConsoleProgress progress("landscape", points, show, "points");
        const auto r = runLandscapeExperiment(cfg, out, [&](double f, double) { progress.update(f, f * points); });
        progress.finish();
        const auto png = out.file("landscape.png");
        writeLandscapeFigure(r, cfg.stepDeg, "Speed over the phase space (Fig. 5.10); grey: the robot fell", png.string());
        std::printf("hexafly: landscape done: %d points in %.1f s on %d threads\n", int(r.points.size()), r.wallS,
                    cfg.threads);
        std::cout << "  figure:  " << png.string() << "\n  summary: " << r.summaryFile << "\n";
        return 0;
    }
    if (inv.experiment == "learn" || inv.experiment == "track" || inv.experiment == "generalize")
        return runLearning(cli::learnConfig(inv), out, show);
    if (inv.experiment == "paper")
        return runPaperReport(out, inv.seed, show, inv.threads.value_or(int(std::max(1u, std::thread::hardware_concurrency()))));
    if (inv.experiment == "scenario")
        return runScenario(*inv.scenarioFile, out, show);
    const WalkExperimentConfig cfg = cli::walkConfig(inv);
    ConsoleProgress progress("walk", cfg.durationS, show);
    const auto r = runWalkExperiment(cfg, out, [&](double f, double t) { progress.update(f, t); });
    progress.finish();
    if (r.blewUp) {
        std::cerr << "hexafly: " << r.message << "\n  results up to that step: " << r.summaryFile << "\n";
        return 3;
    }
    std::printf("hexafly: walk done: %.3f BL/s, %.1f BL, %s\n", r.speedBlS, r.distanceBl,
                r.upright ? "upright throughout" : "FELL at some point");
    std::cout << "  summary: " << r.summaryFile << "\n";
    return 0;
}

bool openGlAvailable() {
    QOpenGLContext ctx;
    if (!ctx.create())
        return false;
    QOffscreenSurface surface;
    surface.create();
    return ctx.makeCurrent(&surface);
}

int runGui(QApplication& app) {
    const bool gl = openGlAvailable();
    if (!gl)
        std::cerr << "hexafly: no OpenGL context: the workbench opens without its 3D view\n";
    MainWindow w(LearnExperimentConfig::learningSimulationConfig(), 1, gl);
    w.resize(1280, 800);
    w.show();
    return app.exec();
}

int runHeadless(const cli::Invocation& inv) {
    OutputDir out;
    try {
        const std::string label = inv.scenarioFile ? std::filesystem::path(*inv.scenarioFile).stem().string() : inv.experiment;
        out.prepare(inv.outDir ? std::filesystem::path(*inv.outDir) : OutputDir::defaultFor(label));
    } catch (const std::exception& e) {
        std::cerr << "hexafly: " << e.what() << "\n";
        return 2;
    }
    try {
        const int status = runExperiment(inv, out);
        std::cout << "results are in " << out.path().string() << "\n";
        return status;
    } catch (const cli::UsageError& e) {
        out.abandon();
        std::cerr << "hexafly: " << e.what() << "\n(see hexafly --help)\n";
        return 2;
    } catch (const ScenarioError& e) {
        out.abandon();
        std::cerr << "hexafly: bad scenario file: " << e.what() << "\n";
        return 2;
    } catch (const RobotFileError& e) {
        out.abandon();
        std::cerr << "hexafly: bad robot file: " << e.what() << "\n";
        return 2;
    } catch (const std::invalid_argument& e) {
        out.abandon();
        std::cerr << "hexafly: " << e.what() << "\n";
        return 2;
    } catch (const SimulationBlowUp& e) {
        out.abandon();
        std::cerr << "hexafly: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        out.abandon();
        std::cerr << "hexafly: run failed: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace

int main(int argc, char** argv) {
    // Headless runs draw their figures with Qwt offscreen: no display needed.
    const bool headless = std::find(argv + 1, argv + argc, std::string("--headless")) != argv + argc ||
                          (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"));
    if (headless && !std::getenv("QT_QPA_PLATFORM"))
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    if (!std::getenv("XDG_RUNTIME_DIR")) {  // Qt wants one; a private folder of our own
        const std::string dir = "/tmp/hexafly-runtime-" + std::to_string(::getuid());
        ::mkdir(dir.c_str(), 0700);
        setenv("XDG_RUNTIME_DIR", dir.c_str(), 1);
    }
    // OSG is a fixed-function GL2 build: a compatibility context, set before any widget exists.
    QSurfaceFormat fmt;
    fmt.setDepthBufferSize(24);
    fmt.setStencilBufferSize(8);
    fmt.setProfile(QSurfaceFormat::CompatibilityProfile);
    QSurfaceFormat::setDefaultFormat(fmt);
    QApplication app(argc, argv);
    cli::Invocation inv;
    try {
        inv = cli::parse(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const cli::UsageError& e) {
        std::cerr << "hexafly: " << e.what() << "\n(see hexafly --help)\n";
        return 2;
    }
    switch (inv.mode) {
    case cli::Mode::Help: std::cout << cli::helpText(); return 0;
    case cli::Mode::Version: std::cout << "hexafly " << HEXAFLY_VERSION << "\n"; return 0;
    case cli::Mode::Headless: return runHeadless(inv);
    case cli::Mode::Gui:
        if (headless) {
            std::cerr << "hexafly: no display: running the headless reproduction (hexafly --headless paper)\n";
            inv.mode = cli::Mode::Headless;
            inv.experiment = "paper";
            return runHeadless(inv);
        }
        return runGui(app);
    }
    return 0;
}
