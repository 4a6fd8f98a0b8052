// GUI frame-rate and responsiveness measurement (run under xvfb-run at 1280x800):
//   xvfb-run -a -s "-screen 0 1280x800x24" build/bench/hexafly_bench_gui
// 1. 10 s at 1x real time with every dock visible: the 3D view's frame intervals (median,
//    p95 -> fps) and the GUI refresh durations.
// 2. 5 s at as-fast-as-possible: how late a zero-delay timer event runs (input latency proxy);
//    then the same at 1x while a study started from the window runs on both cores.
// 3. File ▸ Export plots' 33 files: how long each holds the interface thread (painting the
//    plot) against the encoding and writing the BackgroundWriter does for it.
// 4. (also alone: hexafly_bench_gui lines) one plot of the longest buffer, repainted with
//    Qwt's curve and with the decimating one.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <string>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QTemporaryDir>
#include <QTimer>

#include "bench/gui_bench_util.h"
#include "lab/runners/learning_experiments.h"
#include "widgets/plots/decimating_curve.h"
#include "widgets/scene/gl_format.h"
#include "widgets/workbench/exports.h"
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/plot_docks.h"
#include "widgets/workbench/study_runner.h"

using namespace hexafly;

using bench::percentile;
using bench::waitMs;

namespace {
// A plot holding the workbench's longest buffer (600 s at 10 ms: 9 lines of 60 000 points,
// antialiased, 640 x 320): how long one repaint takes with Qwt's curve and with the
// decimating one (a few points per pixel column), 10 repaints each, alternating.
void lineCost() {
    std::vector<double> ms[2];
    QwtPlot plots[2];
    for (int kind = 0; kind < 2; ++kind) {
        plots[kind].resize(640, 320);
        for (int line = 0; line < 9; ++line) {
            QVector<double> x, y;
            for (int i = 0; i < 60000; ++i) {
                x.push_back(0.01 * i);
                y.push_back(std::sin(0.7 * x.back() + line) + 0.05 * std::sin(37.0 * x.back()));
            }
            QwtPlotCurve* c = kind == 0 ? new QwtPlotCurve : new DecimatingCurve;
            c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
            c->setPen(QPen(Qt::blue, 1.5));
            c->setSamples(x, y);
            c->attach(&plots[kind]);
        }
        // Drawn for real each time: no backing store to repaint from.
        qobject_cast<QwtPlotCanvas*>(plots[kind].canvas())->setPaintAttribute(QwtPlotCanvas::BackingStore, false);
        plots[kind].setAttribute(Qt::WA_DontShowOnScreen);
        plots[kind].show();
        plots[kind].replot();
    }
    waitMs(200);
    QImage img(plots[0].canvas()->size(), QImage::Format_RGB32);
    for (int k = 0; k < 20; ++k) {
        QElapsedTimer t;
        t.start();
        plots[k % 2].canvas()->render(&img);
        ms[k % 2].push_back(double(t.nsecsElapsed()) * 1e-6);
    }
    std::printf("one plot of 9 lines x 60 000 points (600 s at 10 ms), 640x320, repaint (10 each): Qwt's curve median "
                "%.1f ms, decimating median %.1f ms (%.0fx)\n",
                percentile(ms[0], 0.5), percentile(ms[1], 0.5), percentile(ms[0], 0.5) / percentile(ms[1], 0.5));
}
}  // namespace

namespace {
// How late a zero-delay timer event runs, posted every 100 ms for ms milliseconds.
std::vector<double> postedEventLatencyMs(int ms) {
    std::vector<double> latency;
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < ms) {
        QElapsedTimer posted;
        posted.start();
        bool ran = false;
        QTimer::singleShot(0, [&] {
            latency.push_back(double(posted.nsecsElapsed()) * 1e-6);
            ran = true;
        });
        while (!ran)
            QApplication::processEvents(QEventLoop::AllEvents, 5);
        waitMs(100);
    }
    return latency;
}

// Simulation ▸ Run study… under way (two learn runs on both cores) while the window runs at
// 1x: the posted-event latency the user feels.
void studyLatency(MainWindow& w) {
    w.worker().setRate(1.0);
    QTemporaryDir dir;
    StudyDefinition def;
    def.base = {};  // learn's 1500 s: the study outlasts the measurement
    def.seeds = {1, 2};
    StudyRunner runner(&w);
    int progress = 0;
    bool finished = false;
    runner.onProgress = [&](const StudyRunner::Status&) { ++progress; };
    runner.onFinished = [&](const std::string&, bool) { finished = true; };
    runner.start(def, dir.filePath("study").toStdString(), 2);
    waitMs(500);
    const std::vector<double> latency = postedEventLatencyMs(5000);
    std::printf("a study under way (2 learn runs, 2 threads) at 1x: event latency median %.1f ms, p95 %.1f ms, "
                "max %.1f ms; %d progress reports delivered%s\n",
                percentile(latency, 0.5), percentile(latency, 0.95), percentile(latency, 1.0), progress,
                finished ? ", finished" : "");
    runner.cancel();
}
}  // namespace

int main(int argc, char** argv) {
    useCompatibilityGlFormat();
    QApplication app(argc, argv);
    if (argc > 1 && std::string(argv[1]) == "lines") {  // the line-drawing cost only
        lineCost();
        return 0;
    }
    MainWindow w(learningSimulationConfig(), 1, true);
    w.resize(1280, 800);
    w.show();
    waitMs(2000);  // warm up: GL initialisation, first frames
    w.worker().setRate(1.0);
    // Two layouts: the default (right-hand plots tabbed: the 3D view and four plots drawn) and
    // "Tile every plot" (the 3D view and all eight plots drawn at once); tiled again with the
    // plain shapes instead of the fly's look (View ▸ Draw the robot as a fly), alternating.
    QAction* flyLook = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
        if (a->text() == "Draw the robot as a fly")
            flyLook = a;
    const std::pair<bool, bool> runs[] = {{false, true}, {true, true}, {true, false}, {true, true}, {true, false}};
    for (const auto& [tiled, fly] : runs) {
        w.arrangePlots(tiled);
        if (flyLook)
            flyLook->setChecked(fly);
        waitMs(1000);
        const std::size_t f0 = w.frameTimesMs().size(), r0 = w.refreshDurationsMs().size();
        waitMs(10000);
        std::vector<double> intervals;
        const std::vector<double> frames = w.frameTimesMs();
        for (std::size_t k = f0 + 1; k < frames.size(); ++k)
            intervals.push_back(frames[k] - frames[k - 1]);
        const std::vector<double> allRefresh = w.refreshDurationsMs();  // a snapshot of the durations so far
        std::vector<double> refresh(allRefresh.begin() + long(r0), allRefresh.end());
        const double med = percentile(intervals, 0.5), p95 = percentile(intervals, 0.95);
        std::printf("1x real time, %s, %s, window %dx%d: %zu frames in 10 s; frame interval median %.1f ms (%.1f fps), "
                    "p95 %.1f ms; GUI refresh median %.1f ms, p95 %.1f ms; measured RTF %.2f\n",
                    tiled ? "every plot tiled" : "plots tabbed (default)", fly ? "fly" : "plain shapes", w.width(),
                    w.height(), intervals.size(), med, 1000.0 / med, p95, percentile(refresh, 0.5),
                    percentile(refresh, 0.95), w.worker().realTimeFactor());
    }

    // Re-arranging the docks (View ▸ Tabbed plots / Tile every plot) until every plot has
    // repainted: the whole time, and the longest single event-loop turn in it (the plots
    // repaint one per turn after the window's relayout).
    std::vector<double> relayout[2], longestTurn[2];
    for (int k = 0; k < 20; ++k) {
        const bool tiled = k % 2 == 0;
        QElapsedTimer t;
        t.start();
        w.arrangePlots(tiled);
        double longest = double(t.nsecsElapsed()) * 1e-6;
        do {
            QElapsedTimer turn;
            turn.start();
            QApplication::processEvents();
            longest = std::max(longest, double(turn.nsecsElapsed()) * 1e-6);
        } while (w.docks().repainting());
        relayout[tiled ? 1 : 0].push_back(double(t.nsecsElapsed()) * 1e-6);
        longestTurn[tiled ? 1 : 0].push_back(longest);
        waitMs(300);
    }
    std::printf("re-arranging the docks until every plot repainted (10 each): tabbed median %.0f ms, max %.0f ms, "
                "longest turn median %.0f ms, max %.0f ms; tiled median %.0f ms, max %.0f ms, longest turn median "
                "%.0f ms, max %.0f ms\n",
                percentile(relayout[0], 0.5), percentile(relayout[0], 1.0), percentile(longestTurn[0], 0.5),
                percentile(longestTurn[0], 1.0), percentile(relayout[1], 0.5), percentile(relayout[1], 1.0),
                percentile(longestTurn[1], 0.5), percentile(longestTurn[1], 1.0));

    w.worker().setRate(0.0);
    std::vector<double> latency = postedEventLatencyMs(5000);
    std::printf("as fast as possible: measured RTF %.1f; event latency median %.1f ms, p95 %.1f ms, max %.1f ms\n",
                w.worker().realTimeFactor(), percentile(latency, 0.5), percentile(latency, 0.95),
                percentile(latency, 1.0));
    studyLatency(w);

    w.worker().setPaused(true);
    std::vector<double> captureMs, encodeMs;
    for (const ExportJob& job : exportJobs(w.docks().plots(), w.samples(), "/tmp")) {
        QElapsedTimer t;
        t.start();
        const auto bytes = job.capture();  // the interface thread's part
        captureMs.push_back(double(t.nsecsElapsed()) * 1e-6);
        t.restart();
        const QByteArray data = bytes();  // the writer thread's part (before the disk write)
        encodeMs.push_back(double(t.nsecsElapsed()) * 1e-6);
        (void)data;
    }
    double captureTotal = 0, encodeTotal = 0;
    for (std::size_t k = 0; k < captureMs.size(); ++k) {
        captureTotal += captureMs[k];
        encodeTotal += encodeMs[k];
    }
    std::printf("export of %zu files: on the interface thread median %.1f ms, max %.1f ms per file (%.0f ms in all); "
                "encoding off it median %.1f ms, max %.1f ms (%.0f ms in all)\n",
                captureMs.size(), percentile(captureMs, 0.5), percentile(captureMs, 1.0), captureTotal,
                percentile(encodeMs, 0.5), percentile(encodeMs, 1.0), encodeTotal);
    lineCost();
    return 0;
}
