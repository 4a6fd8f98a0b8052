// The Parameters dock (widgets/workbench/parameter_inspector.h) in the window: live changes go
// to the simulation as typed commands, Apply rebuilds it, File ▸ Save as scenario writes the
// settings for the headless run.
#include <QDockWidget>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QStatusBar>

#include "core/io/atomic_file.h"
#include "lab/registry/live_params.h"
#include "lab/registry/scenario.h"
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/map_prelearner.h"
#include "widgets/workbench/parameter_inspector.h"
#include "widgets/workbench/plot_docks.h"
#include "widgets/workbench/study_dialog.h"

namespace hexafly {

void MainWindow::buildInspector() {
    m_inspector = new ParameterInspector;
    m_inspector->showSpec(m_worker->spec());
    auto* dock = new QDockWidget("Parameters", this);
    dock->setObjectName("parametersDock");
    dock->setWidget(m_inspector);
    addDockWidget(Qt::LeftDockWidgetArea, dock);
    if (auto* controls = findChild<QDockWidget*>("controlsDock")) {
        tabifyDockWidget(controls, dock);
        controls->raise();
    }
    m_viewMenu->addAction(dock->toggleViewAction());
    m_inspector->onLiveChange = [this](const std::string& name, const nlohmann::json& value) {
        m_worker->send(cmd::Custom{"set " + name, [name, value](Simulation& sim, LearningSession& session) {
                                       applyLiveParam(name, value, sim, session);
                                   }});
        const ControllerConfig c = m_inspector->spec().sim.controller;  // (the Controls show it too)
        if (name == "controller.gait" || name == "controller.phases_deg")
            m_panel->showPhases(c.phases);
        else if (name == "controller.step_period_s" || name == "controller.k")
            m_panel->showController(c);
    };
    m_inspector->onApply = [this] { applyInspector(); };
}

void MainWindow::applyInspector() {
    const ExperimentSpec spec = m_inspector->spec();  // (throws ParamError: the inspector says why)
    m_preLearner->cancel();
    leaveReplay();
    clearBuffers();
    const intent::Learning shown = m_panel->learning();
    m_panel->showSpec(spec, shown.mode);
    m_controller->applySpec(spec, m_panel->learning());
    rebuildScene(spec.sim);
    updateStatus();
}

void MainWindow::showInInspector(const ControlIntent& i) {
    if (const auto* p = std::get_if<intent::Phases>(&i))
        m_inspector->showLive("controller.phases_deg", {p->phases.phi2, p->phases.phi3});
    else if (const auto* s = std::get_if<intent::StepPeriod>(&i))
        m_inspector->showLive("controller.step_period_s", s->seconds);
    else if (const auto* k = std::get_if<intent::CouplingGain>(&i))
        m_inspector->showLive("controller.k", k->k);
}

StudyDialog& MainWindow::studyDialog() {
    if (!m_studyDialog) {
        m_studyDialog = new StudyDialog([this] { return m_inspector->changed(); }, this);
        m_studyDialog->onEnded = [this](const QString& folder, bool finished) {
            if (!finished) {
                statusBar()->showMessage("the study in " + folder + " stopped; --resume finishes it", 10000);
                return;
            }
            statusBar()->showMessage("the study is done: " + folder, 10000);
            openInBackground(folder);  // (its first run replayed, its bands in the Compare dock)
        };
    }
    return *m_studyDialog;
}

void MainWindow::showStudyDialog() {
    StudyDialog& d = studyDialog();
    d.show();
    d.raise();
}

void MainWindow::saveScenarioFile(const QString& file) {
    const std::string text =
        scenarioText(ExperimentKind::Learn, m_inspector->changed(), QFileInfo(file).completeBaseName().toStdString(),
                     "saved from the workbench's Parameters");
    AtomicFileWriter out(file.toStdString());
    out.stream() << text;
    out.commit();
}

void MainWindow::saveScenarioDialog() {
    // In the working folder, not the last one a dialog showed (Open scenario's is the program's
    // own scenarios, which a user's file must not join: installed, it is not theirs to write).
    QString f = QFileDialog::getSaveFileName(this, "Save as scenario", QDir::current().filePath("scenario.json"),
                                             "hexafly scenario (*.json)");
    if (f.isEmpty())
        return;
    if (!f.endsWith(".json"))
        f += ".json";
    try {
        saveScenarioFile(f);
        statusBar()->showMessage("saved the settings as " + f + " (hexafly --headless " + f + " runs them)", 8000);
    } catch (const std::exception& e) {
        warn("Save as scenario", e.what());
    }
}

}  // namespace hexafly
