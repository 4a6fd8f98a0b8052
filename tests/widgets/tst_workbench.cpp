// Tests for widgets/workbench (offscreen, no OpenGL needed): single steps advance simulated
// time exactly, presets and sliders reach the controller at step boundaries, the plots get
// data and export, and the stepping diagram's bars are the recorded contacts.
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QMessageBox>
#include <QtTest>
#include <ode/ode.h>

#include "lab/registry/registry.h"
#include "lab/runners/learning_experiments.h"
#include "lab/runners/prelearning.h"
#include "lab/registry/scenario.h"
#include "lab/runners/walking_experiments.h"
#include "widgets/plots/figure_export.h"
#include "widgets/plots/landscape_plot.h"
#include "widgets/plots/motor_map_plot.h"
#include "widgets/plots/stepping_diagram_plot.h"
#include "widgets/plots/time_series_plot.h"
#include "widgets/plots/plot_data.h"
#include "widgets/plots/plot_style.h"
#include "widgets/workbench/cnn_panel.h"
#include "widgets/workbench/control_panel.h"
#include "widgets/workbench/exports.h"
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/map_prelearner.h"
#include "lab/runners/run_experiment.h"
#include "core/io/output_dir.h"
#include <QLabel>
#include "widgets/workbench/parameter_inspector.h"
#include "widgets/workbench/plot_docks.h"
#include "widgets/workbench/stability_bound_label.h"
#include "tests/widgets/widget_test_util.h"

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QScrollBar>
#include <QSlider>
#include <QStatusBar>
#include <atomic>
#include <fstream>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>

using namespace hexafly;

class TstWorkbench : public QObject {
    Q_OBJECT

    static bool waitFor(const std::function<bool()>& cond, int ms = 20000) { return testing::waitFor(cond, ms); }

private Q_SLOTS:
    void stepAdvancesTimeExactly() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        SimSnapshot s;
        std::uint64_t seen = 0;
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen); }));
        const std::int64_t before = s.step;
        const WorkerLoad loadBefore = w.worker().load();
        w.worker().stepOnce(7);
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.step >= before + 7; }));
        QCOMPARE(s.step, before + 7);
        QCOMPARE(s.time, double(s.step) * defaultSimulationConfig().world.dt);
        QTest::qWait(100);  // paused: nothing more happens
        QVERIFY(!w.worker().takeSnapshot(&s, &seen) || s.step == before + 7);
        // The worker's load counts those 7 steps, their contacts and the time they took.
        const WorkerLoad load = w.worker().load();
        QCOMPARE(load.steps - loadBefore.steps, std::int64_t(7));
        QVERIFY(load.contactSum > loadBefore.contactSum);  // standing: feet on the floor
        QVERIFY(load.stepSeconds > loadBefore.stepSeconds);
        QVERIFY(load.cpuSeconds > loadBefore.cpuSeconds);
    }

    void presetsAndSlidersReachTheController() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        w.controls().setGait(Gait::G3);
        w.worker().stepOnce(1);
        SimSnapshot s;
        std::uint64_t seen = 0;
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.phi2 == 180.0; }));
        QCOMPARE(s.phi3, 0.0);
        w.controls().setPhases({200, 100});
        w.worker().stepOnce(1);
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.phi2 == 200.0; }));
        QCOMPARE(s.phi3, 100.0);
    }

    // Before any data (e.g. while a scenario's map is learned first) a plot says so, with a
    // 0-1 time axis, instead of Qwt's empty 0-1000; data take the note away.
    void anEmptyPlotSaysSoUntilDataCome() {
        TimeSeriesPlot plot("t");
        QVERIFY(showsEmptyNote(&plot));
        plot.replot();  // the axes are laid out when drawn
        QCOMPARE(plot.axisScaleDiv(QwtPlot::xBottom).upperBound(), 1.0);
        plot.setSeries("a", {}, {}, Qt::black);
        QVERIFY(showsEmptyNote(&plot));  // a series without samples is still no data
        plot.setSeries("b", {0.0, 5.0}, {1.0, 2.0}, Qt::black);
        QVERIFY(!showsEmptyNote(&plot));
        QVERIFY(plot.axisAutoScale(QwtPlot::xBottom));
        plot.replot();
        QVERIFY(plot.axisScaleDiv(QwtPlot::xBottom).upperBound() >= 5.0);
        plot.keepOnlySeries({});
        QVERIFY(showsEmptyNote(&plot));

        SteppingDiagramPlot diagram("s");
        QVERIFY(showsEmptyNote(&diagram));
        diagram.setContacts(2.0, 0.5, std::vector<std::array<bool, 6>>(4));
        QVERIFY(!showsEmptyNote(&diagram));
        diagram.replot();
        QCOMPARE(diagram.axisScaleDiv(QwtPlot::xBottom).upperBound(), 4.0);

        MainWindow w(defaultSimulationConfig(), 2, false);
        QVERIFY(showsEmptyNote(w.docks().speed()));
        QVERIFY(showsEmptyNote(w.docks().stepping()));
    }

    void plotsGetDataAndTheDiagramMatchesTheContacts() {
        MainWindow w(defaultSimulationConfig(), 2, false);
        w.worker().setPaused(true);
        w.worker().stepOnce(600);  // 6 s
        QVERIFY(waitFor([&] {
            w.refresh();
            return !w.samples().empty() && w.samples().back().t >= 5.999;
        }));
        QVERIFY(w.docks().speed()->seriesCount() == 1);
        QVERIFY(!showsEmptyNote(w.docks().speed()));
        QVERIFY(!showsEmptyNote(w.docks().stepping()));
        QVERIFY(w.docks().cnn()->plot()->seriesCount() == 6);
        QVERIFY(w.docks().phases()->seriesCount() == 5);
        // Bars of L1 = the runs of recorded contact over the diagram's window.
        const auto bars = w.docks().stepping()->stanceIntervals(0);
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
            QwtPlot* plot = QString(f).startsWith("stepping") ? static_cast<QwtPlot*>(w.docks().stepping())
                            : QString(f).startsWith("speed")  ? static_cast<QwtPlot*>(w.docks().speed())
                                                              : static_cast<QwtPlot*>(w.docks().cnn()->plot());
            exportPlot(plot, dir.filePath(f));
            QVERIFY(QFileInfo(dir.filePath(f)).size() > 1000);
        }
        writeFileAtomically(dir.filePath("samples.csv"), samplesCsv(w.samples()));
        QFile csv(dir.filePath("samples.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), int(w.samples().size()) + 1);
        QVERIFY(lines[0].startsWith("t,x,y,phi2,phi3"));
    }

    void learningOnProducesIterationsAndMapPlots() {
        MainWindow w(learningSimulationConfig(), 4, false);
        w.worker().setPaused(true);
        QVERIFY(showsEmptyNote(w.docks().motorMap().lattice()));  // no map drawn yet says so
        w.controls().setLearning(LearningSession::Mode(1), 0.6);
        w.worker().stepOnce(1000);  // 10 s: windows close at 4.5 and 9.0 s after the first step
        QVERIFY(waitFor([&] {
            w.refresh();
            return w.learned().size() >= 2;
        }));
        QCOMPARE(int(w.learned().size()), 2);
        QCOMPARE(w.learned()[1].it.refBlS, 0.6);
        QVERIFY(w.learned()[1].winner >= 0);
        QCOMPARE(w.docks().motorMap().inputWeights()->seriesCount(), 9);
        QCOMPARE(w.docks().motorMap().lattice()->drawnNeurons(), 9);
        QVERIFY(!showsEmptyNote(w.docks().motorMap().lattice()));
        // A profile preset starts now: 0.71 BL/s for its first 150 s.
        w.controls().setProfile(ProfilePreset(1));
        w.worker().stepOnce(500);
        QVERIFY(waitFor([&] {
            w.refresh();
            return w.learned().size() >= 3;
        }));
        QCOMPARE(w.learned().back().it.refBlS, 0.71);
        w.controls().setProfile(ProfilePreset(0));
        const std::size_t before = w.learned().size();
        // Off again: no further iterations.
        w.controls().setLearning(LearningSession::Mode(0), 0.6);
        w.worker().stepOnce(600);
        QTest::qWait(500);
        w.refresh();
        QCOMPARE(w.learned().size(), before);
    }

    void openingAScenarioAppliesWhatTheHeadlessRunApplies() {
        QTemporaryDir dir;
        const QString file = dir.filePath("s.json");
        std::ofstream(file.toStdString()) << R"({"format": "hexafly-scenario", "version": 1, "experiment": "learn",
            "seed": 7, "controller": {"phases_deg": [250, 200], "step_period_s": 1.2, "k": 2.5}, "physics": {"friction": 0.8},
            "arena": {"size_mm": 50, "obstacles": [{"x_mm": 10, "y_mm": 0, "size_x_mm": 3, "size_y_mm": 3}]},
            "reference": {"speeds_bl_s": [0.5, 0.6]},
            "learning": {"gate": "paper", "avoidance": false, "explore_deg": 12, "segment_starts": "tiles",
                         "phase_box": {"phi2": [200, 300], "phi3": [100, 250]}}})";
        const Scenario sc = loadScenario(file.toStdString());
        MainWindow w(learningSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        w.openScenarioFile(file);
        QCOMPARE(QString::fromStdString(settingsOf(w.worker().spec()).dump()),
                 QString::fromStdString(settingsOf(sc.spec).dump()));
        struct Seen {
            bool strict = true, avoidance = true, box = false;
            double sigma = 0, ref = 0, friction = 0, period = 0, boxLo = 0, secondStartPhi2 = 0;
            std::uint64_t seed = 0;
            LearningSession::Mode mode = LearningSession::Mode::Off;
        };
        auto seen = std::make_shared<Seen>();
        auto done = std::make_shared<std::atomic<bool>>(false);
        w.worker().send(cmd::Custom{"probe", [seen, done](Simulation& s, LearningSession& l) {
                                        seen->strict = l.map().params().strictImprovement;
                                        seen->sigma = l.map().params().lambdaSigmaDeg;
                                        seen->avoidance = l.reflex().params().enabled;
                                        seen->box = l.phaseBox().enabled;
                                        seen->boxLo = l.phaseBox().phi2.lo;
                                        seen->ref = l.reference().speedsBlS.at(0);
                                        if (l.segmentStarts().size() == 2)
                                            seen->secondStartPhi2 = l.segmentStarts()[1].phi2;
                                        seen->mode = l.mode();
                                        seen->friction = s.config().world.contact.friction;
                                        seen->period = s.controller().stepPeriod();
                                        seen->seed = s.seed();
                                        *done = true;
                                    }});
        w.worker().stepOnce(1);
        QVERIFY(waitFor([&] { return done->load(); }));
        QVERIFY(!seen->strict);
        QCOMPARE(seen->sigma, 12.0);
        QVERIFY(!seen->avoidance);
        QVERIFY(seen->box);
        QCOMPARE(seen->boxLo, 200.0);
        QCOMPARE(seen->ref, 0.5);
        QCOMPARE(seen->secondStartPhi2, 60.0);  // the second segment starts at the first tile's centre
        QVERIFY(seen->mode == LearningSession::Mode::On);
        QCOMPARE(seen->friction, 0.8);
        QCOMPARE(seen->period, 1.2);
        QCOMPARE(seen->seed, std::uint64_t(7));
        QCOMPARE(w.worker().config().arena.obstacles.size(), std::size_t(1));
        // The controls show what the scenario set.
        QCOMPARE(w.findChild<QDoubleSpinBox*>("period")->value(), 1.2);
        QCOMPARE(w.findChild<QDoubleSpinBox*>("k")->value(), 2.5);
        QCOMPARE(w.findChild<StabilityBoundLabel*>("stabilityBound")->gain(), 2.5);
    }

    // A frozen scenario without a map learns the map its headless run would (same spec, same
    // seed, the same rounds and checks: the same weights), paused meanwhile, then runs the
    // frozen test with it.
    void aFrozenScenarioWithoutAMapLearnsItsHeadlessMapFirst() {
        QTemporaryDir dir;
        const QString file = dir.filePath("t.json");
        std::ofstream(file.toStdString()) << R"({"format": "hexafly-scenario", "version": 1, "experiment": "track",
            "seed": 5, "duration_s": 60, "reference": {"speeds_bl_s": [0.71, 0.57]},
            "learning": {"mode": "frozen", "prelearn_duration_s": 30, "prelearn_speeds_bl_s": [0.46, 0.71],
                         "prelearn_rounds": 2, "validation_speeds_bl_s": [0.65, 0.51], "validation_segment_s": 20,
                         "search_floor": 0.8}})";
        const Scenario sc = loadScenario(file.toStdString());
        OutputDir out;
        out.prepare(dir.filePath("headless").toStdString());
        SilentProgress quiet;
        const PreLearning pre = learnMapFirst(sc.spec, out, quiet, false);
        QVERIFY(!pre.blewUp);
        QCOMPARE(pre.rounds, 2);  // seed 5's first short map misses its check: a second round
        QCOMPARE(int(pre.checks.size()), 2);
        const MotorMap headless = MotorMap::load(pre.mapFile);
        QVERIFY(headless.learningSteps() > 0);

        MainWindow w(learningSimulationConfig(), 1, false);
        w.openScenarioFile(file);
        QVERIFY(w.preLearner().running());
        QVERIFY(w.worker().paused());  // no step with a fresh map
        w.refresh();
        QVERIFY(w.findChild<QLabel*>("statusLine")->text().contains("learning the scenario's Motor Map"));
        w.findChild<QSlider*>("target")->setValue(40);
        QVERIFY(w.preLearner().running());                            // the reference slider does not drop it
        QTRY_VERIFY_WITH_TIMEOUT(!w.preLearner().running(), 180000);  // two rounds and checks, under ASan too
        QVERIFY(!w.worker().paused());                                // the frozen test runs
        QVERIFY(w.statusBar()->currentMessage().contains("map is learned"));
        auto outs = std::make_shared<std::vector<MotorMap::Vec>>();
        auto frozen = std::make_shared<std::atomic<int>>(-1);
        w.worker().send(cmd::Custom{"probe", [outs, frozen](Simulation&, LearningSession& l) {
                                        for (int i = 0; i < l.map().neurons(); ++i)
                                            outs->push_back(l.map().wOut(i));
                                        *frozen = l.mode() == LearningSession::Mode::Frozen ? 1 : 0;
                                    }});
        QVERIFY(waitFor([&] { return frozen->load() >= 0; }));
        QCOMPARE(frozen->load(), 1);
        QCOMPARE(int(outs->size()), headless.neurons());
        for (int i = 0; i < headless.neurons(); ++i)
            QVERIFY(outs->at(std::size_t(i)) == headless.wOut(i));  // bit for bit

        // Opening another scenario drops a learning under way: its answer never comes.
        w.statusBar()->clearMessage();
        w.openScenarioFile(file);
        QVERIFY(w.preLearner().running());
        w.openScenarioFile(
            QFileInfo(QString::fromStdString(defaultRobotFile())).dir().filePath("../scenarios/learn_057.json"));
        QVERIFY(!w.preLearner().running());
        w.openScenarioFile(file);  // choosing another mode than the frozen test drops it too
        QVERIFY(w.preLearner().running());
        w.findChild<QComboBox*>("learnMode")->setCurrentIndex(1);  // learning
        QVERIFY(!w.preLearner().running());
        QTest::qWait(1500);  // time for a superseded learning to stop; no answer of it shows
        QVERIFY(w.statusBar()->currentMessage().isEmpty());

        // A test that goes on learning (mode on) learns its map first too, as headless.
        const QString on = dir.filePath("t_on.json");
        std::ofstream(on.toStdString()) << R"({"format": "hexafly-scenario", "version": 1, "experiment": "track",
            "seed": 5, "duration_s": 60, "learning": {"mode": "on", "prelearn_duration_s": 30}})";
        w.openScenarioFile(on);
        QVERIFY(w.preLearner().running());
        QVERIFY(w.worker().paused());
        auto* mode = w.findChild<QComboBox*>("learnMode");
        QCOMPARE(mode->currentIndex(), 1);  // learning, the test's mode
        w.findChild<QSlider*>("target")->setValue(45);
        QVERIFY(w.preLearner().running());  // its own mode's intent does not drop it
        mode->setCurrentIndex(2);           // frozen: another test than the map is learned for
        QVERIFY(!w.preLearner().running());
    }

    void theModelSelectorRebuildsTheRunWithTheModel() {
        MainWindow w(learningSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        auto* model = w.findChild<QComboBox*>("model");
        QVERIFY(model);
        QCOMPARE(model->currentText(), QString("hexafly"));
        model->setCurrentText("paper");
        QTRY_COMPARE(QString::fromStdString(w.worker().spec().model), QString("paper"));
        QCOMPARE(w.worker().spec().map.inputDim, 1);  // the paper's error-only map
        QVERIFY(w.worker().spec().phaseBox.enabled);
        // The Parameters dock shows the model's values as its defaults (nothing marked changed).
        QTRY_COMPARE(w.inspector().model(), std::string("paper"));
        QCOMPARE(w.inspector().spec().map.inputDim, 1);
        QVERIFY(w.inspector().spec().phaseBox.enabled);
        // A scenario's model is shown (quietly: the scenario's own values stay).
        QTemporaryDir dir;
        const QString file = dir.filePath("h.json");
        std::ofstream(file.toStdString()) << R"({"format": "hexafly-scenario", "version": 1, "experiment": "learn",
            "model": "hexafly", "learning": {"gate": "paper"}})";
        w.openScenarioFile(file);
        QCOMPARE(model->currentText(), QString("hexafly"));
        QCOMPARE(w.worker().spec().map.strictImprovement, false);
    }

    void aScenariosOwnProfileIsShownAndFollowed() {
        MainWindow w(learningSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        auto* profile = w.findChild<QComboBox*>("profile");
        QVERIFY(profile);
        QCOMPARE(profile->count(), 3);
        const QString scenarios = QFileInfo(QString::fromStdString(defaultRobotFile())).dir().filePath("../scenarios/");
        w.openScenarioFile(scenarios + "track_paper.json");
        QCOMPARE(profile->count(), 4);
        QCOMPARE(profile->currentText(), QString("the scenario's: 0.71 → 0.57 → 0.71"));
        auto speeds = std::make_shared<std::vector<double>>();
        auto done = std::make_shared<std::atomic<bool>>(false);
        const auto probe = [&] {
            *done = false;
            w.worker().send(cmd::Custom{"probe", [speeds, done](Simulation&, LearningSession& l) {
                                            *speeds = l.reference().speedsBlS;
                                            *done = true;
                                        }});
            w.worker().stepOnce(1);
            return waitFor([&] { return done->load(); });
        };
        QVERIFY(probe());
        QCOMPARE(speeds->size(), std::size_t(3));
        // Moving the reference slider keeps the scenario's profile chosen (and followed).
        auto* target = w.findChild<QSlider*>("target");
        QVERIFY(target);
        target->setValue(50);
        QVERIFY(probe());
        QCOMPARE(speeds->size(), std::size_t(3));
        QCOMPARE(speeds->at(1), 0.57);
        // A scenario of one speed takes the item away again.
        w.openScenarioFile(scenarios + "learn_057.json");
        QCOMPARE(profile->count(), 3);
        QCOMPARE(profile->currentIndex(), 0);
    }

    void aThrowingCommandIsReportedAndTheSimulationGoesOn() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        w.worker().send(
            cmd::Custom{"throw", [](Simulation&, LearningSession&) { throw std::runtime_error("deliberate"); }});
        w.worker().stepOnce(3);
        SimSnapshot s;
        std::uint64_t seen = 0;
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.step >= 3; }));
        QVERIFY(QString::fromStdString(w.worker().error()).contains("deliberate"));
        w.worker().stepOnce(2);
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.step >= 5; }));
        // Reported in the status bar and, once, in a dialog that does not block.
        QVERIFY(waitFor([&] {
            auto* box = w.findChild<QMessageBox*>();
            return box && box->isVisible() && box->text().contains("deliberate") && !box->isModal();
        }));
    }

    void aBlowUpIsRecoveredAndTheSimulationGoesOn() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        // A thorax thrown at 1e5 mm/s fails the health check after the next step.
        w.worker().send(cmd::Custom{"throw the thorax", [](Simulation& sim, LearningSession&) {
                                        dBodySetLinearVel(sim.robot().body(0), 1e5, 0, 0);
                                    }});
        w.worker().stepOnce(4);
        SimSnapshot s;
        std::uint64_t seen = 0;
        QVERIFY(waitFor([&] { return w.worker().takeSnapshot(&s, &seen) && s.step >= 4; }));
        QVERIFY2(QString::fromStdString(w.worker().error()).startsWith("recovered: "), w.worker().error().c_str());
        QVERIFY(s.upright);
    }

    void controlRangesAreTheRegistrys() {
        MainWindow w(learningSimulationConfig(), 1, false);
        for (const auto& [object, param] :
             {std::pair<const char*, const char*>{"period", "controller.step_period_s"}, {"k", "controller.k"}}) {
            auto* spin = w.findChild<QDoubleSpinBox*>(object);
            QVERIFY2(spin, object);
            QCOMPARE(spin->minimum(), paramInfo(param).lo);
            QCOMPARE(spin->maximum(), paramInfo(param).hi);
        }
        auto* target = w.findChild<QSlider*>("target");
        QVERIFY(target);
        QCOMPARE(target->minimum(), int(std::lround(paramInfo("reference.speeds_bl_s").lo * 100)));
        QCOMPARE(target->maximum(), int(std::lround(paramInfo("reference.speeds_bl_s").hi * 100)));
        QCOMPARE(target->value(), int(std::lround(kPaperReferenceBlS * 100)));
    }

    // A transient message ("saved the Motor Map to ...") takes the live status line's place
    // for its timeout; the line comes back after it. (The line used to be a permanent item
    // spanning the bar, which left QStatusBar no room to draw any message.)
    void aStatusMessageIsShownInPlaceOfTheLiveLine() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.resize(1000, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QLabel* line = nullptr;  // the live line, once the first refresh has written it
        QVERIFY(waitFor([&] {
            for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
                if (l->text().contains("t = "))
                    line = l;
            return line != nullptr;
        }));
        QVERIFY(line->isVisible());
        w.statusBar()->showMessage("saved the Motor Map to map.json");
        QVERIFY(!line->isVisible());
        QCOMPARE(w.statusBar()->currentMessage(), QString("saved the Motor Map to map.json"));
        w.statusBar()->clearMessage();
        QVERIFY(line->isVisible());
    }

    void theStabilityBoundIsShownLiveBesideK() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        auto* k = w.findChild<QDoubleSpinBox*>("k");
        auto* bound = w.findChild<StabilityBoundLabel*>("stabilityBound");
        QVERIFY(k && bound);
        const StabilityBound b = computeStabilityBound(defaultSimulationConfig().controller.cell);
        QCOMPARE(bound->bound().kMin, b.kMin);
        QVERIFY(!bound->belowBound());
        QVERIFY(bound->text().contains("k = 1.30 × k_min"));
        QVERIFY(bound->warning().isEmpty());
        k->setValue(0.5 * b.kMin);  // below Eq. 5.8's bound: a warning beside k and in the status bar
        QVERIFY(bound->belowBound());
        QVERIFY(bound->text().contains("below the bound"));
        QVERIFY(bound->warning().contains("below k_min"));
        bool inStatus = false;
        for (QLabel* l : w.statusBar()->findChildren<QLabel*>())
            inStatus = inStatus || l->text().contains("below k_min");
        QVERIFY(inStatus);
        std::atomic<double> applied{0};  // written on the worker thread
        w.worker().send(cmd::Custom{
            "probe", [&applied](Simulation& s, LearningSession&) { applied = s.controller().couplingGain(); }});
        w.worker().stepOnce(1);
        QVERIFY(waitFor([&] { return applied > 0; }));
        QCOMPARE(applied.load(), k->value());
        k->setValue(2 * b.kMin);
        QVERIFY(!bound->belowBound() && bound->warning().isEmpty());
    }

    void theLandscapeTrajectoryIsAPathWithItsEnds() {
        LandscapePlot plot("landscape");
        QVector<double> grid(24 * 24);
        for (int k = 0; k < grid.size(); ++k)
            grid[k] = 0.4 + 0.5 * double(k % 24) / 23.0;
        plot.setGrid(24, 15, grid);
        // Four points, the third past 360 in phi3: the path wraps round the torus once.
        plot.setTrajectory({270, 280, 290, 300}, {300, 340, 370, 380});
        int curves = 0, markers = 0;
        QPointF start, end;
        for (QwtPlotItem* item : plot.itemList()) {
            if (auto* c = dynamic_cast<QwtPlotCurve*>(item)) {
                ++curves;
                QCOMPARE(c->style(), QwtPlotCurve::Lines);
            }
            if (auto* m = dynamic_cast<QwtPlotMarker*>(item)) {
                ++markers;
                if (m->title().text() == "start")
                    start = m->value();
                if (m->title().text() == "end")
                    end = m->value();
            }
        }
        QCOMPARE(curves, 2);  // broken where it wraps
        QCOMPARE(markers, 2);
        QCOMPARE(start, QPointF(270, 300));
        QCOMPARE(end, QPointF(300, 20));  // 380 wrapped onto the grid
        if (const QByteArray dir = qgetenv("HEXAFLY_FIGURE_DIR"); !dir.isEmpty())
            exportPlot(&plot, QString::fromLocal8Bit(dir) + "/landscape_trajectory.png", QSizeF(160, 130));
    }

    void aGaitsNameMovesOffTheStartsName() {
        // The paper report's Fig. 5.10: its track starts at (297, 148), just right of G2's
        // marker (240, 120), whose name (right of and above it) then covered "start".
        LandscapePlot plot("landscape");
        plot.setGrid(24, 15, QVector<double>(24 * 24, 0.5));
        plot.setTrajectory({297, 255}, {148, 295});
        plot.addMarker(270, 180, "G1");
        plot.addMarker(240, 120, "G2");
        plot.addMarker(180, 0, "G3");
        QMap<QString, Qt::Alignment> side;
        for (QwtPlotItem* item : plot.itemList())
            if (auto* m = dynamic_cast<QwtPlotMarker*>(item))
                side[m->title().text()] = m->labelAlignment();
        QCOMPARE(side["start"], Qt::AlignLeft | Qt::AlignBottom);
        QCOMPARE(side["G1"], Qt::AlignRight | Qt::AlignTop);  // nothing near: the usual side
        QVERIFY2(side["G2"] != (Qt::AlignRight | Qt::AlignTop), "G2's name would cover start's");
        QCOMPARE(side["G2"], Qt::AlignLeft | Qt::AlignTop);
        if (const QByteArray dir = qgetenv("HEXAFLY_FIGURE_DIR"); !dir.isEmpty())
            exportPlot(&plot, QString::fromLocal8Bit(dir) + "/landscape_labels.png", QSizeF(160, 130));
    }

    void cnnTracesAreSelectablePerCell() {
        MainWindow w(defaultSimulationConfig(), 5, false);
        w.worker().setPaused(true);
        w.worker().stepOnce(300);
        QVERIFY(waitFor([&] {
            w.refresh();
            return !w.samples().empty() && w.samples().back().t >= 2.999;
        }));
        CnnPanel* panel = w.docks().cnn();
        QCOMPARE(panel->traceNames().size(), 9 + 6 + 4);  // command cells, coxa neurons, double cells (not hind)
        QCOMPARE(w.docks().cnn()->plot()->seriesCount(), 6);
        panel->setPreset(2);
        QCOMPARE(panel->checkedTraces(),
                 QStringList({"coxa L1", "coxa R1", "coxa L2", "coxa R2", "coxa L3", "coxa R3"}));
        QCOMPARE(w.docks().cnn()->plot()->seriesCount(), 6);
        panel->setCheckedTraces({"cmd B2", "double R2"});
        QCOMPARE(w.docks().cnn()->plot()->seriesCount(), 2);
        // The drawn values are the sampled cell states.
        const auto curves = w.docks().cnn()->plot()->itemList(QwtPlotItem::Rtti_PlotCurve);
        QCOMPARE(curves.size(), 2);
        for (QwtPlotItem* item : curves) {
            const auto* c = static_cast<QwtPlotCurve*>(item);
            QCOMPARE(int(c->dataSize()), int(w.samples().size()));
            const SimSample& last = w.samples().back();
            const double expect = c->title().text() == "cmd B2" ? last.cellX1[1] : last.doubleX1[3];
            QCOMPARE(c->sample(int(c->dataSize()) - 1).y(), expect);
        }
        panel->setPreset(4);  // L1 across the layers
        QCOMPARE(panel->checkedTraces(), QStringList({"cmd L1", "coxa L1", "double L1"}));
    }

    void everyPlotExportsFiguresAndData() {
        MainWindow w(learningSimulationConfig(), 4, false);
        w.worker().setPaused(true);
        w.controls().setLearning(LearningSession::Mode(1), 0.6);
        w.worker().stepOnce(500);
        QVERIFY(waitFor([&] {
            w.refresh();
            return w.learned().size() >= 1;
        }));
        QTemporaryDir dir;
        const QStringList files = w.exportAllPlots(dir.path());
        QCOMPARE(files.size(), int(w.docks().plots().size()) * 4 + 1);
        for (const QString& f : files)
            QVERIFY2(QFileInfo(dir.filePath(f)).size() > 100, qPrintable(f));
        QVERIFY(QDir(dir.path()).entryList(QDir::Hidden | QDir::Files).filter(".tmp").isEmpty());  // no leftovers
        // The stepping diagram's CSV holds one row per drawn stance bar.
        int bars = 0;
        for (int leg = 0; leg < 6; ++leg)
            bars += w.docks().stepping()->stanceIntervals(leg).size();
        QFile steps(dir.filePath("stepping.csv"));
        QVERIFY(steps.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(steps.readAll()).split('\n', Qt::SkipEmptyParts).size(), bars + 1);
        QFile lattice(dir.filePath("motor_map_lattice.csv"));
        QVERIFY(lattice.open(QIODevice::ReadOnly));
        const QStringList rows = QString::fromUtf8(lattice.readAll()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), 10);
        QVERIFY(rows[0].startsWith("neuron,row,col,w_in"));
        // A folder that cannot be written: a clear error naming the file, nothing written.
        QVERIFY_EXCEPTION_THROWN(w.exportAllPlots("/nonexistent-dir"), std::runtime_error);
        QVERIFY_EXCEPTION_THROWN(exportPlotData(w.docks().speed(), "/nonexistent-dir/speed.csv"), std::runtime_error);
    }

    void tiledLayoutShowsEveryPlot() {
        MainWindow w(defaultSimulationConfig(), 1, false);
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.arrangePlots(true);
        QTest::qWait(50);
        for (const auto& [plot, name] : w.docks().plots()) {
            QVERIFY2(plot->isVisible() && plot->visibleRegion().boundingRect().width() > 100, qPrintable(name));
            auto* dock = qobject_cast<QDockWidget*>(plot->parentWidget())
                             ? qobject_cast<QDockWidget*>(plot->parentWidget())
                             : qobject_cast<QDockWidget*>(plot->parentWidget()->parentWidget());
            QVERIFY2(dock && w.tabifiedDockWidgets(dock).isEmpty(), qPrintable(name));
        }
        QVERIFY2(w.width() <= 1280, qPrintable(QString("window %1 px wide").arg(w.width())));
        auto sideways = [&w] { return w.controls().horizontalScrollBar()->maximum(); };
        QVERIFY2(sideways() == 0, qPrintable(QString("the Controls scroll %1 px sideways").arg(sideways())));
        w.arrangePlots(false);  // back to tabs: the CNN dock shares its tab group
        QTest::qWait(50);
        QCOMPARE(sideways(), 0);
        QVERIFY(!w.tabifiedDockWidgets(qobject_cast<QDockWidget*>(w.docks().cnn()->parentWidget())).isEmpty());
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
