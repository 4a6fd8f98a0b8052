// MainWindow's recordings: the live run recorded (File ▸ Record run…), and replay mode, in
// which a recording (or a result folder holding one) opened from the command line, the File
// menu or a drop drives the 3D view and every plot from the timeline.
#include "workbench/main_window.h"

#include <QApplication>
#include <QDateTime>
#include <QDockWidget>
#include <QPointer>
#include <QStatusBar>
#include <QToolBar>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QSignalBlocker>
#include <QCheckBox>
#include <QAction>
#include <QTimer>
#include <QUrl>

#include <osg/Group>

#include "hexapod.h"
#include "scene/osg_view_widget.h"
#include "scene/robot_scene.h"
#include "experiments/study.h"
#include "workbench/compare_panel.h"
#include "workbench/control_panel.h"
#include "workbench/plot_docks.h"
#include "workbench/replay.h"
#include "workbench/timeline_bar.h"

namespace hexafly {

void MainWindow::buildTimeline() {
    m_timeline = new TimelineBar;
    m_timeline->onSeek = [this](std::size_t f) { showReplayFrame(f); };
    m_timeline->onLeave = [this] { leaveReplay(); };
    m_timelineBar = new QToolBar("Timeline", this);
    m_timelineBar->setObjectName("timelineToolbar");
    m_timelineBar->setMovable(false);
    m_timelineBar->addWidget(m_timeline);
    addToolBar(Qt::BottomToolBarArea, m_timelineBar);
    m_timelineBar->hide();  // replay mode only
    m_compare = new ComparePanel;
    m_compareDock = new QDockWidget("Compare", this);
    m_compareDock->setObjectName("compareDock");
    m_compareDock->setWidget(m_compare);
    addDockWidget(Qt::RightDockWidgetArea, m_compareDock);
    m_compareDock->hide();  // replay mode only
}

void MainWindow::toggleRunRecording(bool on) {
    if (!on) {
        stopRunRecording();
        return;
    }
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
    const QString f =
        QFileDialog::getSaveFileName(this, "Record run", "run-" + stamp + ".hxrec", "hexafly recording (*.hxrec)");
    if (f.isEmpty()) {
        const QSignalBlocker block(m_recordRun);
        m_recordRun->setChecked(false);
        return;
    }
    startRunRecording(f);
}

void MainWindow::startRunRecording(const QString& file) {
    m_worker->startRecording(file.toStdString(), 50.0);
    const QSignalBlocker block(m_recordRun);
    m_recordRun->setChecked(true);
    statusBar()->showMessage("recording the run into " + file, 5000);
}

void MainWindow::stopRunRecording() {
    {
        const QSignalBlocker block(m_recordRun);
        m_recordRun->setChecked(false);
    }
    QPointer<MainWindow> self(this);
    m_worker->stopRecording([self](const std::string& error) {  // worker thread
        QMetaObject::invokeMethod(qApp, [self, error] {
            if (!self)
                return;
            if (error.empty())
                self->statusBar()->showMessage("recording saved (File ▸ Open recording… replays it)", 8000);
            else
                self->warn("Record run", QString::fromStdString(error));
        });
    });
}

void MainWindow::replayLiveHistory() {
    if (m_replay)
        return;
    m_play->setChecked(false);  // pauses the simulation
    QPointer<MainWindow> self(this);
    m_worker->flushHistory([self](const std::string& path) {  // worker thread
        QMetaObject::invokeMethod(qApp, [self, path] {
            if (!self || self->m_replay)
                return;
            if (path.empty()) {
                self->statusBar()->showMessage("no live history to scrub back through", 5000);
                return;
            }
            try {
                self->openRecording(QString::fromStdString(path));
                self->setWindowTitle("hexafly — scrubbing back through the live run");
            } catch (const std::exception& e) {
                self->statusBar()->showMessage(QString("cannot scrub back: ") + e.what(), 8000);
            }
        });
    });
}

namespace {
// A study folder opens its first finished run's recording (the study is then compared).
std::filesystem::path recordingToOpen(const std::filesystem::path& p) {
    if (!std::filesystem::exists(p / "study.json"))
        return p;
    const StudyDefinition def = readStudyPlan(p).definition;
    for (std::size_t k = 0; k < def.runCount(); ++k) {
        const std::filesystem::path run = p / def.runFolder(k);
        std::error_code ec;
        for (const auto& e : std::filesystem::directory_iterator(run, ec))
            if (e.path().extension() == ".hxrec")
                return e.path();
    }
    throw RecordingFileError(p.string() + ": no run of the study has a recording yet");
}
}  // namespace

void MainWindow::openRecording(const QString& fileOrFolder, double atS) {
    const std::filesystem::path given = fileOrFolder.toStdString();
    auto replay = std::make_unique<Replay>(Recording::open(recordingToOpen(given)));
    const Recording& r = replay->recording();
    if (r.frames() == 0)
        throw RecordingFileError(r.file().string() + ": the recording holds no frame" +
                                 (r.truncated().empty() ? std::string() : " (" + r.truncated() + ")"));
    m_worker->setPaused(true);
    m_replay = std::move(replay);
    rebuildScene(r.robot(), r.arena(), r.sensors());
    std::vector<double> times(r.frames());
    for (std::size_t f = 0; f < times.size(); ++f)
        times[f] = r.time(f);
    m_timelineBar->show();
    m_panel->setEnabled(false);  // the live simulation's controls
    const std::size_t start = atS < 0 ? r.frames() - 1 : r.frameAt(atS);
    m_compare->clear();
    m_compare->addRecording(r);
    if (std::filesystem::exists(given / "study.json"))
        m_compare->addStudy(given);
    m_compareDock->show();
    m_timeline->setTimeline(std::move(times), r.events(), QString::fromStdString(r.title()), start);
    setWindowTitle("hexafly — replay of " + QString::fromStdString(r.file().string()));
}

void MainWindow::leaveReplay() {
    if (!m_replay)
        return;
    m_replay.reset();
    m_timelineBar->hide();
    m_compare->clear();
    m_compareDock->hide();
    m_panel->setEnabled(true);
    clearBuffers();
    m_haveSnapshot = false;
    rebuildScene(m_worker->config());
    {
        const QSignalBlocker block(m_play);
        m_play->setChecked(false);
        m_play->setText("Play");
    }
    setWindowTitle("hexafly — CNN-CPG hexapod workbench");
}

void MainWindow::showReplayFrame(std::size_t frame) {
    if (!m_replay)
        return;
    m_replay->show(frame, m_panel->bufferS(), kMaxLearned, &m_samples, &m_learned, &m_last);
    m_haveSnapshot = true;
    m_docks->drawLearned(m_learned);
    drawSamples();
    if (m_compareDock->isVisible())
        m_compare->setTime(m_last.time);
    updateStatus();
    if (m_view && m_scene) {
        follow();
        m_view->update();
    }
    if (!m_timeline->playing() && m_play->isChecked()) {  // played to the end
        const QSignalBlocker block(m_play);
        m_play->setChecked(false);
        m_play->setText("Play");
    }
}

void MainWindow::compareWith(const QString& path) {
    if (!m_replay)
        throw std::runtime_error("open a recording first (File ▸ Open recording…): runs are compared with the one "
                                 "replayed");
    const std::filesystem::path p = path.toStdString();
    if (std::filesystem::exists(p / "study.json")) {
        if (m_compare->addStudy(p) == 0)
            throw RecordingFileError(p.string() + ": the study has no finished run to draw");
    } else {
        m_compare->addRecording(Recording::open(p));
    }
    m_compareDock->show();
    m_compareDock->raise();
}

void MainWindow::compareDialog(bool folder) {
    const QString f = folder ? QFileDialog::getExistingDirectory(this, "Compare with result or study folder")
                             : QFileDialog::getOpenFileName(this, "Compare with recording", QString(),
                                                            "hexafly recording (*.hxrec);;All files (*)");
    if (f.isEmpty())
        return;
    try {
        compareWith(f);
    } catch (const std::exception& e) {
        warn("Compare", e.what());
    }
}

double MainWindow::stepPeriodS() const {
    return m_replay ? m_replay->recording().stepPeriodS() : m_worker->config().controller.stepPeriodS;
}

void MainWindow::openRecordingDialog(bool folder) {
    const QString f = folder ? QFileDialog::getExistingDirectory(this, "Open result folder")
                             : QFileDialog::getOpenFileName(this, "Open recording", QString(),
                                                            "hexafly recording (*.hxrec);;All files (*)");
    if (!f.isEmpty())
        openPath(f);
}

void MainWindow::openPath(const QString& path) {
    try {
        if (QFileInfo(path).suffix() == "json")
            openScenarioFile(path);
        else
            openRecording(path);
    } catch (const std::exception& e) {
        warn("Open", e.what());
    }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasUrls() && !e->mimeData()->urls().isEmpty() && e->mimeData()->urls().front().isLocalFile())
        e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
    const QList<QUrl> urls = e->mimeData()->urls();
    if (urls.isEmpty())
        return;
    e->acceptProposedAction();
    const QString path = urls.front().toLocalFile();
    // Not inside the drop: a dialog's event loop must not run in the drag-and-drop handler.
    QTimer::singleShot(0, this, [this, path] { openPath(path); });
}

}  // namespace hexafly
