// MainWindow's recordings: the live run recorded (File ▸ Record run…), and replay mode, in
// which a recording (or a result folder holding one) opened from the command line, the File
// menu or a drop drives the 3D view and every plot from the timeline.
#include <QAction>
#include <QApplication>
#include <QDateTime>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMimeData>
#include <QPointer>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QTimer>
#include <QUrl>

#include "widgets/scene/osg_view_widget.h"
#include "widgets/scene/robot_scene.h"
#include "widgets/workbench/background_reader.h"
#include "widgets/workbench/control_panel.h"
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/map_prelearner.h"
#include "widgets/workbench/plot_docks.h"
#include "widgets/workbench/replay.h"
#include "widgets/workbench/replay_mode.h"
#include "widgets/workbench/timeline_bar.h"

namespace hexafly {

void MainWindow::buildReplayMode() {
    m_replayMode = std::make_unique<ReplayMode>(this);
    m_replayMode->onEnter = [this](const Recording& r) {
        m_preLearner->cancel();  // its answer would restart the live run under the replay
        m_worker->setPaused(true);
        rebuildScene(r.robot(), r.arena(), r.sensors());
        m_panel->setEnabled(false);  // the live simulation's controls
        setWindowTitle("hexafly — replay of " + QString::fromStdString(r.file().string()));
    };
    m_replayMode->onFrame = [this](std::size_t f) { showReplayFrame(f); };
    m_replayMode->onLeave = [this] { leaveReplay(); };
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
    if (replay())
        return;
    m_play->setChecked(false);  // pauses the simulation
    QPointer<MainWindow> self(this);
    m_worker->flushHistory([self](const std::string& path) {  // worker thread
        QMetaObject::invokeMethod(qApp, [self, path] {
            if (!self || self->replay())
                return;
            if (path.empty()) {
                self->statusBar()->showMessage("no live history to scrub back through", 5000);
                return;
            }
            self->openInBackground(QString::fromStdString(path), -1, [self] {
                if (self)
                    self->setWindowTitle("hexafly — scrubbing back through the live run");
            });
        });
    });
}

void MainWindow::openRecording(const QString& fileOrFolder, double atS) {
    m_replayMode->open(fileOrFolder.toStdString(), atS);
}

void MainWindow::openInBackground(const QString& fileOrFolder, double atS, std::function<void()> shown) {
    const std::uint64_t request = ++m_openRequests;
    const std::filesystem::path path = fileOrFolder.toStdString();
    statusBar()->showMessage("reading " + fileOrFolder + " …");
    m_reader->read<ReplayMode::Loaded>(
        [path] { return ReplayMode::load(path); }, this,
        [this, request, atS, fileOrFolder, shown](std::shared_ptr<ReplayMode::Loaded> loaded, const QString& error) {
            if (request != m_openRequests)
                return;  // a later open superseded this one
            statusBar()->clearMessage();
            if (!loaded) {
                warn("Open", error);
                return;
            }
            try {
                m_replayMode->show(std::move(*loaded), atS);
            } catch (const std::exception& e) {
                warn("Open", fileOrFolder + ": " + e.what());
                return;
            }
            if (shown)
                shown();
        });
}

void MainWindow::compareInBackground(const QString& path) {
    if (QFileInfo::exists(path + "/study.json")) {  // a study's bands: its summaries, read now
        try {
            compareWith(path);
        } catch (const std::exception& e) {
            warn("Compare", e.what());
        }
        return;
    }
    statusBar()->showMessage("reading " + path + " …");
    const std::filesystem::path p = path.toStdString();
    m_reader->read<Recording>([p] { return Recording::open(p); }, this,
                              [this](std::shared_ptr<Recording> r, const QString& error) {
                                  statusBar()->clearMessage();
                                  try {
                                      if (!r)
                                          throw std::runtime_error(error.toStdString());
                                      m_replayMode->compareWith(*r);
                                  } catch (const std::exception& e) {
                                      warn("Compare", e.what());
                                  }
                              });
}

void MainWindow::leaveReplay() {
    if (!replay())
        return;
    m_replayMode->close();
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
    if (!replay())
        return;
    replay()->show(frame, m_panel->bufferS(), kMaxLearned, &m_samples, &m_learned, &m_last);
    m_haveSnapshot = true;
    m_docks->drawLearned(m_learned);
    drawSamples();
    m_replayMode->showTime(m_last.time);
    updateStatus();
    if (m_view && m_scene) {
        follow();
        showSnapshotInView();
    }
    if (!timeline()->playing() && m_play->isChecked()) {  // played to the end
        const QSignalBlocker block(m_play);
        m_play->setChecked(false);
        m_play->setText("Play");
    }
}

void MainWindow::compareWith(const QString& path) {
    m_replayMode->compareWith(path.toStdString());
}

void MainWindow::compareDialog(bool folder) {
    const QString f = folder ? QFileDialog::getExistingDirectory(this, "Compare with result or study folder")
                             : QFileDialog::getOpenFileName(this, "Compare with recording", QString(),
                                                            "hexafly recording (*.hxrec);;All files (*)");
    if (!f.isEmpty())
        compareInBackground(f);
}

double MainWindow::stepPeriodS() const {
    return replay() ? replay()->recording().stepPeriodS() : m_worker->config().controller.stepPeriodS;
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
            openInBackground(path);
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
