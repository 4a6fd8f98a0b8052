// MainWindow's toolbar and menus, and the dialogs behind them: each asks what it needs and
// hands it on (to the controller, the timeline, the exports, the video recorder).
#include <QAction>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>

#include "widgets/plots/figure_export.h"
#include "widgets/scene/osg_view_widget.h"
#include "widgets/workbench/background_writer.h"
#include "widgets/workbench/exports.h"
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/map_prelearner.h"
#include "widgets/workbench/parameter_inspector.h"
#include "widgets/workbench/plot_docks.h"
#include "widgets/workbench/timeline_bar.h"
#include "widgets/workbench/video_recorder.h"
#include "widgets/workbench/workbench_controller.h"

namespace hexafly {

void MainWindow::buildActions() {
    QToolBar* tb = addToolBar("Simulation");
    tb->setObjectName("simulationToolbar");
    QMenu* sim = menuBar()->addMenu("&Simulation");
    m_play = new QAction("Play", this);
    m_play->setShortcut(Qt::Key_Space);
    m_play->setShortcutContext(Qt::ApplicationShortcut);
    m_play->setCheckable(true);
    connect(m_play, &QAction::toggled, this, [this](bool on) {
        m_play->setText(on ? "Pause" : "Play");
        if (replay())
            timeline()->setPlaying(on);  // in replay, Space plays the recording
        else
            m_worker->setPaused(!on);
    });
    auto* step = new QAction("Step", this);
    step->setShortcut(QKeySequence("S"));
    step->setShortcutContext(Qt::ApplicationShortcut);
    connect(step, &QAction::triggered, this, [this] {
        if (replay())
            timeline()->seekFrame(timeline()->frame() + 1);
        else
            m_worker->stepOnce(1);
    });
    auto* reset = new QAction("Reset", this);
    reset->setShortcut(QKeySequence("Ctrl+R"));
    connect(reset, &QAction::triggered, this, [this] { resetSimulation(); });
    auto* back = new QAction("Scrub back", this);
    back->setShortcut(QKeySequence("Ctrl+B"));
    back->setToolTip("Pause and replay this run so far: scrub back through it (Back to live returns)");
    connect(back, &QAction::triggered, this, [this] { replayLiveHistory(); });
    for (QAction* a : {m_play, step, reset, back}) {
        tb->addAction(a);
        sim->addAction(a);
    }
    buildRateControl(tb, sim);
    sim->addSeparator();
    sim->addAction("Run study…", this, [this] { showStudyDialog(); })
        ->setToolTip("A study of the Parameters' settings over seeds, in the background");
    buildFileMenu();
    m_viewMenu = menuBar()->addMenu("&View");
    auto* tabbed = m_viewMenu->addAction("Tabbed plots (default layout)", this, [this] { arrangePlots(false); });
    tabbed->setShortcut(QKeySequence("Ctrl+Shift+T"));
    auto* tiled = m_viewMenu->addAction("Tile every plot", this, [this] { arrangePlots(true); });
    tiled->setShortcut(QKeySequence("Ctrl+T"));
    buildSceneMenu();
    m_viewMenu->addSeparator();  // the docks' show/hide toggles follow (added by PlotDocks)
}

void MainWindow::buildRateControl(QToolBar* tb, QMenu* sim) {
    auto* rate = new QComboBox;
    const std::pair<const char*, double> rates[] = {{"0.1×", 0.1}, {"0.25×", 0.25}, {"0.5×", 0.5}, {"1×", 1.0},
                                                    {"2×", 2.0},   {"5×", 5.0},     {"10×", 10.0}, {"max", 0.0}};
    for (const auto& [label, r] : rates)
        rate->addItem(label, r);
    rate->setCurrentIndex(3);
    rate->setToolTip("Simulation rate (simulated seconds per wall second)");
    connect(rate, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this, rate](int) { m_worker->setRate(rate->currentData().toDouble()); });
    tb->addWidget(new QLabel(" rate "));
    tb->addWidget(rate);
    auto* faster = new QAction("Faster", this);
    faster->setShortcuts({QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal)});
    faster->setShortcutContext(Qt::ApplicationShortcut);
    connect(faster, &QAction::triggered, this,
            [rate] { rate->setCurrentIndex(std::min(rate->currentIndex() + 1, rate->count() - 1)); });
    auto* slower = new QAction("Slower", this);
    slower->setShortcut(QKeySequence(Qt::Key_Minus));
    slower->setShortcutContext(Qt::ApplicationShortcut);
    connect(slower, &QAction::triggered, this,
            [rate] { rate->setCurrentIndex(std::max(rate->currentIndex() - 1, 0)); });
    sim->addAction(faster);
    sim->addAction(slower);
}

void MainWindow::buildFileMenu() {
    QMenu* file = menuBar()->addMenu("&File");
    file->addAction("Save screenshot…", this, [this] { saveScreenshotDialog(); })
        ->setShortcut(QKeySequence("Ctrl+Shift+S"));
    file->addAction("Open scenario…", this, [this] { openScenarioDialog(); })->setShortcut(QKeySequence::Open);
    file->addAction("Save as scenario…", this, [this] { saveScenarioDialog(); })
        ->setToolTip("The Parameters' settings as a scenario file that `hexafly --headless FILE` runs");
    file->addAction("Open recording…", this, [this] { openRecordingDialog(false); })
        ->setShortcut(QKeySequence("Ctrl+Shift+O"));
    file->addAction("Open result folder…", this, [this] { openRecordingDialog(true); });
    file->addAction("Compare with recording…", this, [this] { compareDialog(false); })
        ->setShortcut(QKeySequence("Ctrl+Shift+C"));
    file->addAction("Compare with result or study folder…", this, [this] { compareDialog(true); });
    m_recordRun = file->addAction("Record run…");
    m_recordRun->setCheckable(true);
    m_recordRun->setShortcut(QKeySequence("Ctrl+Alt+R"));
    m_recordRun->setToolTip("Record the live run (every body, the controller, the Motor Map) for replay");
    connect(m_recordRun, &QAction::toggled, this, [this](bool on) { toggleRunRecording(on); });
    file->addAction("Load Motor Map…", this, [this] { loadMapDialog(); });
    file->addAction("Save Motor Map…", this, [this] { saveMapDialog(); })->setShortcut(QKeySequence::Save);
    file->addSeparator();
    file->addAction("Export plots…", this, [this] { exportPlotsDialog(); })->setShortcut(QKeySequence("Ctrl+E"));
    auto* video = file->addAction("Record video of the 3D view");
    video->setCheckable(true);
    video->setShortcut(QKeySequence("Ctrl+Shift+R"));
    video->setEnabled(m_view != nullptr);
    connect(video, &QAction::toggled, this, [this](bool on) { toggleVideo(on); });
    file->addSeparator();
    file->addAction("Quit", this, [this] { close(); })->setShortcut(QKeySequence::Quit);
}

void MainWindow::resetSimulation() {
    if (m_inspector->pendingCount() > 0) {  // Reset applies what the Parameters hold back
        try {
            applyInspector();
        } catch (const std::exception& e) {
            warn("Reset", e.what());
        }
        return;
    }
    m_preLearner->cancel();  // a reset is the user's own run now
    leaveReplay();
    clearBuffers();
    m_controller->reset(m_panel->phases(), m_panel->stepPeriodS());
}

void MainWindow::openScenarioDialog() {
    const QString f = QFileDialog::getOpenFileName(this, "Open scenario", QString(), "hexafly scenario (*.json)");
    if (f.isEmpty())
        return;
    try {
        openScenarioFile(f);
    } catch (const std::exception& e) {
        warn("Open scenario", e.what());
    }
}

void MainWindow::loadMapDialog() {
    const QString f = QFileDialog::getOpenFileName(this, "Load Motor Map", QString(), "Motor Map (*.json)");
    if (f.isEmpty())
        return;
    try {
        m_controller->loadMap(f);
        m_learned.clear();
    } catch (const std::exception& e) {
        warn("Load Motor Map", e.what());
    }
}

// The worker writes the map between two steps (it owns the session) and reports back: the
// interface never waits for it; a failure is also the simulation's error (status bar, dialog).
void MainWindow::saveMapDialog() {
    const QString f = QFileDialog::getSaveFileName(this, "Save Motor Map", "map.json", "Motor Map (*.json)");
    if (f.isEmpty())
        return;
    statusBar()->showMessage("saving the Motor Map to " + f + "…");
    m_controller->saveMap(f, [this, f](const QString& error) {
        statusBar()->showMessage(error.isEmpty() ? "saved the Motor Map to " + f : "the Motor Map was not saved", 8000);
    });
}

// Writing into a folder over files already there asks first (the file dialogs ask for one file).
bool MainWindow::confirmReplacing(const QString& title, const QString& dir, const QStringList& names) {
    QStringList there;
    for (const QString& n : names)
        if (QFileInfo::exists(QDir(dir).filePath(n)))
            there << n;
    if (there.isEmpty())
        return true;
    return QMessageBox::question(this, title,
                                 QString("%1 already holds %2 of the files this writes (%3%4). Replace them?")
                                     .arg(dir)
                                     .arg(there.size())
                                     .arg(there.mid(0, 3).join(", "))
                                     .arg(there.size() > 3 ? ", ..." : "")) == QMessageBox::Yes;
}

void MainWindow::exportPlotsDialog() {
    const QString dir = QFileDialog::getExistingDirectory(this, "Export every plot (PNG, SVG, PDF, CSV) to folder");
    if (dir.isEmpty())
        return;
    std::vector<ExportJob> jobs = exportJobs(m_docks->plots(), m_samples, dir);
    QStringList names;
    for (const ExportJob& j : jobs)
        names << j.name;
    if (!confirmReplacing("Export", dir, names))
        return;
    exportInBackground(std::move(jobs), dir, *m_writer, this,
                       {[this](const QString& s) { statusBar()->showMessage(s, 8000); },
                        [this](const QString& e) { warn("Export", e); }});
}

void MainWindow::saveScreenshotDialog() {
    const QString f = QFileDialog::getSaveFileName(this, "Save screenshot", "hexafly.png", "PNG (*.png)");
    if (f.isEmpty())
        return;
    const QImage shot = grabWithView(*this, m_view);
    m_writer->write(
        f, [shot] { return pngBytes(shot); }, this,
        [this, f](const QString& error) {
            if (error.isEmpty())
                statusBar()->showMessage("saved " + f, 5000);
            else
                warn("Screenshot", error);
        });
}

void MainWindow::toggleVideo(bool on) {
    if (!on) {
        const int n = m_video->stop();
        statusBar()->showMessage(QString("recorded %1 frames to %2%3")
                                     .arg(n)
                                     .arg(m_video->folder())
                                     .arg(m_video->dropped()
                                              ? QString(" (%1 left out: encoding fell behind)").arg(m_video->dropped())
                                              : QString()),
                                 8000);
        return;
    }
    const QString dir = QFileDialog::getExistingDirectory(this, "Record the 3D view into folder");
    const QStringList frames = dir.isEmpty() ? QStringList() : QDir(dir).entryList({"frame_*.png"}, QDir::Files);
    if (!dir.isEmpty() && confirmReplacing("Record video", dir, frames))
        m_video->start(dir);
}

}  // namespace hexafly
