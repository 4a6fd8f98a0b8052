// The workbench window: the 3D view in the centre, plots and controls in docks (layout kept
// between runs), a timeline in replay mode, a status bar. It only wires the parts together:
// the ControlPanel's intents go to the WorkbenchController, which sends the SimWorker typed
// commands; PlotDocks draw the samples; recordings, replay and compare live in
// main_window_recordings.cpp, the 3D scene in main_window_scene.cpp, the menus in
// main_window_actions.cpp.
#pragma once

#include <array>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include <QMainWindow>
#include <QStringList>

#include "widgets/scene/scene_overlays.h"
#include "widgets/workbench/control_panel.h"
#include "widgets/workbench/sim_worker.h"
#include "widgets/workbench/workbench_controller.h"

class QAction;
class QDragEnterEvent;
class QDropEvent;
class QElapsedTimer;
class QLabel;
class QMenu;
class QMessageBox;
class QToolBar;

namespace hexafly {

class BackgroundReader;
class MapPreLearner;
class BackgroundWriter;
class ComparePanel;
class ControlPanel;
class OsgViewWidget;
class ParameterInspector;
class StudyDialog;
class PlotDocks;
class Replay;
class ReplayMode;
class RobotScene;
class TimelineBar;
class VideoRecorder;
class WorkbenchController;

class MainWindow : public QMainWindow {
public:
    /// glAvailable false: a placeholder replaces the 3D view (no OpenGL, e.g. a remote session).
    MainWindow(const SimulationConfig& config, std::uint64_t seed, bool glAvailable);
    ~MainWindow() override;

    /// Opens a scenario file as the headless run reads it (throws ScenarioError, RobotFileError, ...).
    /// A frozen scenario without a map (track, generalize) first learns the map its headless
    /// run would, on another thread, paused meanwhile; the status line says how far it has got.
    void openScenarioFile(const QString& file);
    /// The map learning for a frozen scenario, if one is under way.
    const MapPreLearner& preLearner() const { return *m_preLearner; }
    /// Replay mode: a recording, or a result folder holding one, drives the 3D view and every
    /// plot from the timeline; the live simulation pauses. A study folder opens its first
    /// run's recording, compared with the study's learning-curve bands. atS: the time to open
    /// at (< 0: the end). Throws RecordingFileError naming the file and the problem.
    void openRecording(const QString& fileOrFolder, double atS = -1);
    /// The same, read on another thread, so that the window stays responsive while a large
    /// recording is read (a 1500-s learn: about half a second); the status bar says what is
    /// being read, an error comes back as a warning naming the file, and a later open
    /// supersedes one still being read. shown runs once the recording is on screen.
    /// File ▸ Open, a drop and scrubbing back open this way.
    void openInBackground(const QString& fileOrFolder, double atS = -1, std::function<void()> shown = {});
    /// Back to the live simulation (paused where it was).
    void leaveReplay();
    bool replaying() const { return replay() != nullptr; }
    /// Replay mode: adds a run (a recording or a result folder) or a study folder (its
    /// learning-curve bands) to the Compare dock beside the replayed one. Throws
    /// RecordingFileError, StudyResumeError, or std::runtime_error outside replay mode.
    void compareWith(const QString& path);
    /// The same, a recording read on another thread (File ▸ Compare with recording…); errors
    /// come back as a warning.
    void compareInBackground(const QString& path);
    /// Records the live run into file (50 frames per simulated second) until
    /// stopRunRecording(); the status bar says when the file is in place (a failure: a warning).
    void startRunRecording(const QString& file);
    void stopRunRecording();
    /// Pauses and replays the live run so far (the worker's history), to scrub back; Back to
    /// live returns to it where it paused.
    void replayLiveHistory();
    /// Every plot as PNG, SVG and PDF plus its data as CSV, and samples.csv, into dir, now
    /// (File ▸ Export plots does the same off the interface thread). Returns the names written;
    /// throws std::runtime_error on the first failure.
    QStringList exportAllPlots(const QString& dir) const;
    /// Dock arrangement: false the default (right-hand plots tabbed), true every plot visible.
    void arrangePlots(bool tiled);
    /// One GUI refresh: drain samples, update plots, scene and status (the 25 Hz timer calls it).
    void refresh();

    SimWorker& worker() { return *m_worker; }
    ControlPanel& controls() const { return *m_panel; }
    PlotDocks& docks() const { return *m_docks; }
    ParameterInspector& inspector() const { return *m_inspector; }
    /// Simulation ▸ Run study…: made on first use; when a study ends, its folder opens.
    StudyDialog& studyDialog();
    void showStudyDialog();
    /// Writes the inspector's settings (what differs from the model's defaults, and the model)
    /// as a scenario file that the headless run reads back as the same run. Throws
    /// std::runtime_error naming the file.
    void saveScenarioFile(const QString& file);
    ComparePanel* comparePanel() const;
    TimelineBar* timeline() const;
    RobotScene* scene() const { return m_scene.get(); }
    OsgViewWidget* view() const { return m_view; }
    VideoRecorder& video() const { return *m_video; }
    BackgroundWriter& writer() const { return *m_writer; }
    BackgroundReader& reader() const { return *m_reader; }
    /// The samples and Motor Map iterations behind the plots.
    const std::deque<SimSample>& samples() const { return m_samples; }
    const std::deque<LearnSample>& learned() const { return m_learned; }
    /// When the 3D view drew each frame (ms since the view was made; empty without a view) and
    /// how long each GUI refresh took (ms): for frame-rate measurements (bench/bench_gui.cpp).
    std::vector<double> frameTimesMs() const;
    std::uint64_t framesDrawn() const;  ///< in all (frameTimesMs keeps the first 100 000)
    const std::vector<double>& refreshDurationsMs() const { return m_refreshDurations; }

    /// Whether writing `names` into dir may replace the files of those names already there
    /// (asks when there are any).
    bool confirmReplacing(const QString& title, const QString& dir, const QStringList& names);

    /// The status line (time, phases, learning; in replay the recording and, for a folder a
    /// headless run was still writing when read, that it is shown read-only).
    QString statusText() const;

protected:
    void closeEvent(QCloseEvent* e) override;
    void showEvent(QShowEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    // main_window_actions.cpp: the toolbar and menus, and what their dialogs ask.
    void buildActions();
    void buildRateControl(QToolBar* tb, QMenu* sim);
    void buildFileMenu();
    void resetSimulation();
    void openScenarioDialog();
    void loadMapDialog();
    void saveMapDialog();
    void exportPlotsDialog();
    void saveScreenshotDialog();
    void toggleVideo(bool on);
    // main_window_scene.cpp
    void buildView(const SimulationConfig& config);
    void showSnapshotInView();
    void rebuildScene(const SimulationConfig& c);
    void rebuildScene(const RobotDescription& robot, const ArenaConfig& arena, const SensorConfig& sensors);
    void buildSceneMenu();  ///< View: the fly's look and the overlays
    void follow();          ///< the camera follows the robot, if chosen
    // main_window_recordings.cpp
    void buildReplayMode();
    const Replay* replay() const;  ///< nullptr while live
    void showReplayFrame(std::size_t frame);
    void openRecordingDialog(bool folder);
    void toggleRunRecording(bool on);
    void compareDialog(bool folder);
    void openPath(const QString& path);  ///< a recording or result folder, or a scenario
    double stepPeriodS() const;
    // main_window.cpp
    void handleIntent(const ControlIntent& i);
    void buildInspector();  ///< the Parameters dock, tabbed with the Controls (main_window_parameters.cpp)
    void applyInspector();  ///< its Apply: the simulation rebuilt from its settings
    void saveScenarioDialog();
    /// A live change from the control panel, shown in the inspector (nothing is sent twice).
    void showInInspector(const ControlIntent& i);
    void clearBuffers();
    void refreshContents();
    void takeLatestSnapshot();
    void drawSamples();
    void updateStatus();
    void reportNewError(const std::string& err);
    void warn(const QString& title, const QString& text);  ///< non-modal: nothing waits on it
    void learnScenarioMap(const WorkbenchController::Opened& o);

    std::unique_ptr<SimWorker> m_worker;
    std::unique_ptr<WorkbenchController> m_controller;
    std::unique_ptr<BackgroundWriter> m_writer;
    std::unique_ptr<BackgroundReader> m_reader;
    std::unique_ptr<MapPreLearner> m_preLearner;
    std::uint64_t m_openRequests = 0;  ///< openInBackground calls: a read that is not the latest is dropped
    ControlPanel* m_panel = nullptr;
    ParameterInspector* m_inspector = nullptr;
    StudyDialog* m_studyDialog = nullptr;
    std::unique_ptr<PlotDocks> m_docks;
    std::unique_ptr<VideoRecorder> m_video;
    std::shared_ptr<RobotScene> m_scene;  // shared with the operations posted to the view
    OsgViewWidget* m_view = nullptr;
    QMenu* m_viewMenu = nullptr;
    QAction* m_play = nullptr;
    QAction* m_recordRun = nullptr;
    QLabel* m_status = nullptr;
    QMessageBox* m_errorBox = nullptr;
    std::uint64_t m_errorsReported = 0;
    std::unique_ptr<QElapsedTimer> m_clock;
    std::vector<double> m_refreshDurations;
    bool m_layoutRestored = false, m_sized = false;
    std::deque<SimSample> m_samples;
    std::deque<LearnSample> m_learned;
    static constexpr std::size_t kMaxLearned = 2000;  ///< iterations kept for the Motor Map docks
    SimSnapshot m_last;
    bool m_haveSnapshot = false;
    std::uint64_t m_snapshotSeen = 0;
    // Replay mode.
    std::unique_ptr<ReplayMode> m_replayMode;
    // The 3D scene.
    std::array<bool, kOverlayCount> m_overlayOn{false, true, false, false, false};  ///< Overlay's order
    bool m_flyLook = true;
    struct SceneSource {
        RobotDescription robot;
        ArenaConfig arena;
        SensorConfig sensors;
    } m_sceneSource;  ///< what the scene was last built from (a change of look rebuilds it)
};

}  // namespace hexafly
