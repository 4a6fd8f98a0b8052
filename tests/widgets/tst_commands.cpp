// The workbench's typed boundaries (offscreen): the control panel sends one intent per user
// change and nothing for what it only shows; the controller turns intents into the worker's
// typed commands, which reach the simulation at a step boundary; a command that fails comes
// back named, and the simulation goes on; exports run off the interface thread to the end.
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#include <memory>

#include "lab/registry/experiment_spec.h"
#include "widgets/workbench/background_writer.h"
#include "widgets/workbench/control_panel.h"
#include "widgets/workbench/exports.h"
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/plot_docks.h"
#include "widgets/workbench/workbench_controller.h"
#include "tests/widgets/widget_test_util.h"

using namespace hexafly;
using hexafly::testing::waitFor;

namespace {
// What a probe command read from the simulation thread.
struct Seen {
    PhasePair phases;
    double period = 0, k = 0, r1Lag = 0;
    LearningSession::Mode mode = LearningSession::Mode::Off;
    ReferenceProfile reference;
    double time = 0;
    int neurons = 0;
};

std::shared_ptr<Seen> probe(SimWorker& w) {
    auto seen = std::make_shared<Seen>();
    auto done = std::make_shared<std::atomic<bool>>(false);
    w.send(cmd::Custom{"probe", [seen, done](Simulation& s, LearningSession& l) {
                           seen->phases = s.controller().phases();
                           seen->period = s.controller().stepPeriod();
                           seen->k = s.controller().couplingGain();
                           seen->r1Lag = s.controller().network().edgePhase(edgeOfLeg(LegId::R1));
                           seen->mode = l.mode();
                           seen->reference = l.reference();
                           seen->time = s.time();
                           seen->neurons = l.map().neurons();
                           *done = true;
                       }});
    w.stepOnce(1);
    if (!waitFor([&] { return done->load(); }))
        return nullptr;
    return seen;
}

// Replies arrive on the worker thread.
struct Replies {
    std::mutex mutex;
    std::vector<CommandReply> got;
    SimWorker::Reply collect() {
        return [this](const CommandReply& r) {
            std::lock_guard<std::mutex> lock(mutex);
            got.push_back(r);
        };
    }
    std::size_t size() {
        std::lock_guard<std::mutex> lock(mutex);
        return got.size();
    }
};
}  // namespace

class TestCommands : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void typedCommandsReachTheSimulation() {
        SimWorker w(learningSimulationConfig(), 1);
        Replies replies;
        w.send(cmd::SetPhases{{300, 200}}, replies.collect());
        w.send(cmd::SetStepPeriod{1.2}, replies.collect());
        w.send(cmd::SetCouplingGain{2.0}, replies.collect());
        w.send(cmd::SetLegLag{LegId::R1, 170}, replies.collect());
        w.stepOnce(20);
        SimSnapshot snap;
        std::uint64_t seq = 0;
        QVERIFY(waitFor([&] { return w.takeSnapshot(&snap, &seq) && snap.step >= 20; }));
        w.send(cmd::SetLearning{LearningSession::Mode::Frozen, {{0, 150}, {0.89, 0.46}}, true}, replies.collect());
        const auto seen = probe(w);  // applied in the same batch as the command: the same time
        QVERIFY(seen);
        QCOMPARE(seen->phases.phi2, 300.0);
        QCOMPARE(seen->phases.phi3, 200.0);
        QCOMPARE(seen->period, 1.2);
        QCOMPARE(seen->k, 2.0);
        QCOMPARE(seen->r1Lag, 170.0);
        QVERIFY(seen->mode == LearningSession::Mode::Frozen);
        // The profile starts when sent: its second segment 150 s after the simulated time then.
        QCOMPARE(seen->reference.speedsBlS, std::vector<double>({0.89, 0.46}));
        QCOMPARE(seen->reference.startsS[0], 0.0);
        QVERIFY(seen->time > 0);
        QCOMPARE(seen->reference.startsS[1], 150.0 + seen->time);
        QCOMPARE(replies.size(), std::size_t(5));
        for (const CommandReply& r : replies.got)
            QVERIFY2(r.error.empty(), r.error.c_str());
        QCOMPARE(QString::fromStdString(replies.got[1].command), QString("set the stepping period"));
        QVERIFY(w.error().empty());
    }

    // A period changed while the map learns reaches every part that counts in cycles: the
    // learner's windows (the one under way dropped: the next closes a settle cycle and two
    // measured cycles of the new period after the change), the reflex and the contact meter.
    void aLivePeriodChangeReachesTheLearnerAndTheReflex() {
        SimWorker w(learningSimulationConfig(), 1);
        Replies replies;
        w.send(cmd::SetLearning{LearningSession::Mode::On, {{0}, {0.57}}, true}, replies.collect());
        std::uint64_t stepped = 0;
        auto stepMore = [&w, &stepped](int n) {  // n more steps, waiting until they ran
            w.stepOnce(n);
            stepped += std::uint64_t(n);
            SimSnapshot snap;
            std::uint64_t seq = 0;
            return waitFor([&] { return w.takeSnapshot(&snap, &seq) && std::uint64_t(snap.step) >= stepped; }, 60000);
        };
        QVERIFY(stepMore(1000));  // 10 s: two windows of 4.5 s at the default 1.5 s
        struct Read {
            double learner = 0, reflex = 0, meter = 0, time = 0;
            std::vector<double> ends;
        };
        auto read = [&w, &stepped] {
            auto r = std::make_shared<Read>();
            auto done = std::make_shared<std::atomic<bool>>(false);
            w.send(cmd::Custom{"read", [r, done](Simulation& s, LearningSession& l) {
                                   r->learner = l.learner().protocol().stepPeriodS;
                                   r->reflex = l.reflex().params().stepPeriodS;
                                   r->meter = l.contactMeter().period();
                                   r->time = s.time();
                                   for (const LearnIteration& it : l.learner().iterations())
                                       r->ends.push_back(it.tS);
                                   *done = true;
                               }});
            w.stepOnce(1);
            ++stepped;
            return waitFor([&] { return done->load(); }) ? r : nullptr;
        };
        const auto before = read();
        QVERIFY(before);
        QCOMPARE(before->learner, 1.5);
        QVERIFY2(!before->ends.empty(), "windows of the old period closed");
        w.send(cmd::SetStepPeriod{1.0}, replies.collect());
        const auto at = read();
        QVERIFY(at);
        QCOMPARE(at->learner, 1.0);
        QCOMPARE(at->reflex, 1.0);
        QCOMPARE(at->meter, 1.0);
        QVERIFY(stepMore(500));  // 5 s more
        const auto after = read();
        QVERIFY(after);
        std::vector<double> next;
        for (double t : after->ends)
            if (t > at->time)
                next.push_back(t);
        QVERIFY2(!next.empty(), "a window closed after the change");
        // 3 s of the new period (settle 1 + measure 2 cycles) from the change, not 4.5 s of the
        // old, nor what was left of the window under way.
        const double window = next.front() - at->time;
        QVERIFY2(window > 2.99 && window < 3.05, std::to_string(window).c_str());
        for (const CommandReply& r : replies.got)
            QVERIFY2(r.error.empty(), r.error.c_str());
    }

    void aFailingCommandComesBackNamedAndTheSimulationGoesOn() {
        SimWorker w(learningSimulationConfig(), 1);
        Replies replies;
        w.send(cmd::SetStepPeriod{-1}, replies.collect());
        w.send(cmd::SaveMotorMap{"/nonexistent-dir/map.json"}, replies.collect());
        const auto seen = probe(w);
        QVERIFY(seen);
        QCOMPARE(seen->period, learningSimulationConfig().controller.stepPeriodS);  // unchanged
        QCOMPARE(replies.size(), std::size_t(2));
        QVERIFY2(replies.got[0].error.rfind("set the stepping period failed: ", 0) == 0, replies.got[0].error.c_str());
        QVERIFY2(QString::fromStdString(replies.got[1].error).contains("/nonexistent-dir/map.json"),
                 replies.got[1].error.c_str());
        QVERIFY(QString::fromStdString(w.error()).contains("save the Motor Map to /nonexistent-dir/map.json failed"));
        QCOMPARE(w.errorCount(), std::uint64_t(2));
        const auto later = probe(w);  // still stepping
        QVERIFY(later && later->time > seen->time);
    }

    void thePanelSendsOneIntentPerChangeAndNothingForWhatItShows() {
        const SimulationConfig config = learningSimulationConfig();
        ControlPanel panel(config);
        std::vector<ControlIntent> sent;
        panel.onIntent = [&](const ControlIntent& i) { sent.push_back(i); };
        panel.setGait(Gait::G3);
        QCOMPARE(sent.size(), std::size_t(1));
        QCOMPARE(std::get<intent::Phases>(sent[0]).phases.phi2, gaitPhases(Gait::G3).phi2);
        QCOMPARE(std::get<intent::Phases>(sent[0]).phases.phi3, gaitPhases(Gait::G3).phi3);
        panel.findChild<QDoubleSpinBox*>("k")->setValue(2.25);
        QCOMPARE(std::get<intent::CouplingGain>(sent.back()).k, 2.25);
        panel.findChild<QDoubleSpinBox*>("period")->setValue(1.1);
        QCOMPARE(std::get<intent::StepPeriod>(sent.back()).seconds, 1.1);
        auto lags = panel.findChildren<QSpinBox*>();
        QVERIFY(!lags.isEmpty());
        panel.setLearning(LearningSession::Mode::On, 0.71);
        const auto learning = std::get<intent::Learning>(sent.back());
        QVERIFY(learning.mode == LearningSession::Mode::On);
        QCOMPARE(learning.targetBlS, 0.71);
        panel.setProfile(ProfilePreset::Track);
        QVERIFY(std::get<intent::Learning>(sent.back()).profile == ProfilePreset::Track);
        panel.findChild<QCheckBox*>()->setChecked(true);  // the first check box: obstacles
        QVERIFY(std::get<intent::Obstacles>(sent.back()).on);
        const std::size_t before = sent.size();
        panel.showImposedPhases({250, 160});
        ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
        spec.sim.controller.stepPeriodS = 1.4;
        panel.showSpec(spec, LearningSession::Mode::Frozen);
        QCOMPARE(sent.size(), before);  // shown, not sent
        QCOMPARE(panel.phases().phi2, spec.sim.controller.phases.phi2);
        QCOMPARE(panel.stepPeriodS(), 1.4);
        QVERIFY(panel.learning().mode == LearningSession::Mode::Frozen);
    }

    void theControllerRebuildsAndReappliesTheMotorMapSettings() {
        SimWorker w(learningSimulationConfig(), 1);
        QObject context;
        WorkbenchController c(w, 3, &context);
        QVERIFY(!c.handle(intent::Learning{LearningSession::Mode::On, 0.71, ProfilePreset::Constant}, {}));
        c.reset({280, 190}, 1.3);
        const auto seen = probe(w);
        QVERIFY(seen);
        QCOMPARE(seen->phases.phi2, 280.0);
        QCOMPARE(seen->period, 1.3);
        QVERIFY(seen->mode == LearningSession::Mode::On);  // again after the rebuild
        QCOMPARE(seen->reference.speedsBlS, std::vector<double>({0.71}));
        QVERIFY(c.handle(intent::Obstacles{true}, {280, 190}));  // a rebuild
        QVERIFY(!w.config().arena.obstacles.empty());
        const ReferenceProfile track = c.referenceOf({{}, 0, ProfilePreset::Track});
        QCOMPARE(track.startsS, std::vector<double>({0, 150, 300}));
        QCOMPARE(track.speedsBlS, ExperimentSpec::forKind(ExperimentKind::Track).profile.speedsBlS);
        // A map saved by the worker; a failed save says why on the interface thread.
        QTemporaryDir dir;
        QString saved = "pending", failed = "pending";
        c.saveMap(dir.filePath("map.json"), [&](const QString& e) { saved = e; });
        c.saveMap("/nonexistent-dir/map.json", [&](const QString& e) { failed = e; });
        w.stepOnce(1);
        QVERIFY(waitFor([&] { return saved != "pending" && failed != "pending"; }));
        QVERIFY2(saved.isEmpty(), qPrintable(saved));
        QVERIFY(failed.contains("/nonexistent-dir/map.json"));
        c.loadMap(dir.filePath("map.json"));
        QVERIFY_EXCEPTION_THROWN(c.loadMap(dir.filePath("missing.json")), std::exception);
    }

    void anExportRunsOffTheInterfaceThreadToTheEnd() {
        MainWindow w(learningSimulationConfig(), 4, false);
        w.worker().setPaused(true);
        w.worker().stepOnce(300);
        QVERIFY(waitFor([&] {
            w.refresh();
            return w.samples().size() >= 250;
        }));
        QTemporaryDir dir;
        const auto jobs = exportJobs(w.docks().plots(), w.samples(), dir.path());
        QStringList status;
        QString failure;
        exportInBackground(jobs, dir.path(), w.writer(), &w,
                           {[&](const QString& s) { status << s; }, [&](const QString& e) { failure = e; }});
        QVERIFY(waitFor([&] { return !status.isEmpty() && status.back().startsWith("wrote"); }));
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
        QCOMPARE(status.size(), int(jobs.size()));  // one progress line per file written
        QCOMPARE(status.back(), QString("wrote %1 files to %2").arg(jobs.size()).arg(dir.path()));
        for (const ExportJob& j : jobs)
            QVERIFY2(QFileInfo(dir.filePath(j.name)).size() > (j.name.endsWith(".csv") ? 10 : 1000),
                     qPrintable(j.name));
        QImage png(dir.filePath("speed.png"));
        QCOMPARE(png.size(), QSize(1063, 591));  // 180 x 100 mm at 150 dpi, as exportPlot draws it
        QFile pdf(dir.filePath("speed.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly) && pdf.read(5) == "%PDF-");
        // An export into a folder that does not exist stops at its first file, said once.
        QStringList failures;
        exportInBackground(jobs, "/nonexistent-dir", w.writer(), &w,
                           {[](const QString&) {}, [&](const QString& e) { failures << e; }});
        QVERIFY(waitFor([&] { return !failures.isEmpty(); }));
        w.writer().waitIdle();
        QTest::qWait(50);
        QCOMPARE(failures.size(), 1);
        QVERIFY(failures[0].contains("/nonexistent-dir/stepping.png"));
    }
};

QTEST_MAIN(TestCommands)
#include "tst_commands.moc"
