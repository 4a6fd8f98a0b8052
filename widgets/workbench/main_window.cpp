#include "widgets/workbench/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QElapsedTimer>
#include <QLabel>
#include <QMessageBox>
#include <QGuiApplication>
#include <QScreen>
#include <QSettings>
#include <QShowEvent>
#include <QStatusBar>
#include <QTimer>

#include "lab/runners/run_experiment.h"
#include "widgets/scene/osg_view_widget.h"
#include "widgets/scene/robot_scene.h"
#include "widgets/workbench/background_reader.h"
#include "widgets/workbench/background_writer.h"
#include "widgets/workbench/exports.h"
#include "widgets/workbench/file_dialog_warmup.h"
#include "widgets/workbench/map_prelearner.h"
#include "widgets/workbench/parameter_inspector.h"
#include "widgets/workbench/plot_docks.h"
#include "widgets/workbench/replay.h"
#include "widgets/workbench/replay_mode.h"
#include "widgets/workbench/stability_bound_label.h"
#include "widgets/workbench/timeline_bar.h"
#include "widgets/workbench/video_recorder.h"
#include "widgets/workbench/workbench_controller.h"

namespace hexafly {

MainWindow::MainWindow(const SimulationConfig& config, std::uint64_t seed, bool glAvailable)
    : m_worker(std::make_unique<SimWorker>(config, seed)),
      m_controller(std::make_unique<WorkbenchController>(*m_worker, seed, this)),
      m_writer(std::make_unique<BackgroundWriter>()), m_reader(std::make_unique<BackgroundReader>()),
      m_preLearner(std::make_unique<MapPreLearner>(this)), m_clock(std::make_unique<QElapsedTimer>()) {
    setWindowTitle("hexafly — CNN-CPG hexapod workbench");
    warmUpFileDialogs();
    m_clock->start();
    if (glAvailable)
        buildView(config);
    else {
        auto* placeholder = new QLabel("3D view unavailable: no OpenGL context on this display.\n"
                                       "The simulation, plots and controls work as usual.");
        placeholder->setAlignment(Qt::AlignCenter);
        placeholder->setMinimumSize(480, 320);
        setCentralWidget(placeholder);
    }
    m_video = std::make_unique<VideoRecorder>(m_view, *m_writer);
    m_panel = new ControlPanel(config);
    m_panel->onIntent = [this](const ControlIntent& i) { handleIntent(i); };
    addAction(m_panel->cycleLearningAction());
    buildActions();
    m_docks = std::make_unique<PlotDocks>(this, m_viewMenu, m_panel);
    buildInspector();
    buildReplayMode();
    setAcceptDrops(true);
    m_status = new QLabel;
    m_status->setObjectName("statusLine");
    // A normal item, not a permanent one: a transient message ("saved the Motor Map to …")
    // takes its place for its timeout. (As a permanent item spanning the bar it left the
    // message no room: QStatusBar draws messages left of the first permanent widget.)
    statusBar()->addWidget(m_status, 1);
    QSettings settings("hexafly", "workbench");
    // A layout saved on a larger screen is not restored on a smaller one: squeezed into it, its
    // docks clipped their plots; the default layout fits.
    const QSize savedOn = settings.value("screen").toSize();
    const QScreen* screen = QGuiApplication::primaryScreen();
    const QSize here = screen ? screen->availableGeometry().size() : QSize();
    if (!savedOn.isValid() || !here.isValid() ||
        (savedOn.width() <= here.width() && savedOn.height() <= here.height())) {
        restoreGeometry(settings.value("geometry").toByteArray());
        m_layoutRestored = restoreState(settings.value("state").toByteArray());
    }
    auto* timer = new QTimer(this);
    timer->setObjectName("refreshTimer");  // (named: a profiler or the GUI monkey can tell timers apart)
    timer->setInterval(40);  // 25 Hz: the plots redraw at the GUI's rate from buffered samples, never per step
    connect(timer, &QTimer::timeout, this, [this] { refresh(); });
    timer->start();
    m_play->setChecked(true);  // the workbench opens running; Space pauses
}

const Replay* MainWindow::replay() const {
    return m_replayMode ? m_replayMode->current() : nullptr;
}

TimelineBar* MainWindow::timeline() const {
    return m_replayMode->timeline();
}

ComparePanel* MainWindow::comparePanel() const {
    return m_replayMode->compare();
}

MainWindow::~MainWindow() {
    m_video->stop();
    m_worker.reset();
    m_writer->waitIdle();
}

void MainWindow::showEvent(QShowEvent* e) {
    QMainWindow::showEvent(e);
    if (!m_layoutRestored && !m_sized) {  // dock sizes only take once the window has its size
        m_sized = true;
        QTimer::singleShot(0, this, [this] { m_docks->size(false); });
    }
}

void MainWindow::closeEvent(QCloseEvent* e) {
    QSettings settings("hexafly", "workbench");
    settings.setValue("geometry", saveGeometry());
    settings.setValue("state", saveState());
    if (const QScreen* screen = QGuiApplication::primaryScreen())
        settings.setValue("screen", screen->availableGeometry().size());
    QMainWindow::closeEvent(e);
}

void MainWindow::arrangePlots(bool tiled) {
    m_docks->arrange(tiled);
}

void MainWindow::handleIntent(const ControlIntent& i) {
    if (std::holds_alternative<intent::CouplingGain>(i))
        updateStatus();  // the bound's warning
    if (const auto* l = std::get_if<intent::Learning>(&i);
        l && l->mode != (m_preLearner->forFrozenTest() ? LearningSession::Mode::Frozen : LearningSession::Mode::On))
        m_preLearner->cancel();  // the user chose another mode than the test the map is learned for
    showInInspector(i);
    if (!m_controller->handle(i, m_panel->phases()))
        return;
    m_preLearner->cancel();  // the simulation was rebuilt as the user set it
    clearBuffers();          // the simulation was rebuilt
    rebuildScene(m_worker->config());
    m_inspector->showSpec(m_worker->spec());  // (a model's values, the arena's obstacles)
}

void MainWindow::clearBuffers() {
    m_samples.clear();
    m_learned.clear();
}

// The scenario's spec, as the headless run builds it, rebuilds the simulation and its session.
void MainWindow::openScenarioFile(const QString& file) {
    const WorkbenchController::Opened o = WorkbenchController::readScenario(file);  // throws: nothing changed
    leaveReplay();
    clearBuffers();
    m_panel->showSpec(o.scenario.spec, o.mode);
    m_inspector->showSpec(o.scenario.spec);
    m_preLearner->cancel();
    m_controller->applyScenario(o, m_panel->learning());
    rebuildScene(o.scenario.spec.sim);
    if (learnsMapFirst(o.scenario.spec))
        learnScenarioMap(o);
    updateStatus();
    setWindowTitle("hexafly — " + QString::fromStdString(o.scenario.name));
}

void MainWindow::learnScenarioMap(const WorkbenchController::Opened& o) {
    m_play->setChecked(false);  // not a step with a fresh map
    m_preLearner->start(o.scenario.spec, [this, o](const QString& mapFile, const QString& error) {
        if (mapFile.isEmpty()) {
            warn("Open scenario", "the scenario's Motor Map could not be learned: " + error);
            return;
        }
        WorkbenchController::Opened withMap = o;
        withMap.scenario.spec.mapFile = mapFile.toStdString();
        clearBuffers();
        m_controller->applyScenario(withMap, m_panel->learning());
        m_play->setChecked(true);
        statusBar()->showMessage("the scenario's map is learned (" + mapFile +
                                     "); the scenario's test runs with it (File ▸ Save Motor Map keeps it)",
                                 10000);
    });
}

QStringList MainWindow::exportAllPlots(const QString& dir) const {
    return exportNow(exportJobs(m_docks->plots(), m_samples, dir), dir);
}

void MainWindow::refresh() {
    const double t0 = double(m_clock->nsecsElapsed()) * 1e-6;
    refreshContents();
    if (m_refreshDurations.size() < 100000)
        m_refreshDurations.push_back(double(m_clock->nsecsElapsed()) * 1e-6 - t0);
}

void MainWindow::refreshContents() {
    if (replay()) {  // the timeline drives every view; the live simulation is paused
        updateStatus();
        return;
    }
    std::vector<SimSample> fresh;
    m_worker->drainSamples(&fresh);
    std::vector<LearnSample> learned;
    m_worker->drainLearning(&learned);
    for (LearnSample& l : learned)
        m_learned.push_back(std::move(l));
    while (m_learned.size() > kMaxLearned)
        m_learned.pop_front();
    if (!learned.empty())
        m_docks->drawLearned(m_learned);
    for (const SimSample& s : fresh)
        m_samples.push_back(s);
    while (!m_samples.empty() && m_samples.back().t - m_samples.front().t > m_panel->bufferS())
        m_samples.pop_front();
    takeLatestSnapshot();
    if (!fresh.empty())
        drawSamples();
    updateStatus();
}

void MainWindow::drawSamples() {
    const bool reference = replay() ? replay()->learning() : m_panel->learning().mode != LearningSession::Mode::Off;
    m_docks->drawSamples(m_samples, stepPeriodS(), m_last.bodyLengthMm, reference);
}

void MainWindow::takeLatestSnapshot() {
    if (replay() || !m_worker->takeSnapshot(&m_last, &m_snapshotSeen))
        return;
    m_haveSnapshot = true;
    if (m_panel->learning().mode != LearningSession::Mode::Off)  // the phases the Motor Map imposes
        m_panel->showImposedPhases({m_last.phi2, m_last.phi3});
    follow();
}

void MainWindow::updateStatus() {
    m_status->setText(statusText());
    if (!replay())
        reportNewError(m_worker->error());
}

namespace {
// For a folder a headless run was still writing when it was read: what the status line says.
QString writerNote(const std::optional<long>& writer) {
    if (!writer)
        return {};
    return QString("(still being written by %1 when read: shown read-only)   ")
        .arg(*writer > 0 ? QString("pid %1").arg(*writer) : QString("another process"));
}
}  // namespace

QString MainWindow::statusText() const {
    QString s;
    if (replay())
        s = QString("replay: %1   t = %2 s   frame %3 of %4   ")
                .arg(QString::fromStdString(replay()->recording().title()))
                .arg(m_last.time, 0, 'f', 2)
                .arg(timeline()->frame() + 1)
                .arg(timeline()->frames()) +
            writerNote(m_replayMode->writer());
    else if (m_preLearner->running())
        return QString("learning the scenario's Motor Map first, as its headless run does (%1): %2 % of %3 s "
                       "simulated (then the scenario's test runs with it)")
            .arg(m_preLearner->stage())
            .arg(100.0 * m_preLearner->fraction(), 0, 'f', 0)
            .arg(m_preLearner->durationS(), 0, 'f', 0);
    else
        s = QString("t = %1 s   RTF %2   ").arg(m_last.time, 0, 'f', 2).arg(m_worker->realTimeFactor(), 0, 'f', 1);
    s += QString("phases (%1°, %2°)").arg(m_last.phi2, 0, 'f', 0).arg(m_last.phi3, 0, 'f', 0);
    if (!replay())
        s += QString("   %1   %2").arg(m_worker->paused() ? "paused" : "running", m_panel->learningModeText());
    if (!m_learned.empty())
        s += QString(replay() ? "   iteration %1, %2 BL/s" : " (iteration %1, last speed %2 BL/s)")
                 .arg(m_learned.back().it.index)
                 .arg(m_learned.back().it.speedBlS, 0, 'f', 3);
    if (!m_last.upright)
        s += "   FALLEN";
    if (replay()) {
        if (!replay()->recording().truncated().empty())
            s += "   (recording ends early: " + QString::fromStdString(replay()->recording().truncated()) + ")";
        return s;
    }
    if (const QString w = m_panel->bound().warning(); !w.isEmpty())
        s += "   " + w;
    if (const std::string err = m_worker->error(); !err.empty())
        s += "   " + QString::fromStdString(err);
    return s;
}

// A new error of the simulation thread (a command that threw, a blow-up, a spec that did not
// build) also opens a dialog, once; non-modal, so that nothing waits on it.
void MainWindow::reportNewError(const std::string& err) {
    const std::uint64_t n = m_worker->errorCount();
    if (n == m_errorsReported || err.empty())
        return;
    m_errorsReported = n;
    if (!m_errorBox) {
        m_errorBox = new QMessageBox(QMessageBox::Warning, "Simulation", "", QMessageBox::Ok, this);
        m_errorBox->setModal(false);
    }
    m_errorBox->setText(QString::fromStdString(err));
    m_errorBox->show();
}

void MainWindow::warn(const QString& title, const QString& text) {
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

}  // namespace hexafly
