// Recordings in the workbench (offscreen, no OpenGL needed): a recorded live run replays
// exactly the samples the live plots had, a seek lands on the right frame, a headless learn's
// folder opens at its last iteration, and what cannot be opened is refused by name.
#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cstring>

#include <cmath>

#include "lab/result_folder.h"
#include "lab/registry/experiment_spec.h"
#include "lab/runners/learning_experiments.h"
#include "lab/studies/study.h"
#include "widgets/plots/time_series_plot.h"
#include "widgets/workbench/compare_panel.h"
#include "widgets/plots/motor_map_plot.h"
#include "widgets/plots/stepping_diagram_plot.h"
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/plot_docks.h"
#include "widgets/workbench/video_recorder.h"
#include "widgets/workbench/background_reader.h"
#include "widgets/workbench/background_writer.h"
#include "widgets/workbench/timeline_bar.h"
#include "tests/widgets/widget_test_util.h"

using namespace hexafly;

namespace {
using testing::waitFor;

// Steps a paused window's simulation n times and drains its samples; false on a timeout.
bool stepAndDrain(MainWindow& w, int n, SimSnapshot* s) {
    std::uint64_t seen = 0;
    if (!waitFor([&] { return w.worker().takeSnapshot(s, &seen); }))
        return false;
    const std::int64_t target = s->step + n;
    w.worker().stepOnce(n);
    return waitFor([&] { return w.worker().takeSnapshot(s, &seen) && s->step >= target; }) && waitFor([&] {
               w.refresh();
               return !w.samples().empty() && w.samples().back().t >= s->time - 1e-9;
           });
}

bool asFloat(double replayed, double live) {
    return (std::isnan(replayed) && std::isnan(live)) || replayed == double(float(live));
}

// A headless learn run of `seconds` into folder (its recording included).
LearnResult learnInto(const QString& folder, double seconds, std::uint64_t seed) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
    spec.durationS = seconds;
    spec.seed = seed;
    OutputDir out;
    out.prepare(folder.toStdString());
    return runLearnExperiment(spec, out, {}, false);
}

// A file named like a recording that is not one.
QString junkRecording(const QTemporaryDir& dir) {
    const QString name = dir.filePath("junk.hxrec");
    QFile junk(name);
    if (junk.open(QIODevice::WriteOnly))
        junk.write("not a recording at all");
    return name;
}
}  // namespace

class TstReplay : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void aRecordedRunReplaysTheSamplesTheLivePlotsHad() {
        QTemporaryDir dir;
        const QString file = dir.filePath("run.hxrec");
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        w.startRunRecording(file);  // 50 Hz: every second step at dt = 10 ms
        SimSnapshot s;
        QVERIFY(stepAndDrain(w, 400, &s));
        const std::deque<SimSample> live = w.samples();
        w.stopRunRecording();
        QVERIFY(waitFor([&] { return QFile::exists(file) && !w.worker().recording(); }));

        w.openRecording(file);
        QVERIFY(w.replaying());
        const std::deque<SimSample>& replayed = w.samples();
        QVERIFY(replayed.size() > 150);
        std::size_t k = 0;
        int compared = 0;
        for (const SimSample& r : replayed) {
            while (k < live.size() && live[k].t < r.t - 1e-12)
                ++k;
            QVERIFY2(k < live.size(), "every replayed frame is a step the live plots had");
            const SimSample& l = live[k];
            QCOMPARE(r.t, l.t);
            QVERIFY(r.contact == l.contact && r.stanceCommanded == l.stanceCommanded && r.turning == l.turning);
            QVERIFY(asFloat(r.x, l.x) && asFloat(r.y, l.y) && asFloat(r.phi2, l.phi2) && asFloat(r.vRef, l.vRef));
            for (int c = 0; c < kCommandCells; ++c)
                QVERIFY(asFloat(r.cellX1[c], l.cellX1[c]) && asFloat(r.cellX2[c], l.cellX2[c]));
            for (int g = 0; g < kLegCount; ++g)
                QVERIFY(asFloat(r.legX1[g], l.legX1[g]) && asFloat(r.doubleX1[g], l.doubleX1[g]));
            ++compared;
        }
        QVERIFY(compared > 150);
        // Every even step is a frame (the worker may have stepped an odd number of times before
        // the pause took): the replay holds exactly the live samples at even steps since it began.
        const double dt = defaultSimulationConfig().world.dt;
        std::size_t frames = 0;
        double lastFrameT = -1;
        for (const SimSample& l : live)
            if (l.t >= replayed.front().t - 1e-12 && std::llround(l.t / dt) % 2 == 0) {
                ++frames;
                lastFrameT = l.t;
            }
        QCOMPARE(replayed.size(), frames);
        QCOMPARE(replayed.back().t, lastFrameT);
        QVERIFY(live.back().t - replayed.back().t < 1.5 * dt);
    }

    void aLiveRunScrubsBackThroughItsHistory() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        SimSnapshot s;
        QVERIFY(stepAndDrain(w, 400, &s));
        const std::deque<SimSample> live = w.samples();
        w.replayLiveHistory();
        QVERIFY(waitFor([&] { return w.replaying(); }));
        const double dt = defaultSimulationConfig().world.dt;  // a frame every 4 steps (25 Hz)
        QCOMPARE(w.samples().back().t, double(s.step / 4 * 4) * dt);
        QVERIFY(live.back().t - w.samples().back().t < 4 * dt);
        QCOMPARE(w.timeline()->frames(), std::size_t(s.step / 4));  // steps 4, 8, ...: every step since the reset
        w.timeline()->seekTime(1.0);                                // back in time
        QCOMPARE(w.samples().back().t, 1.0);
        w.leaveReplay();
        QVERIFY(!w.replaying());
        const std::int64_t paused = s.step;  // the live run goes on from where it paused
        QVERIFY(stepAndDrain(w, 4, &s));
        QCOMPARE(s.step, paused + 4);
    }

    void aSeekLandsOnTheFrameAtOrBeforeTheTime() {
        QTemporaryDir dir;
        const QString file = dir.filePath("run.hxrec");
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        w.startRunRecording(file);
        w.worker().stepOnce(300);
        SimSnapshot s;
        std::uint64_t seen = 0;
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.step >= 300; }));
        w.stopRunRecording();
        QVERIFY(waitFor([&] { return QFile::exists(file) && !w.worker().recording(); }));
        w.openRecording(file, 1.0);
        const double t0 = w.samples().back().t;
        QVERIFY(t0 <= 1.0 + 1e-9 && t0 > 1.0 - 0.02 - 1e-9);
        for (double t : {0.5, 1.234, 2.0, 2.6789}) {
            w.timeline()->seekTime(t);
            const double shown = w.samples().back().t;
            QVERIFY2(shown <= t + 1e-9 && shown > t - 0.02 - 1e-9,
                     qPrintable(QString("seek %1 shows %2").arg(t).arg(shown)));
            QCOMPARE(w.timeline()->time(), shown);
        }
        const std::size_t f = w.timeline()->frame();
        w.timeline()->seekFrame(f + 1);
        QCOMPARE(w.timeline()->frame(), f + 1);
        QVERIFY(std::fabs(w.samples().back().t - w.timeline()->time()) < 1e-12);
        w.leaveReplay();
        QVERIFY(!w.replaying());
    }

    void aHeadlessLearnFolderOpensAtItsLastIteration() {
        QTemporaryDir dir;
        const LearnResult res = learnInto(dir.path(), 40, 4);
        QVERIFY(res.iterations >= 5);
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        w.openRecording(dir.path());
        QVERIFY(w.replaying());
        QCOMPARE(int(w.learned().size()), res.iterations);
        QCOMPARE(w.learned().back().it.index, res.history.iterations.back().index);
        QCOMPARE(w.learned().back().it.speedBlS, res.history.iterations.back().speedBlS);
        QVERIFY(w.docks().motorMap().lattice()->title().text().contains(
            QString("iteration %1").arg(res.history.iterations.back().index)));
        // Back in time, fewer iterations are done.
        w.timeline()->seekTime(20.0);
        QVERIFY(int(w.learned().size()) < res.iterations);
        for (const LearnSample& l : w.learned())
            QVERIFY(l.it.tS <= 20.0 + 1e-9);
    }

    // A folder a headless run is still writing (its lock held) opens as it is, read-only, and
    // the workbench says so.
    void aFolderStillBeingWrittenOpensReadOnlyAndSaysSo() {
        QTemporaryDir dir;
        learnInto(dir.filePath("learn"), 30, 4);
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        {
            const FolderLock writing(dir.filePath("learn").toStdString());
            w.openInBackground(dir.filePath("learn"));
            QTRY_VERIFY(w.replaying());
            const QString line = w.statusText();
            QVERIFY2(line.contains(QString("(still being written by pid %1 when read: shown read-only)")
                                       .arg(QCoreApplication::applicationPid())),
                     qPrintable(line));
            w.timeline()->seekTime(10.0);  // it stays said while the recording is shown
            QVERIFY(w.statusText().contains("shown read-only"));
            w.leaveReplay();
        }
        w.openInBackground(dir.filePath("learn"));
        QTRY_VERIFY(w.replaying());
        QVERIFY2(!w.statusText().contains("still being written"), qPrintable(w.statusText()));
    }

    // Writing files into a folder (every plot's export, the video's frames) over files of the
    // same names asks first; a folder without them is written without a question.
    void writingOverFilesInAFolderAsksFirst() {
        QTemporaryDir dir;
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        QVERIFY(w.confirmReplacing("Export", dir.path(), {"speed.png", "speed.csv"}));
        QFile(dir.filePath("speed.csv")).open(QIODevice::WriteOnly);
        for (const auto answer : {QMessageBox::No, QMessageBox::Yes}) {
            QString asked;
            QTimer::singleShot(0, [&] {
                QTRY_VERIFY(QApplication::activeModalWidget() != nullptr);
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                QVERIFY(box);
                asked = box->text();
                box->button(answer)->click();
            });
            QCOMPARE(w.confirmReplacing("Export", dir.path(), {"speed.png", "speed.csv"}), answer == QMessageBox::Yes);
            QVERIFY2(asked.contains("holds 1 of the files this writes (speed.csv)"), qPrintable(asked));
        }
    }

    void comparingNRunsDrawsNCurvesAndAStudyItsBands() {
        QTemporaryDir dir;
        auto learn = [&](std::uint64_t seed) {
            const QString d = dir.filePath(QString("learn-%1").arg(seed));
            learnInto(d, 30, seed);
            return d;
        };
        const QString a = learn(4), b = learn(5);
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        QVERIFY_EXCEPTION_THROWN(w.compareWith(b), std::runtime_error);  // nothing replayed yet
        w.openRecording(a);
        ComparePanel* c = w.comparePanel();
        QCOMPARE(c->entries(), 1);
        w.compareWith(b);
        w.compareWith(a);  // the same run twice: its own label
        QCOMPARE(c->entries(), 3);
        QCOMPARE(c->speedPlot()->seriesCount(), 3 + 1);  // three runs and the reference
        QCOMPARE(c->phasePlot()->seriesCount(), 2 * 3);  // phi2 and phi3 per run
        QCOMPARE(c->winnerPlot()->seriesCount(), 3);

        StudyDefinition def;
        def.kind = ExperimentKind::Learn;
        def.base = {{"duration_s", 30}};
        def.seeds = {1, 2};
        const QString study = dir.filePath("study");
        SilentProgress quiet;
        runStudy(def, study.toStdString(), 2, Shard{}, quiet);
        w.compareWith(study);
        QCOMPARE(c->entries(), 4);
        MainWindow v(defaultSimulationConfig(), 1, false);  // a study folder opens as its bands
        v.worker().setPaused(true);
        v.openRecording(study);
        QVERIFY(v.replaying());
        QCOMPARE(v.comparePanel()->entries(), 2);            // its first run, and the study's one condition
        QCOMPARE(c->speedPlot()->seriesCount(), 3 + 1 + 1);  // the condition's median over its seeds
        QVERIFY(c->speedPlot()->itemList(QwtPlotItem::Rtti_PlotIntervalCurve).size() == 1);
        // A recording with no frame yet (a run recording itself, its part file just begun; found by
        // the GUI monkey, which crashed on it): refused by name, nothing drawn.
        QFile whole(QString::fromStdString(Recording::findIn(a.toStdString()).string()));
        QVERIFY(whole.open(QIODevice::ReadOnly));
        const QByteArray bytes = whole.readAll();
        quint32 headerBytes = 0;
        std::memcpy(&headerBytes, bytes.constData() + 8, 4);  // after the 8-byte signature, little-endian
        const QString empty = dir.filePath("empty.hxrec");
        QFile cut(empty);
        QVERIFY(cut.open(QIODevice::WriteOnly));
        cut.write(bytes.left(12 + int(headerBytes)));
        cut.close();
        try {
            w.compareWith(empty);
            QFAIL("a recording without frames was compared");
        } catch (const RecordingFileError& e) {
            QVERIFY2(QString(e.what()).contains("empty.hxrec") && QString(e.what()).contains("no frame"), e.what());
        }
        QCOMPARE(c->entries(), 4);
        QVERIFY_EXCEPTION_THROWN(v.compareWith(empty), RecordingFileError);
        w.leaveReplay();
        QCOMPARE(c->entries(), 0);
    }

    void whatCannotBeOpenedIsRefusedByName() {
        QTemporaryDir dir;
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        try {
            w.openRecording(dir.path());
            QFAIL("an empty folder opened");
        } catch (const RecordingFileError& e) {
            QVERIFY(QString(e.what()).contains(dir.path()));
        }
        QVERIFY_EXCEPTION_THROWN(w.openRecording(junkRecording(dir)), RecordingFileError);
        QVERIFY(!w.replaying());
    }

    // File ▸ Open and a drop read on the reader's thread: the window waits for nothing, says
    // what it reads, and shows the recording (or why not) when it is read; a later open
    // supersedes an earlier one still being read.
    void aRecordingOpenedInTheBackgroundShowsWhenReadAndErrorsComeBackAsWarnings() {
        QTemporaryDir dir;
        const LearnResult res = learnInto(dir.filePath("learn"), 30, 4);
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        w.openInBackground(dir.filePath("learn"), 10.0);
        QVERIFY(!w.replaying());  // nothing shown before the event loop hears from the reader
        QVERIFY(w.statusBar()->currentMessage().contains("reading"));
        QTRY_VERIFY(w.replaying());
        QVERIFY(std::fabs(w.timeline()->time() - 10.0) < 0.05);
        QVERIFY(int(w.learned().size()) < res.iterations);
        QVERIFY(w.statusBar()->currentMessage().isEmpty());
        w.leaveReplay();

        const QString junk = junkRecording(dir);
        w.openInBackground(junk);
        QTRY_VERIFY(w.findChild<QMessageBox*>() != nullptr);
        QVERIFY(!w.replaying());
        QVERIFY2(w.findChild<QMessageBox*>()->text().contains("junk.hxrec"),
                 qPrintable(w.findChild<QMessageBox*>()->text()));
        delete w.findChild<QMessageBox*>();

        // Superseded: the junk file's error, read first, is dropped; the learn run shows.
        w.openInBackground(junk);
        w.openInBackground(dir.filePath("learn"));
        QTRY_VERIFY(w.replaying());
        w.reader().waitIdle();
        QCoreApplication::processEvents();
        QVERIFY(w.findChild<QMessageBox*>() == nullptr);
        QCOMPARE(int(w.learned().size()), res.iterations);

        // Compare reads in the background too; a bad file is a warning, the replay stays.
        w.compareInBackground(dir.filePath("learn"));
        QTRY_COMPARE(w.comparePanel()->entries(), 2);
        w.compareInBackground(junk);
        QTRY_VERIFY(w.findChild<QMessageBox*>() != nullptr);
        QVERIFY(w.findChild<QMessageBox*>()->text().contains("junk.hxrec"));
        QCOMPARE(w.comparePanel()->entries(), 2);
        QVERIFY(w.replaying());
    }
};

QTEST_MAIN(TstReplay)
#include "tst_replay.moc"
