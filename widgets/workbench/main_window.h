// The workbench window: the 3D view in the centre, plots and controls in docks (layout kept
// between runs), a status bar. Thin: it wires the SimWorker to the panels; the panels draw.
#pragma once

#include <functional>

#include <QMainWindow>
#include <QStringList>
#include <deque>
#include <memory>

#include "scene/scene_overlays.h"
#include "workbench/sim_worker.h"

class QLabel;
class QMessageBox;
class QSlider;
class QTimer;
class QComboBox;
class QDoubleSpinBox;
class QCheckBox;
class QAction;
class QElapsedTimer;
class QProcess;
class QSpinBox;
class QwtPlot;
class QDockWidget;
class QMenu;
class QToolBar;
class QDragEnterEvent;
class QDropEvent;

namespace hexafly {

class OsgViewWidget;
class RobotScene;
class TimeSeriesPlot;
class SteppingDiagramPlot;
class MotorMapPlot;
class CnnPanel;
class StabilityBoundLabel;
class TimelineBar;
class ComparePanel;
class Replay;

class MainWindow : public QMainWindow {
public:
    /// Opens a scenario file as the headless run reads it (throws ScenarioError, RobotFileError, ...).
    void openScenarioFile(const QString& file);
    /// Replay mode: a recording, or a result folder holding one, drives the 3D view and every
    /// plot from the timeline; the live simulation pauses. A study folder opens its first
    /// run's recording, compared with the study's learning-curve bands. atS: the time to open at (< 0: the
    /// end). Throws RecordingFileError naming the file and the problem.
    void openRecording(const QString& fileOrFolder, double atS = -1);
    /// Back to the live simulation (paused where it was).
    void leaveReplay();
    bool replaying() const { return m_replay != nullptr; }
    /// Replay mode: adds a run (a recording or a result folder) or a study folder (its
    /// learning-curve bands) to the Compare dock beside the replayed one. Throws
    /// RecordingFileError, StudyResumeError, or std::runtime_error outside replay mode.
    void compareWith(const QString& path);
    ComparePanel* comparePanel() const { return m_compare; }
    /// Records the live run into file (50 frames per simulated second) until
    /// stopRunRecording(); the file is renamed into place off the interface thread and the
    /// status bar says when (a failure: a warning).
    void startRunRecording(const QString& file);
    void stopRunRecording();
    /// Pauses and replays the live run so far (the worker's history), to scrub back; Back to
    /// live returns to it where it paused.
    void replayLiveHistory();
    TimelineBar* timeline() const { return m_timeline; }
    /// glAvailable false: a placeholder replaces the 3D view (no OpenGL, e.g. a remote session).
    MainWindow(const SimulationConfig& config, std::uint64_t seed, bool glAvailable);
    ~MainWindow() override;

    SimWorker& worker() { return *m_worker; }
    /// One GUI refresh: drain samples, update plots, scene and status (the 25 Hz timer calls it).
    void refresh();
    /// Buffered samples (for tests).
    const std::deque<SimSample>& samples() const { return m_samples; }
    SteppingDiagramPlot* steppingPlot() const { return m_stepping; }
    TimeSeriesPlot* speedPlot() const { return m_speed; }
    TimeSeriesPlot* cnnPlot() const;
    CnnPanel* cnnPanel() const { return m_cnnPanel; }
    TimeSeriesPlot* mapInputPlot() const { return m_mapIn; }
    MotorMapPlot* latticePlot() const { return m_lattice; }
    TimeSeriesPlot* phasePlot() const { return m_phases; }
    const std::deque<LearnSample>& learned() const { return m_learned; }
    /// Learning mode 0 off, 1 on, 2 frozen, and the target speed (BL/s), as the controls set them.
    void setLearning(int mode, double targetBlS);
    /// Reference profile preset: 0 constant (the slider), 1 0.71/0.57/0.71, 2 0.89/0.46 (150 s segments).
    void setProfilePreset(int preset);
    /// The buffered samples behind the plots as CSV (atomic). Throws std::runtime_error.
    void exportSamplesCsv(const QString& file) const;
    /// Every plot as PNG, SVG and PDF plus its data as CSV, and samples.csv, into dir (atomic
    /// files). Returns the file names written; throws std::runtime_error on the first failure.
    QStringList exportAllPlots(const QString& dir) const;
    /// One file of an export: its name and how to write it (throws std::runtime_error).
    struct ExportJob {
        QString name;
        std::function<void()> write;
    };
    std::vector<ExportJob> exportJobs(const QString& dir) const;
    /// The plots with the base names their exports use.
    std::vector<std::pair<QwtPlot*, QString>> plots() const;
    RobotScene* scene() const { return m_scene.get(); }
    /// Dock arrangement: false the default (right-hand plots tabbed), true every plot visible.
    void arrangePlots(bool tiled);
    OsgViewWidget* view() const { return m_view; }
    void setPhasesFromUi(double phi2, double phi3);
    void setGait(Gait g);
    double bufferSeconds() const { return m_bufferS; }
    /// Wall-clock times (ms since the window opened) of the 3D view's frames and the durations
    /// of the GUI refreshes (ms): for frame-rate measurements (bench/bench_gui.cpp).
    const std::vector<double>& frameTimesMs() const { return m_frameTimes; }
    const std::vector<double>& refreshDurationsMs() const { return m_refreshDurations; }

protected:
    void closeEvent(QCloseEvent* e) override;
    void showEvent(QShowEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    void rebuildScene(const SimulationConfig& c);
    void rebuildScene(const RobotDescription& robot, const ArenaConfig& arena, const SensorConfig& sensors);
    void buildSceneMenu();  ///< View: the fly's look and the overlays
    void drawLearned();
    void showReplayFrame(std::size_t frame);
    void openRecordingDialog(bool folder);
    void toggleRunRecording(bool on);
    void compareDialog(bool folder);
    /// Opens what was dropped or named: a recording or result folder, or a scenario.
    void openPath(const QString& path);
    double stepPeriodS() const;
    void buildActions();
    void buildDocks();
    void sizeDocks(bool tiled);
    void refreshContents();
    void takeLatestSnapshot();
    void showLegLags(double phi2, double phi3);
    void updatePlots();
    void updateStatus();
    void reportNewError(const std::string& err);
    void showControllerSettings(const ControllerConfig& c);
    void saveScreenshot();
    void exportPlots();  // asks for a folder, then exportAllPlots()
    void openScenario();
    void loadMap();
    void saveMap();
    void applyLearningUi();
    void toggleRecording(bool on);

public:
    /// Starts recording the 3D view into dir (MP4 via ffmpeg if installed, else PNG frames);
    /// stopRecording() ends it and returns the number of frames written.
    void startRecording(const QString& dir);
    int stopRecording();

private:
    void recordFrame();

    std::unique_ptr<SimWorker> m_worker;
    std::uint64_t m_seed;
    std::unique_ptr<RobotScene> m_scene;
    OsgViewWidget* m_view = nullptr;
    QLabel* m_placeholder = nullptr;
    TimeSeriesPlot* m_speed = nullptr;
    CnnPanel* m_cnnPanel = nullptr;
    SteppingDiagramPlot* m_stepping = nullptr;
    QSlider* m_phi2 = nullptr;
    QSlider* m_phi3 = nullptr;
    QLabel* m_phiLabel = nullptr;
    QComboBox* m_rate = nullptr;
    QDoubleSpinBox* m_period = nullptr;
    QCheckBox* m_follow = nullptr;
    QComboBox* m_learnMode = nullptr;
    QComboBox* m_profile = nullptr;
    std::vector<std::pair<LegId, QSpinBox*>> m_legLags;
    QSlider* m_target = nullptr;
    QLabel* m_targetLabel = nullptr;
    TimeSeriesPlot* m_mapIn = nullptr;
    TimeSeriesPlot* m_mapOut = nullptr;
    MotorMapPlot* m_lattice = nullptr;
    TimeSeriesPlot* m_portrait = nullptr;
    TimeSeriesPlot* m_phases = nullptr;
    std::deque<LearnSample> m_learned;
    QTimer* m_recordTimer = nullptr;
    QString m_recordDir;
    int m_recordFrames = 0;
    QProcess* m_ffmpeg = nullptr;
    QElapsedTimer* m_clock = nullptr;
    std::vector<double> m_frameTimes, m_refreshDurations;
    struct Docks {
        QDockWidget *controls = nullptr, *stepping = nullptr, *speed = nullptr, *cnn = nullptr, *mapIn = nullptr,
                    *mapOut = nullptr, *lattice = nullptr, *portrait = nullptr, *phases = nullptr;
    } m_docks;
    QMenu* m_viewMenu = nullptr;
    bool m_layoutRestored = false, m_sized = false;
    QAction* m_play = nullptr;
    QLabel* m_status = nullptr;
    QDoubleSpinBox* m_k = nullptr;
    StabilityBoundLabel* m_bound = nullptr;  ///< k against Eq. 5.8's bound, beside the k control
    QMessageBox* m_errorBox = nullptr;
    std::uint64_t m_errorsReported = 0;
    QTimer* m_timer = nullptr;
    std::deque<SimSample> m_samples;
    double m_bufferS = 20.0;  ///< seconds of samples kept for the plots
    SimSnapshot m_last;
    bool m_haveSnapshot = false;
    std::uint64_t m_snapshotSeen = 0;
    bool m_updatingUi = false;
    static constexpr std::size_t kMaxLearned = 2000;  ///< iterations kept for the Motor Map docks
    std::unique_ptr<Replay> m_replay;                 ///< set in replay mode
    TimelineBar* m_timeline = nullptr;
    QToolBar* m_timelineBar = nullptr;
    QAction* m_recordRun = nullptr;
    ComparePanel* m_compare = nullptr;
    std::array<bool, kOverlayCount> m_overlayOn{false, true, false, false, false};  ///< Overlay's order
    bool m_flyLook = true;
    struct SceneSource {
        RobotDescription robot;
        ArenaConfig arena;
        SensorConfig sensors;
    } m_sceneSource;                       ///< what the scene was last built from (a change of look rebuilds it)
    QDockWidget* m_compareDock = nullptr;  ///< holds m_timeline, shown in replay mode
};

}  // namespace hexafly
