// hexafly: the program. With --headless it runs experiments, studies and merges (dispatch.h)
// and writes their results; without it, it opens the workbench (without a display: it says so
// and runs the headless report of the paper's experiments instead).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <QApplication>
#include <QIcon>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <sys/stat.h>

#include "app/cli.h"
#include "app/dispatch.h"
#include "core/io/resource_dir.h"
#include "lab/registry/experiment_spec.h"
#include "widgets/workbench/main_window.h"

#ifndef HEXAFLY_VERSION
#define HEXAFLY_VERSION "unknown"
#endif

namespace {

using namespace hexafly;

bool openGlAvailable() {
    QOpenGLContext ctx;
    if (!ctx.create())
        return false;
    QOffscreenSurface surface;
    surface.create();
    return ctx.makeCurrent(&surface);
}

int runGui(QApplication& app, const cli::Invocation& inv) {
    const bool gl = openGlAvailable();
    if (!gl)
        std::cerr << "hexafly: no OpenGL context: the workbench opens without its 3D view\n";
    app.setWindowIcon(QIcon(QString::fromStdString((resourceDir() / "hexafly.svg").string())));
    MainWindow w(learningSimulationConfig(), 1, gl);
    if (inv.openPath) {  // a recording, a result folder or a scenario: refused before the window opens
        const QString path = QString::fromStdString(*inv.openPath);
        try {
            if (path.endsWith(".json"))
                w.openScenarioFile(path);
            else
                w.openRecording(path, inv.atS.value_or(-1));
            for (const std::string& other : inv.comparePaths)
                w.compareWith(QString::fromStdString(other));
        } catch (const std::exception& e) {
            std::cerr << "hexafly: " << e.what() << "\n";
            return 2;
        }
    }
    w.resize(1280, 800);
    w.show();
    return app.exec();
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
    case cli::Mode::Models: std::cout << cli::modelsText(); return 0;
    case cli::Mode::Version: std::cout << "hexafly " << HEXAFLY_VERSION << "\n"; return 0;
    case cli::Mode::Headless: return runHeadless(inv);
    case cli::Mode::Gui:
        if (headless && inv.openPath) {
            std::cerr << "hexafly: no display to open " << *inv.openPath
                      << " in the workbench (needs X11 or Wayland; e.g. xvfb-run -a hexafly FILE)\n";
            return 2;
        }
        if (headless) {
            std::cerr << "hexafly: no display: running the headless report of the paper's experiments (hexafly "
                         "--headless paper)\n";
            inv.mode = cli::Mode::Headless;
            inv.command = cli::Command::Paper;
            inv.label = "paper";
            return runHeadless(inv);
        }
        return runGui(app, inv);
    }
    return 0;
}
