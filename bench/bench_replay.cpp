// Seeking in a long recording (issue 13 item 7; run under xvfb-run at 1280x800):
//   xvfb-run -a -s "-screen 0 1280x800x24" build/bench/hexafly_bench_replay [FOLDER|FILE.hxrec]
// Without an argument it first runs a 1500 s `learn` (seed 1, ~25 s) into a temporary
// folder. Then, with every plot visible (tiled), it seeks to 200 times drawn uniformly over
// the recording (seeded) and measures each seek until the 3D view and every plot are redrawn:
// the median, p95 and max in ms. Also the time to open the recording.
#include <algorithm>
#include <cstdio>
#include <random>

#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>

#include "bench/gui_bench_util.h"
#include "lab/runners/learning_experiments.h"
#include "widgets/scene/gl_format.h"
#include "widgets/scene/osg_view_widget.h"
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/timeline_bar.h"

using namespace hexafly;

using bench::percentile;
using bench::waitMs;

int main(int argc, char** argv) {
    useCompatibilityGlFormat();
    QApplication app(argc, argv);
    QTemporaryDir tmp;
    QString path = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QString();
    if (path.isEmpty()) {
        std::printf("running a 1500 s learn (seed 1) to record...\n");
        std::fflush(stdout);
        ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
        OutputDir out;
        out.prepare(tmp.path().toStdString());
        runLearnExperiment(spec, out, {}, false);
        path = tmp.path();
    }
    MainWindow w(learningSimulationConfig(), 1, true);
    w.resize(1280, 800);
    w.show();
    w.arrangePlots(true);
    waitMs(1500);
    QElapsedTimer clock;
    clock.start();
    w.openRecording(path);
    const double openMs = double(clock.nsecsElapsed()) * 1e-6;
    waitMs(500);
    const double end = w.timeline()->time();
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> at(0.0, end);
    std::vector<double> ms;
    const std::size_t frames0 = w.frameTimesMs().size();
    for (int k = 0; k < 200; ++k) {
        const double t = at(rng);
        clock.restart();
        w.timeline()->seekTime(t);  // the plots take their data and schedule a replot
        w.repaint();                // every widget paints now: the plots' canvases
        if (w.view())               // ... and the 3D view draws a frame, read back when finished
            w.view()->grabFrame();
        ms.push_back(double(clock.nsecsElapsed()) * 1e-6);
        QApplication::processEvents();
    }
    std::printf("recording %.0f s, %zu frames; open %.0f ms; 3D frames drawn during the 200 seeks: %zu\n", end,
                w.timeline()->frames(), openMs, w.frameTimesMs().size() - frames0);
    std::printf("seek + redraw of the 3D view and every plot (200 seeks): median %.1f ms, p95 %.1f ms, max %.1f ms\n",
                percentile(ms, 0.5), percentile(ms, 0.95), percentile(ms, 1.0));
    return 0;
}
