// Tests for widgets/workbench (offscreen, no OpenGL needed): single steps advance simulated
// time exactly, presets and sliders reach the controller at step boundaries, the plots get
// data and export, and the stepping diagram's bars are the recorded contacts.
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include "experiments/learning_experiments.h"
#include "experiments/walking_experiments.h"
#include "plots/figure_export.h"
#include "plots/motor_map_plot.h"
#include "plots/stepping_diagram_plot.h"
#include "plots/time_series_plot.h"
#include "workbench/main_window.h"

using namespace hexafly;

class TstWorkbench : public QObject {
    Q_OBJECT

    static bool waitFor(const std::function<bool()>& cond, int ms = 20000) {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < ms) {
            if (cond())
                return true;
            QTest::qWait(10);
        }
        return false;
    }

private Q_SLOTS:
    void stepAdvancesTimeExactly() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        SimSnapshot s;
        std::uint64_t seen = 0;
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen); }));
        const std::int64_t before = s.step;
        w.worker().stepOnce(7);
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.step >= before + 7; }));
        QCOMPARE(s.step, before + 7);
        QCOMPARE(s.time, double(s.step) * defaultSimulationConfig().world.dt);
        QTest::qWait(100);  // paused: nothing more happens
        QVERIFY(!w.worker().takeSnapshot(&s, &seen) || s.step == before + 7);
    }

    void presetsAndSlidersReachTheController() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        w.setGait(Gait::G3);
        w.worker().stepOnce(1);
        SimSnapshot s;
        std::uint64_t seen = 0;
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.phi2 == 180.0; }));
        QCOMPARE(s.phi3, 0.0);
        w.setPhasesFromUi(200, 100);
        w.worker().stepOnce(1);
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.phi2 == 200.0; }));
        QCOMPARE(s.phi3, 100.0);
    }

    void plotsGetDataAndTheDiagramMatchesTheContacts() {
        MainWindow w(defaultSimulationConfig(), 2, false);
        w.worker().setPaused(true);
        w.worker().stepOnce(600);  // 6 s
        QVERIFY(waitFor([&] {
            w.refresh();
            return !w.samples().empty() && w.samples().back().t >= 5.999;
        }));
        QVERIFY(w.speedPlot()->seriesCount() == 1);
        QVERIFY(w.cnnPlot()->seriesCount() == 6);
        QVERIFY(w.phasePlot()->seriesCount() == 5);
        // Bars of L1 = the runs of recorded contact over the diagram's window.
        const auto bars = w.steppingPlot()->stanceIntervals(0);
        QVERIFY(!bars.isEmpty());
        int runs = 0;
        bool prev = false;
        for (const SimSample& smp : w.samples()) {
            if (smp.contact[0] && !prev)
                ++runs;
            prev = smp.contact[0];
        }
        QCOMPARE(bars.size(), runs);  // the whole 6 s buffer is inside the 10 s window
        for (const QPointF& b : bars)
            QVERIFY(b.y() > b.x());
        QTemporaryDir dir;
        for (const char* f : {"stepping.png", "speed.svg", "cnn.pdf"}) {
            QwtPlot* plot = QString(f).startsWith("stepping") ? static_cast<QwtPlot*>(w.steppingPlot())
                            : QString(f).startsWith("speed")  ? static_cast<QwtPlot*>(w.speedPlot())
                                                              : static_cast<QwtPlot*>(w.cnnPlot());
            exportPlot(plot, dir.filePath(f));
            QVERIFY(QFileInfo(dir.filePath(f)).size() > 1000);
        }
        w.exportSamplesCsv(dir.filePath("samples.csv"));
        QFile csv(dir.filePath("samples.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), int(w.samples().size()) + 1);
        QVERIFY(lines[0].startsWith("t,x,y,phi2,phi3"));
    }

    void learningOnProducesIterationsAndMapPlots() {
        MainWindow w(LearnExperimentConfig::learningSimulationConfig(), 4, false);
        w.worker().setPaused(true);
        w.setLearning(1, 0.6);
        w.worker().stepOnce(1000);  // 10 s: windows close at 4.5 and 9.0 s after the first step
        QVERIFY(waitFor([&] {
            w.refresh();
            return w.learned().size() >= 2;
        }));
        QCOMPARE(int(w.learned().size()), 2);
        QCOMPARE(w.learned()[1].it.refBlS, 0.6);
        QVERIFY(w.learned()[1].winner >= 0);
        QCOMPARE(w.mapInputPlot()->seriesCount(), 9);
        QCOMPARE(w.latticePlot()->drawnNeurons(), 9);
        // A profile preset starts now: 0.71 BL/s for its first 150 s.
        w.setProfilePreset(1);
        w.worker().stepOnce(500);
        QVERIFY(waitFor([&] {
            w.refresh();
            return w.learned().size() >= 3;
        }));
        QCOMPARE(w.learned().back().it.refBlS, 0.71);
        w.setProfilePreset(0);
        const std::size_t before = w.learned().size();
        // Off again: no further iterations.
        w.setLearning(0, 0.6);
        w.worker().stepOnce(600);
        QTest::qWait(500);
        w.refresh();
        QCOMPARE(w.learned().size(), before);
    }

    void runningAtRealTimeTracksTheClock() {
        MainWindow w(defaultSimulationConfig(), 3, false);
        w.worker().setRate(1.0);
        w.worker().setPaused(false);
        SimSnapshot s0, s1;
        std::uint64_t seen = 0;
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s0, &seen); }));
        QElapsedTimer t;
        t.start();
        QTest::qWait(1500);
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s1, &seen); }));
        const double ratio = (s1.time - s0.time) / (double(t.elapsed()) / 1000.0);
        QVERIFY2(ratio > 0.5 && ratio < 1.5, qPrintable(QString("simulated/wall = %1").arg(ratio)));
    }
};

QTEST_MAIN(TstWorkbench)
#include "tst_workbench.moc"
