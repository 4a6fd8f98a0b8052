// Tests for the Parameters dock (widgets/workbench/parameter_inspector.h) in the workbench
// (offscreen): it lists every registry parameter of learn (against the registry), a live change
// reaches the simulation at once while a reset-only one waits for Apply, a refused value
// leaves the simulation untouched, and Save as scenario writes a file the headless run reads
// back as the workbench's run (the same settings, the same trajectory); a study started from
// the window writes the command line's study.csv, and a cancelled one stops, resumable.
#include <QComboBox>
#include <QLabel>
#include <QProcess>
#include <QSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include "lab/registry/live_params.h"
#include "lab/registry/registry.h"
#include "lab/registry/scenario.h"
#include "lab/runners/learning_experiments.h"
#include "tests/widgets/widget_test_util.h"
#include "widgets/workbench/compare_panel.h"
#include "widgets/plots/time_series_plot.h"
#include <QDockWidget>
#include <QScrollBar>
#include <qwt_legend.h>
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/parameter_inspector.h"
#include "widgets/workbench/study_dialog.h"

using namespace hexafly;

namespace {

struct Seen {
    double period = 0, friction = 0, phi2 = 0;
    bool strict = false, box = false;
    Eigen::Vector3d body = Eigen::Vector3d::Zero();
};

// What the running simulation holds, read between two steps on its own thread.
Seen probe(MainWindow& w, int steps = 1) {
    auto seen = std::make_shared<Seen>();
    auto done = std::make_shared<std::atomic<bool>>(false);
    w.worker().send(cmd::Custom{"probe", [seen, done](Simulation& s, LearningSession& l) {
                                    seen->period = s.controller().stepPeriod();
                                    seen->friction = s.config().world.contact.friction;
                                    seen->phi2 = s.controller().phases().phi2;
                                    seen->strict = l.map().params().strictImprovement;
                                    seen->box = l.phaseBox().enabled;
                                    seen->body = s.snapshot().body.xyz;
                                    *done = true;
                                }});
    w.worker().stepOnce(steps);
    if (!testing::waitFor([&] { return done->load(); }))
        qFatal("the probe did not run");
    return *seen;
}

}  // namespace

class TstParameterInspector : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void everyParameterOfTheRegistryIsListedAndFound() {
        ParameterInspector inspector;
        int expected = 0;
        for (const ExperimentParam& p : experimentParams()) {
            if (!paramAppliesTo(p, ExperimentKind::Learn) || p.info.name == "model")
                continue;
            ++expected;
            QVERIFY2(inspector.findChild<QWidget*>(QString::fromStdString("param:" + p.info.name)),
                     p.info.name.c_str());
        }
        QVERIFY(expected > 60);
        QCOMPARE(inspector.visibleCount(), expected);
        int friction = 0;
        for (const ExperimentParam& p : experimentParams())
            if (paramAppliesTo(p, ExperimentKind::Learn) && p.info.name != "model" &&
                (QString::fromStdString(p.info.name).contains("friction", Qt::CaseInsensitive) ||
                 QString::fromStdString(p.info.description).contains("friction", Qt::CaseInsensitive)))
                ++friction;
        inspector.setFilter("Friction");
        QVERIFY(friction >= 4);
        QCOMPARE(inspector.visibleCount(), friction);
        inspector.setFilter("");
        QCOMPARE(inspector.visibleCount(), expected);
        // Every live parameter is one the inspector lists.
        for (const std::string& n : liveParamNames())
            QVERIFY(inspector.findChild<QWidget*>(QString::fromStdString("param:" + n)));
    }

    void aLiveChangeGoesAtOnceAndTheRestWaitsForApply() {
        MainWindow w(learningSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        ParameterInspector& in = w.inspector();
        const Seen before = probe(w);
        QVERIFY(in.edit("controller.step_period_s", 1.2));
        QVERIFY(in.edit("physics.friction", 0.8));
        QVERIFY(in.edit("learning.gate", "paper"));
        QCOMPARE(in.pendingCount(), 2);
        const Seen live = probe(w);
        QCOMPARE(live.period, 1.2);
        QCOMPARE(live.friction, before.friction);
        QCOMPARE(live.strict, before.strict);
        auto* apply = w.findChild<QPushButton*>("parameterApply");
        QVERIFY(apply && apply->isEnabled());
        QVERIFY(apply->text().contains("2 changes"));
        apply->click();
        QCOMPARE(in.pendingCount(), 0);
        const Seen applied = probe(w);
        QCOMPARE(applied.friction, 0.8);
        QVERIFY(!applied.strict);
        QCOMPARE(applied.period, 1.2);  // the live value is kept by the rebuild
        // Back to the model's value, one by one and all at once.
        QVERIFY(w.findChild<QPushButton*>("reset:physics.friction")->isEnabled());
        in.resetToDefault("physics.friction");
        QVERIFY(!w.findChild<QPushButton*>("reset:physics.friction")->isEnabled());
        in.resetAllToDefaults();
        QCOMPARE(probe(w).period, 1.5);                 // a live parameter goes back at once
        QCOMPARE(in.changed().size(), std::size_t(1));  // only the model
        // A gait is live and moves the phases the inspector shows.
        QVERIFY(in.edit("controller.gait", "G3"));
        QCOMPARE(probe(w).phi2, gaitPhases(Gait::G3).phi2);
        QCOMPARE(in.spec().sim.controller.phases.phi2, gaitPhases(Gait::G3).phi2);
        QCOMPARE(w.controls().phases().phi2, gaitPhases(Gait::G3).phi2);  // the Controls follow
        QVERIFY(in.edit("controller.step_period_s", 1.8));
        QCOMPARE(w.controls().stepPeriodS(), 1.8);
        // k may be null (the registry's meaning: 1.3 x k_min): an empty field saying so, typed
        // into live, and emptied back to null.
        auto* k = w.findChild<QLineEdit*>("param:controller.k");
        QVERIFY(k && k->text().isEmpty());
        QCOMPARE(k->placeholderText(), QString::fromStdString(paramInfo("controller.k").nullMeaning));
        const auto type = [k](const QString& text) {
            k->selectAll();
            QTest::keyClicks(k, text);
            if (text.isEmpty())
                QTest::keyClick(k, Qt::Key_Delete);
            QTest::keyClick(k, Qt::Key_Return);
        };
        type("2.5");
        QCOMPARE(in.spec().sim.controller.k.value_or(0.0), 2.5);
        type("");
        QVERIFY(!in.spec().sim.controller.k.has_value());
        QVERIFY(k->text().isEmpty());
    }

    void aRefusedValueIsRefusedInPlaceAndNothingChanges() {
        MainWindow w(learningSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        ParameterInspector& in = w.inspector();
        const Seen before = probe(w);
        std::string why;
        QVERIFY(!in.edit("physics.friction", 50.0, &why));
        QVERIFY2(why.find("physics.friction") != std::string::npos, why.c_str());
        QVERIFY(!in.edit("controller.step_period_s", 0.1, &why));
        auto* field = w.findChild<QLineEdit*>("param:physics.friction");
        QVERIFY(field);
        field->setText("slippery");
        field->setModified(true);
        Q_EMIT field->editingFinished();
        auto* message = w.findChild<QLabel*>("parameterMessage");
        QVERIFY(message && !message->isHidden());
        QVERIFY(message->text().contains("physics.friction"));
        QCOMPARE(field->text(), QString("1"));  // the field shows the value in force again
        QCOMPARE(in.pendingCount(), 0);
        const Seen after = probe(w);
        QCOMPARE(after.period, before.period);
        QCOMPARE(after.friction, before.friction);
    }

    void aSavedScenarioIsTheWorkbenchsRunHeadless() {
        MainWindow w(learningSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        ParameterInspector& in = w.inspector();
        QVERIFY(in.edit("seed", 9));
        QVERIFY(in.edit("physics.friction", 0.8));
        QVERIFY(in.edit("learning.gate", "paper"));
        QVERIFY(in.edit("controller.phases_deg", nlohmann::json::array({250.0, 200.0})));
        QVERIFY(in.edit("learning.phase_box", nlohmann::json{{"phi2", {200.0, 300.0}}, {"phi3", {100.0, 250.0}}}));
        w.findChild<QPushButton*>("parameterApply")->click();
        QTemporaryDir dir;
        const QString file = dir.filePath("saved.json");
        w.saveScenarioFile(file);
        const Scenario sc = loadScenario(file.toStdString());
        QCOMPARE(QString::fromStdString(settingsOf(sc.spec).dump()),
                 QString::fromStdString(settingsOf(w.worker().spec()).dump()));
        // The same run: the workbench's simulation and the scenario's, stepped alike.
        probe(w, 300);
        const Seen wb = probe(w);  // (a probe reads before the steps it asks for)
        Simulation sim(sc.spec.sim, sc.spec.seed);
        const auto session = makeLearningSession(sc.spec, sim);
        session->setMode(LearningSession::Mode::Off);  // (the workbench opens with the map off)
        for (int i = 0; i < 300; ++i) {
            sim.step();
            session->afterStep();
        }
        QCOMPARE(wb.body.x(), sim.snapshot().body.xyz.x());
        QCOMPARE(wb.body.y(), sim.snapshot().body.xyz.y());
        QVERIFY(wb.box);
        // Opening it fills the inspector with its values.
        MainWindow other(learningSimulationConfig(), 1, false);
        other.worker().setPaused(true);
        other.openScenarioFile(file);
        QCOMPARE(QString::fromStdString(settingsOf(other.inspector().spec()).dump()),
                 QString::fromStdString(settingsOf(in.spec()).dump()));
        QCOMPARE(other.inspector().changed().at("physics.friction"), nlohmann::json(0.8));
    }

    void aStudyFromTheWindowIsTheCommandLinesStudy() {
        MainWindow w(learningSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        QVERIFY(w.inspector().edit("duration_s", 8.0));
        QVERIFY(w.inspector().edit("physics.friction", 0.9));
        StudyDialog& d = w.studyDialog();
        QTemporaryDir dir;
        d.findChild<QComboBox*>("studyExperiment")->setCurrentText("learn");
        d.findChild<QLineEdit*>("studySeeds")->setText("1-2");
        d.findChild<QComboBox*>("studyParam0")->setCurrentText("learning.gate");
        d.findChild<QLineEdit*>("studyValues0")->setText("strict,paper");
        d.findChild<QSpinBox*>("studyThreads")->setValue(2);
        d.findChild<QLineEdit*>("studyFolder")->setText(dir.filePath("gui"));
        QString ended;
        bool finished = false;
        d.onEnded = [&](const QString& folder, bool ok) {
            ended = folder;
            finished = ok;
        };
        QVERIFY(d.run());
        QVERIFY(!d.run());  // (one at a time)
        QTRY_VERIFY_WITH_TIMEOUT(!ended.isEmpty(), 240000);
        QVERIFY(finished);
        QProcess cli;
        cli.start(HEXAFLY_PROGRAM, {"--headless", "study", "learn", "--seeds", "1-2", "--set", "duration_s=8", "--set",
                                    "physics.friction=0.9", "--vary", "learning.gate=strict,paper", "--threads", "2",
                                    "--quiet", "--out", dir.filePath("cli")});
        QVERIFY(cli.waitForFinished(240000));
        QCOMPARE(cli.exitCode(), 0);
        QFile a(dir.filePath("gui/study.csv")), b(dir.filePath("cli/study.csv"));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(a.readAll(), b.readAll());
        // A folder that holds results is refused, as the command line refuses it.
        d.findChild<QLineEdit*>("studyFolder")->setText(dir.filePath("cli"));
        QVERIFY(!d.run());
        QVERIFY(d.findChild<QLabel*>("studyStatus")->text().contains("holds the results"));
        // Cancelled: it stops, and its folder is an unfinished study (--resume finishes it).
        d.findChild<QLineEdit*>("studySeeds")->setText("1-4");
        d.findChild<QSpinBox*>("studyThreads")->setValue(1);
        d.findChild<QLineEdit*>("studyFolder")->setText(dir.filePath("cancelled"));
        ended.clear();
        QVERIFY(d.run());
        d.cancel();
        QTRY_VERIFY_WITH_TIMEOUT(!ended.isEmpty(), 60000);
        QVERIFY(!finished);
        QVERIFY(QFileInfo::exists(dir.filePath("cancelled/study.json")));
        QVERIFY(!QFileInfo::exists(dir.filePath("cancelled/study.csv")));
        // A bad field says which, and nothing starts.
        d.findChild<QLineEdit*>("studySeeds")->setText("5-1");
        d.findChild<QLineEdit*>("studyFolder")->setText(dir.filePath("bad"));
        QVERIFY(!d.run());
        QVERIFY(d.findChild<QLabel*>("studyStatus")->text().contains("seeds"));
        QVERIFY(!QFileInfo::exists(dir.filePath("bad")));
    }

    // When a study from the window ends, the window opens its folder: its first run replayed,
    // compared with the study's bands.
    void aFinishedStudyOpensWithItsBands() {
        MainWindow w(learningSimulationConfig(), 1, false);
        w.worker().setPaused(true);
        QVERIFY(w.inspector().edit("duration_s", 10.0));
        StudyDialog& d = w.studyDialog();
        QTemporaryDir dir;
        d.findChild<QLineEdit*>("studySeeds")->setText("1-2");
        d.findChild<QComboBox*>("studyParam0")->setCurrentText("learning.gate");
        d.findChild<QLineEdit*>("studyValues0")->setText("strict,paper");
        d.findChild<QLineEdit*>("studyFolder")->setText(dir.filePath("s"));
        QVERIFY(d.run());
        QTRY_VERIFY_WITH_TIMEOUT(w.replaying(), 240000);
        QTRY_VERIFY_WITH_TIMEOUT(w.comparePanel()->entries() >= 3, 20000);  // the run and a band per condition
        // At 1280 x 800 the bands' long names are read whole: no legend scrolls sideways.
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        for (QWidget* p = w.comparePanel(); p; p = p->parentWidget())
            if (auto* dock = qobject_cast<QDockWidget*>(p))
                dock->raise();
        QTest::qWait(100);
        for (TimeSeriesPlot* plot : {w.comparePanel()->speedPlot(), w.comparePanel()->phasePlot()}) {
            auto* legend = qobject_cast<QwtLegend*>(plot->legend());
            QVERIFY(legend && legend->isVisible());
            QCOMPARE(legend->horizontalScrollBar()->maximum(), 0);
        }
    }
};

QTEST_MAIN(TstParameterInspector)
#include "tst_parameter_inspector.moc"
