#include "workbench/main_window.h"

#include "derived.h"
#include "experiments/experiment_params.h"
#include "experiments/scenario.h"
#include "params/signals.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QUrl>
#include <QShowEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QProcess>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QSaveFile>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QTextStream>
#include <QSignalBlocker>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <cmath>

#include "plots/figure_export.h"
#include "plots/plot_data.h"
#include "workbench/stability_bound_label.h"
#include "plots/plot_style.h"
#include "plots/motor_map_plot.h"
#include "plots/stepping_diagram_plot.h"
#include "plots/time_series_plot.h"
#include "scene/osg_view_widget.h"
#include "scene/robot_scene.h"
#include "workbench/cnn_panel.h"
#include "workbench/compare_panel.h"
#include "workbench/replay.h"
#include "workbench/timeline_bar.h"

#include <osg/Group>

namespace hexafly {

MainWindow::MainWindow(const SimulationConfig& config, std::uint64_t seed, bool glAvailable)
    : m_worker(std::make_unique<SimWorker>(config, seed)), m_seed(seed) {
    setWindowTitle("hexafly — CNN-CPG hexapod workbench");
    m_clock = new QElapsedTimer;
    m_clock->start();
    if (glAvailable) {
        m_view = new OsgViewWidget;
        rebuildScene(loadRobotDescription(config.robotFile, jointChannelNames()), config.arena, config.sensors);
        m_view->setHome(-6.0, -6.5, 4.5, -0.6, 0.0, 0.4);  // behind-left, above: floor and legs visible
        m_view->setFrameCallback([this] {
            if (m_frameTimes.size() < 100000)
                m_frameTimes.push_back(double(m_clock->nsecsElapsed()) * 1e-6);
            if (m_haveSnapshot && m_scene)
                m_scene->update(m_last);
        });
        setCentralWidget(m_view);
    } else {
        m_placeholder = new QLabel("3D view unavailable: no OpenGL context on this display.\n"
                                   "The simulation, plots and controls work as usual.");
        m_placeholder->setAlignment(Qt::AlignCenter);
        m_placeholder->setMinimumSize(480, 320);
        setCentralWidget(m_placeholder);
    }
    buildActions();
    buildDocks();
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
    setAcceptDrops(true);
    m_status = new QLabel;
    statusBar()->addPermanentWidget(m_status, 1);
    QSettings settings("hexafly", "workbench");
    restoreGeometry(settings.value("geometry").toByteArray());
    m_layoutRestored = restoreState(settings.value("state").toByteArray());
    m_timer = new QTimer(this);
    m_timer->setInterval(40);  // 25 Hz: the plots redraw at the GUI's rate from buffered samples, never per step
    connect(m_timer, &QTimer::timeout, this, [this] { refresh(); });
    m_timer->start();
    if (m_view) {  // the 3D view runs at up to 60 Hz from the latest snapshot
        auto* viewTimer = new QTimer(this);
        viewTimer->setInterval(16);
        connect(viewTimer, &QTimer::timeout, this, [this] {
            takeLatestSnapshot();
            m_view->update();
        });
        viewTimer->start();
    }
    m_play->setChecked(true);  // the workbench opens running; Space pauses
}

MainWindow::~MainWindow() {
    m_worker.reset();
    delete m_clock;
}

void MainWindow::showEvent(QShowEvent* e) {
    QMainWindow::showEvent(e);
    if (!m_layoutRestored && !m_sized) {  // dock sizes only take once the window has its size
        m_sized = true;
        QTimer::singleShot(0, this, [this] { sizeDocks(false); });
    }
}

void MainWindow::sizeDocks(bool tiled) {
    // The controls at their natural width (no horizontal scrolling) unless every plot is tiled.
    auto* scroll = static_cast<QScrollArea*>(m_docks.controls->widget());
    const int natural = scroll->widget()->sizeHint().width() + scroll->verticalScrollBar()->sizeHint().width() + 4;
    resizeDocks({m_docks.controls}, {tiled ? std::min(natural, 300) : natural}, Qt::Horizontal);
    resizeDocks({m_docks.stepping}, {tiled ? 220 : 200}, Qt::Vertical);
    if (!tiled) {
        resizeDocks({m_docks.speed, m_docks.cnn}, {200, 320}, Qt::Vertical);
    } else {
        resizeDocks({m_docks.cnn, m_docks.mapIn}, {320, 300}, Qt::Horizontal);
        resizeDocks({m_docks.stepping, m_docks.speed}, {760, 500}, Qt::Horizontal);
    }
}

void MainWindow::closeEvent(QCloseEvent* e) {
    QSettings settings("hexafly", "workbench");
    settings.setValue("geometry", saveGeometry());
    settings.setValue("state", saveState());
    QMainWindow::closeEvent(e);
}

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
        if (m_replay)
            m_timeline->setPlaying(on);  // in replay, Space plays the recording
        else
            m_worker->setPaused(!on);
    });
    auto* step = new QAction("Step", this);
    step->setShortcut(QKeySequence("S"));
    step->setShortcutContext(Qt::ApplicationShortcut);
    connect(step, &QAction::triggered, this, [this] {
        if (m_replay)
            m_timeline->seekFrame(m_timeline->frame() + 1);
        else
            m_worker->stepOnce(1);
    });
    auto* reset = new QAction("Reset", this);
    reset->setShortcut(QKeySequence("Ctrl+R"));
    connect(reset, &QAction::triggered, this, [this] {
        leaveReplay();
        SimulationConfig c = m_worker->config();
        c.controller.phases = {double(m_phi2->value()), double(m_phi3->value())};
        c.controller.stepPeriodS = m_period->value();
        m_samples.clear();
        m_learned.clear();
        m_worker->reset(c, m_seed);
        applyLearningUi();  // the rebuilt session starts off: re-apply the chosen mode and target
    });
    auto* back = new QAction("Scrub back", this);
    back->setShortcut(QKeySequence("Ctrl+B"));
    back->setToolTip("Pause and replay this run so far: scrub back through it (Back to live returns)");
    connect(back, &QAction::triggered, this, [this] { replayLiveHistory(); });
    for (QAction* a : {m_play, step, reset, back}) {
        tb->addAction(a);
        sim->addAction(a);
    }
    m_rate = new QComboBox;
    const std::pair<const char*, double> rates[] = {{"0.1×", 0.1}, {"0.25×", 0.25}, {"0.5×", 0.5}, {"1×", 1.0},
                                                    {"2×", 2.0},   {"5×", 5.0},     {"10×", 10.0}, {"max", 0.0}};
    for (const auto& [label, r] : rates)
        m_rate->addItem(label, r);
    m_rate->setCurrentIndex(3);
    m_rate->setToolTip("Simulation rate (simulated seconds per wall second)");
    connect(m_rate, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this](int) { m_worker->setRate(m_rate->currentData().toDouble()); });
    tb->addWidget(new QLabel(" rate "));
    tb->addWidget(m_rate);
    auto* faster = new QAction("Faster", this);
    faster->setShortcuts({QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal)});
    faster->setShortcutContext(Qt::ApplicationShortcut);
    connect(faster, &QAction::triggered, this,
            [this] { m_rate->setCurrentIndex(std::min(m_rate->currentIndex() + 1, m_rate->count() - 1)); });
    auto* slower = new QAction("Slower", this);
    slower->setShortcut(QKeySequence(Qt::Key_Minus));
    slower->setShortcutContext(Qt::ApplicationShortcut);
    connect(slower, &QAction::triggered, this,
            [this] { m_rate->setCurrentIndex(std::max(m_rate->currentIndex() - 1, 0)); });
    sim->addAction(faster);
    sim->addAction(slower);
    QMenu* file = menuBar()->addMenu("&File");
    auto* shot = file->addAction("Save screenshot…", this, [this] { saveScreenshot(); });
    shot->setShortcut(QKeySequence("Ctrl+Shift+S"));
    auto* open = file->addAction("Open scenario…", this, [this] { openScenario(); });
    open->setShortcut(QKeySequence::Open);
    auto* openRec = file->addAction("Open recording…", this, [this] { openRecordingDialog(false); });
    openRec->setShortcut(QKeySequence("Ctrl+Shift+O"));
    file->addAction("Open result folder…", this, [this] { openRecordingDialog(true); });
    auto* compare = file->addAction("Compare with recording…", this, [this] { compareDialog(false); });
    compare->setShortcut(QKeySequence("Ctrl+Shift+C"));
    file->addAction("Compare with result or study folder…", this, [this] { compareDialog(true); });
    m_recordRun = file->addAction("Record run…");
    m_recordRun->setCheckable(true);
    m_recordRun->setShortcut(QKeySequence("Ctrl+Alt+R"));
    m_recordRun->setToolTip("Record the live run (every body, the controller, the Motor Map) for replay");
    connect(m_recordRun, &QAction::toggled, this, [this](bool on) { toggleRunRecording(on); });
    file->addAction("Load Motor Map…", this, [this] { loadMap(); });
    auto* save = file->addAction("Save Motor Map…", this, [this] { saveMap(); });
    save->setShortcut(QKeySequence::Save);
    file->addSeparator();
    auto* exp = file->addAction("Export plots…", this, [this] { exportPlots(); });
    exp->setShortcut(QKeySequence("Ctrl+E"));
    auto* record = file->addAction("Record video of the 3D view");
    record->setCheckable(true);
    record->setShortcut(QKeySequence("Ctrl+Shift+R"));
    record->setEnabled(m_view != nullptr);
    connect(record, &QAction::toggled, this, [this](bool on) { toggleRecording(on); });
    file->addSeparator();
    auto* quit = file->addAction("Quit", this, [this] { close(); });
    quit->setShortcut(QKeySequence::Quit);
    m_viewMenu = menuBar()->addMenu("&View");
    auto* tabbed = m_viewMenu->addAction("Tabbed plots (default layout)", this, [this] { arrangePlots(false); });
    tabbed->setShortcut(QKeySequence("Ctrl+Shift+T"));
    auto* tiled = m_viewMenu->addAction("Tile every plot", this, [this] { arrangePlots(true); });
    tiled->setShortcut(QKeySequence("Ctrl+T"));
    buildSceneMenu();
    m_viewMenu->addSeparator();  // the docks' show/hide toggles follow (added in buildDocks)
}

namespace {
TimeSeriesPlot* timePlot(const QString& title, const QString& xTitle, const QString& yTitle) {
    auto* p = new TimeSeriesPlot(title);
    p->setAxisTitles(xTitle, yTitle);
    p->setMinimumSize(200, 120);
    return p;
}

// The Motor Map combo box lists the modes in LearningSession::Mode's order.
LearningSession::Mode modeOfIndex(int index) {
    return static_cast<LearningSession::Mode>(index);
}
}  // namespace

void MainWindow::buildDocks() {
    setDockNestingEnabled(true);
    auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        m_viewMenu->addAction(d->toggleViewAction());
        return d;
    };
    // Controls.
    auto* controls = new QWidget;
    auto* form = new QFormLayout(controls);
    auto* gaits = new QHBoxLayout;
    for (Gait g : {Gait::G1, Gait::G2, Gait::G3}) {
        auto* b = new QPushButton(gaitName(g));
        b->setShortcut(QKeySequence(QString::number(int(g) + 1)));
        b->setToolTip(QString("Gait %1 (key %2)").arg(gaitName(g)).arg(int(g) + 1));
        connect(b, &QPushButton::clicked, this, [this, g] { setGait(g); });
        gaits->addWidget(b);
    }
    form->addRow("gait preset", gaits);
    const PhasePair p0 = m_worker->config().controller.phases;
    m_phi2 = new QSlider(Qt::Horizontal);
    m_phi3 = new QSlider(Qt::Horizontal);
    for (QSlider* s : {m_phi2, m_phi3}) {
        s->setRange(0, 359);
        connect(s, &QSlider::valueChanged, this, [this](int) {
            if (!m_updatingUi)
                setPhasesFromUi(m_phi2->value(), m_phi3->value());
        });
    }
    m_updatingUi = true;
    m_phi2->setValue(int(std::lround(p0.phi2)));
    m_phi3->setValue(int(std::lround(p0.phi3)));
    m_updatingUi = false;
    m_phiLabel = new QLabel;
    form->addRow("φ2 (L1→L2 lag)", m_phi2);
    form->addRow("φ3 (L1→L3 lag)", m_phi3);
    form->addRow("", m_phiLabel);
    m_period = new QDoubleSpinBox;
    const ParamInfo& period = paramInfo("controller.step_period_s");
    m_period->setObjectName("period");
    m_period->setRange(period.lo, period.hi);
    m_period->setToolTip(QString::fromStdString(period.description + ", " + period.rangeText()));
    m_period->setSingleStep(0.1);
    m_period->setSuffix(" s");
    m_period->setValue(m_worker->config().controller.stepPeriodS);
    connect(m_period, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this](double v) {
        m_worker->post([v](Simulation& s, LearningSession&) { s.controller().setStepPeriod(v); });
    });
    form->addRow("stepping period", m_period);
    auto* k = m_k = new QDoubleSpinBox;
    const ParamInfo& kInfo = paramInfo("controller.k");
    k->setObjectName("k");
    k->setRange(kInfo.lo, kInfo.hi);
    k->setSingleStep(0.1);
    k->setDecimals(3);
    m_bound = new StabilityBoundLabel(computeStabilityBound(m_worker->config().controller.cell));
    k->setValue(configuredCouplingGain(m_worker->config().controller, m_bound->bound()));
    m_bound->setGain(k->value());
    k->setToolTip(QString::fromStdString(kInfo.description + ", " + kInfo.rangeText()));
    connect(k, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this](double v) {
        m_bound->setGain(v);
        m_worker->post([v](Simulation& s, LearningSession&) { s.controller().setCouplingGain(v); });
        updateStatus();
    });
    form->addRow("coupling k", k);
    form->addRow("", m_bound);
    // Per-leg lags (each leg's tree edge): the Table 5.1 pairs set four of them at once.
    auto* legs = new QGridLayout;
    legs->setHorizontalSpacing(4);
    int slot = 0;
    for (LegId leg : {LegId::R1, LegId::L2, LegId::R2, LegId::L3, LegId::R3}) {
        auto* spin = new QSpinBox;
        spin->setRange(0, 359);
        spin->setWrapping(true);
        spin->setSuffix("°");
        spin->setToolTip(QString("lag of %1 behind L1").arg(legName(leg)));
        spin->setValue(int(std::lround(legLags(m_worker->config().controller.phases)[legIndex(leg)])));
        connect(spin, QOverload<int>::of(&QSpinBox::valueChanged), this, [this, leg](int v) {
            m_worker->post([leg, v](Simulation& s, LearningSession&) { s.controller().setLegLag(leg, v); });
        });
        m_legLags.emplace_back(leg, spin);
        legs->addWidget(new QLabel(legName(leg)), slot / 3, 2 * (slot % 3), Qt::AlignRight);
        legs->addWidget(spin, slot / 3, 2 * (slot % 3) + 1);
        ++slot;
    }
    form->addRow("leg lags", legs);
    auto* obstacles = new QCheckBox("obstacles in the arena (resets)");
    connect(obstacles, &QCheckBox::toggled, this, [this](bool on) {
        SimulationConfig c = m_worker->config();
        c.arena.obstacles.clear();
        if (on && c.arena.walls) {
            c.arena.obstacles.push_back({12.0, 4.0, 4.0, 8.0, 3.0});
            c.arena.obstacles.push_back({-10.0, -15.0, 6.0, 6.0, 3.0});
        }
        c.controller.phases = {double(m_phi2->value()), double(m_phi3->value())};
        m_samples.clear();
        m_worker->reset(c, m_seed);
        rebuildScene(c);
        applyLearningUi();
    });
    form->addRow("", obstacles);
    auto* buffer = new QSpinBox;
    buffer->setRange(5, 600);
    buffer->setValue(int(m_bufferS));
    buffer->setSuffix(" s");
    buffer->setToolTip("how much history the plots keep");
    connect(buffer, QOverload<int>::of(&QSpinBox::valueChanged), this, [this](int v) { m_bufferS = v; });
    form->addRow("plot buffer", buffer);
    m_learnMode = new QComboBox;
    m_learnMode->addItems({"off", "learning", "frozen (test)"});
    m_learnMode->setToolTip("Motor Map: off (phases as set), learning, or frozen weights (L cycles)");
    auto* cycle = new QAction(this);
    cycle->setShortcut(QKeySequence("L"));
    cycle->setShortcutContext(Qt::ApplicationShortcut);
    connect(cycle, &QAction::triggered, this,
            [this] { m_learnMode->setCurrentIndex((m_learnMode->currentIndex() + 1) % 3); });
    addAction(cycle);
    connect(m_learnMode, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int) { applyLearningUi(); });
    form->addRow("Motor Map", m_learnMode);
    m_target = new QSlider(Qt::Horizontal);
    const ParamInfo& speeds = paramInfo("reference.speeds_bl_s");
    m_target->setObjectName("target");
    m_target->setRange(int(std::lround(speeds.lo * 100)), int(std::lround(speeds.hi * 100)));  // hundredths of BL/s
    m_target->setToolTip(QString::fromStdString("reference speed, " + speeds.rangeText()));
    m_target->setValue(int(std::lround(kPaperReferenceBlS * 100)));
    m_targetLabel = new QLabel(QString("%1 BL/s").arg(kPaperReferenceBlS, 0, 'f', 2));
    connect(m_target, &QSlider::valueChanged, this, [this](int v) {
        m_targetLabel->setText(QString("%1 BL/s").arg(v / 100.0, 0, 'f', 2));
        applyLearningUi();
    });
    form->addRow("reference speed", m_target);
    form->addRow("", m_targetLabel);
    m_profile = new QComboBox;
    m_profile->addItem("constant (the slider)");
    m_profile->addItem("0.71 → 0.57 → 0.71, 150 s each (Fig. 5.8)");
    m_profile->addItem("0.89 → 0.46, 150 s each (Fig. 5.10)");
    m_profile->setToolTip("reference-speed profile; a profile starts when chosen");
    connect(m_profile, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int) { applyLearningUi(); });
    form->addRow("reference profile", m_profile);
    m_follow = new QCheckBox("camera follows the robot");
    m_follow->setChecked(true);
    form->addRow("", m_follow);
    for (QComboBox* c : controls->findChildren<QComboBox*>()) {  // long entries must not widen the dock
        c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        c->setMinimumContentsLength(12);
    }
    auto* scroll = new QScrollArea;  // a short screen scrolls the controls instead of growing the window
    scroll->setWidget(controls);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumWidth(240);
    m_docks.controls = dock("Controls", "controlsDock", scroll, Qt::LeftDockWidgetArea);

    m_stepping = new SteppingDiagramPlot("Stepping diagram (contact black, CPG stance grey)");
    m_stepping->setMinimumSize(300, 190);  // six readable rows
    m_docks.stepping = dock("Stepping diagram", "steppingDock", m_stepping, Qt::BottomDockWidgetArea);
    m_speed = timePlot("Speed (BL/s, over the last 2 cycles)", "time (s)", "BL/s");
    m_speed->setAxisScale(QwtPlot::yLeft, 0.0, 1.2);
    m_docks.speed = dock("Speed", "speedDock", m_speed, Qt::RightDockWidgetArea);
    m_cnnPanel = new CnnPanel;
    m_docks.cnn = dock("CNN", "cnnDock", m_cnnPanel, Qt::RightDockWidgetArea);
    m_mapIn = timePlot("Input weights (BL/s)", "time (s)", "w_in");
    m_mapIn->setLegendVisible(false);  // one line per neuron; the lattice shows which is which
    m_docks.mapIn = dock("w_in", "mapInDock", m_mapIn, Qt::RightDockWidgetArea);
    m_mapOut = timePlot("Output weights, Δφ2", "time (s)", "Δφ2 (deg)");
    m_mapOut->setLegendVisible(false);
    m_docks.mapOut = dock("w_out", "mapOutDock", m_mapOut, Qt::RightDockWidgetArea);
    m_lattice = new MotorMapPlot("Lattice");
    m_lattice->setToolTip("one disc per neuron: colour its input weight (blue slower, red faster than the reference), "
                          "arrow its output weights (Δφ2 right, Δφ3 up), ring the last winner");
    m_lattice->setMinimumSize(200, 120);
    m_docks.lattice = dock("Lattice", "latticeDock", m_lattice, Qt::RightDockWidgetArea);
    m_portrait = timePlot("L1 command cell (x1, x2)", "x1", "x2");
    m_portrait->setLegendVisible(false);
    m_docks.portrait = dock("Portrait", "portraitDock", m_portrait, Qt::RightDockWidgetArea);
    m_phases = timePlot("Lags behind L1 (deg)", "time (s)", "lag (deg)");
    m_phases->setAxisScale(QwtPlot::yLeft, 0, 360, 90);
    m_docks.phases = dock("Phases", "phasesDock", m_phases, Qt::RightDockWidgetArea);
    for (const auto& [plot, name] : plots())
        if (plot != m_cnnPanel->plot())  // the CNN panel adds its own
            addExportMenu(plot, name);
    arrangePlots(false);
}

void MainWindow::arrangePlots(bool tiled) {
    // Nothing is painted in between: the docks leave and rejoin in one relayout, not eight.
    setUpdatesEnabled(false);
    const std::vector<QDockWidget*> right = {m_docks.cnn,     m_docks.mapIn,    m_docks.mapOut,
                                             m_docks.lattice, m_docks.portrait, m_docks.phases};
    for (QDockWidget* d : {m_docks.stepping, m_docks.speed, m_docks.cnn, m_docks.mapIn, m_docks.mapOut, m_docks.lattice,
                           m_docks.portrait, m_docks.phases}) {
        removeDockWidget(d);  // out of any tab group
        d->setFloating(false);
    }
    if (!tiled) {
        // One column on the right: speed above, the other plots tabbed below; the stepping
        // diagram along the bottom.
        addDockWidget(Qt::BottomDockWidgetArea, m_docks.stepping);
        addDockWidget(Qt::RightDockWidgetArea, m_docks.speed);
        addDockWidget(Qt::RightDockWidgetArea, m_docks.cnn);
        for (std::size_t i = 1; i < right.size(); ++i)
            tabifyDockWidget(right[i - 1], right[i]);
    } else {
        // Every plot visible at once: stepping and speed along the bottom; two columns on the
        // right (CNN, portrait, leg phases; the Motor Map's three views).
        addDockWidget(Qt::BottomDockWidgetArea, m_docks.stepping);
        splitDockWidget(m_docks.stepping, m_docks.speed, Qt::Horizontal);
        addDockWidget(Qt::RightDockWidgetArea, m_docks.cnn);
        splitDockWidget(m_docks.cnn, m_docks.mapIn, Qt::Horizontal);
        splitDockWidget(m_docks.cnn, m_docks.portrait, Qt::Vertical);
        splitDockWidget(m_docks.portrait, m_docks.phases, Qt::Vertical);
        splitDockWidget(m_docks.mapIn, m_docks.mapOut, Qt::Vertical);
        splitDockWidget(m_docks.mapOut, m_docks.lattice, Qt::Vertical);
    }
    for (QDockWidget* d : {m_docks.stepping, m_docks.speed, m_docks.cnn, m_docks.mapIn, m_docks.mapOut, m_docks.lattice,
                           m_docks.portrait, m_docks.phases})
        d->show();
    m_docks.cnn->raise();
    if (isVisible())
        sizeDocks(tiled);
    setUpdatesEnabled(true);
}

void MainWindow::setLearning(int mode, double targetBlS) {
    m_updatingUi = true;
    m_target->setValue(int(std::lround(targetBlS * 100)));
    m_updatingUi = false;
    m_learnMode->setCurrentIndex(mode);  // applies both
    applyLearningUi();
}

void MainWindow::setProfilePreset(int preset) {
    m_profile->setCurrentIndex(preset);
}

void MainWindow::applyLearningUi() {
    if (m_updatingUi)
        return;
    const int mode = m_learnMode->currentIndex();
    const double target = m_target->value() / 100.0;
    const int profile = m_profile->currentIndex();
    m_worker->post([mode, target, profile](Simulation& s, LearningSession& l) {
        // Profiles start now: segment starts are offset by the current simulated time.
        const double t0 = s.time();
        if (profile == 1) {  // the track experiment's profile (Fig. 5.8), 150 s a segment
            ReferenceProfile p{{0.0}, ExperimentSpec::forKind(ExperimentKind::Track).profile.speedsBlS};
            for (std::size_t k = 1; k < p.speedsBlS.size(); ++k)
                p.startsS.push_back(t0 + 150.0 * double(k));
            l.setReference(p);
        } else if (profile == 2)
            l.setReference({{0.0, t0 + 150}, {0.89, 0.46}});
        else
            l.setReference(ReferenceProfile::constant(target));
        l.setMode(modeOfIndex(mode));
    });
}

// The buffered samples behind the plots, as CSV (written atomically with QSaveFile).
void MainWindow::exportSamplesCsv(const QString& file) const {
    QSaveFile f(file);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text))
        throw std::runtime_error(file.toStdString() + ": cannot write");
    QTextStream out(&f);
    out.setRealNumberPrecision(9);
    CsvColumns cols;
    for (const char* n : {"t", "x", "y", "phi2", "phi3", "v_ref", "reflex"})
        cols.add(n);
    cols.perLeg("LEG.contact").perLeg("LEG.stance_cmd");
    for (int c = 0; c < kCommandCells; ++c)
        cols.add(std::string(commandCellName(c)) + ".x1");
    out << QString::fromStdString(cols.header());
    for (const SimSample& s : m_samples) {
        out << s.t << ',' << s.x << ',' << s.y << ',' << s.phi2 << ',' << s.phi3 << ',' << s.vRef << ',' << s.turning;
        for (bool b : s.contact)
            out << ',' << (b ? 1 : 0);
        for (bool b : s.stanceCommanded)
            out << ',' << (b ? 1 : 0);
        for (double x : s.cellX1)
            out << ',' << x;
        out << '\n';
    }
    if (!f.commit())
        throw std::runtime_error(file.toStdString() + ": write failed");
}

// The 3D scene for a new robot or arena (nothing without an OpenGL view).
void MainWindow::rebuildScene(const SimulationConfig& c) {
    if (m_view)
        rebuildScene(loadRobotDescription(c.robotFile, jointChannelNames()), c.arena, c.sensors);
}

void MainWindow::openScenario() {
    const QString f = QFileDialog::getOpenFileName(this, "Open scenario", QString(), "hexafly scenario (*.json)");
    if (f.isEmpty())
        return;
    try {
        openScenarioFile(f);
    } catch (const std::exception& e) {
        QMessageBox::warning(this, "Open scenario", e.what());
    }
}

// The scenario's spec, as the headless run builds it, rebuilds the simulation and its session.
void MainWindow::openScenarioFile(const QString& file) {
    const Scenario s = loadScenario(file.toStdString());
    leaveReplay();
    const bool learning = isLearningKind(s.kind);
    const int modeIndex = !learning ? 0 : s.spec.frozen ? 2 : 1;
    m_samples.clear();
    m_learned.clear();
    m_seed = s.spec.seed;
    m_worker->reset(s.spec, modeOfIndex(modeIndex));
    rebuildScene(s.spec.sim);
    m_updatingUi = true;
    m_phi2->setValue(int(std::lround(s.spec.sim.controller.phases.phi2)));
    m_phi3->setValue(int(std::lround(s.spec.sim.controller.phases.phi3)));
    m_learnMode->setCurrentIndex(modeIndex);
    m_target->setValue(int(std::lround(s.spec.profile.speedsBlS.front() * 100)));
    m_profile->setCurrentIndex(0);
    m_updatingUi = false;
    showControllerSettings(s.spec.sim.controller);
    setWindowTitle("hexafly — " + QString::fromStdString(s.name));
}

// The period and k controls show what a reset or a scenario set (without posting it again),
// and the bound beside k is the new cell's.
void MainWindow::showControllerSettings(const ControllerConfig& c) {
    const StabilityBound b = computeStabilityBound(c.cell);
    const double k = configuredCouplingGain(c, b);
    {
        const QSignalBlocker block(m_period);
        m_period->setValue(c.stepPeriodS);
    }
    {
        const QSignalBlocker block(m_k);
        m_k->setValue(k);
    }
    m_bound->setBound(b);
    m_bound->setGain(k);
    updateStatus();
}

void MainWindow::loadMap() {
    const QString f = QFileDialog::getOpenFileName(this, "Load Motor Map", QString(), "Motor Map (*.json)");
    if (f.isEmpty())
        return;
    try {
        const MotorMap map = MotorMap::load(f.toStdString());
        m_worker->post([map](Simulation&, LearningSession& l) { l.setMap(map); });
        m_learned.clear();
    } catch (const std::exception& e) {
        QMessageBox::warning(this, "Load Motor Map", e.what());
    }
}

namespace {
// A non-modal warning: nothing waits on it.
void showWarning(QWidget* parent, const QString& title, const QString& text) {
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}
}  // namespace

// The worker writes the map between two steps (it owns the session) and reports back through
// the event loop: the interface never waits for it.
void MainWindow::saveMap() {
    const QString f = QFileDialog::getSaveFileName(this, "Save Motor Map", "map.json", "Motor Map (*.json)");
    if (f.isEmpty())
        return;
    const std::string file = f.toStdString();
    QPointer<MainWindow> self(this);
    statusBar()->showMessage("saving the Motor Map to " + f + "…");
    m_worker->post([file, f, self](Simulation&, LearningSession& l) {
        std::string err;
        try {
            l.map().save(file);  // atomic: a temporary file renamed into place
        } catch (const std::exception& e) {
            err = e.what();
        }
        QMetaObject::invokeMethod(
            qApp,
            [self, f, err] {
                if (!self)
                    return;
                if (err.empty())
                    self->statusBar()->showMessage("saved the Motor Map to " + f, 8000);
                else
                    showWarning(self, "Save Motor Map", QString::fromStdString(err));
            },
            Qt::QueuedConnection);
    });
}

// Video of the 3D view at 25 frames per second of wall time: piped to ffmpeg (H.264 MP4) when
// it is installed, otherwise a numbered PNG sequence in the chosen folder.
void MainWindow::toggleRecording(bool on) {
    if (!on) {
        const int n = stopRecording();
        statusBar()->showMessage(QString("recorded %1 frames to %2").arg(n).arg(m_recordDir), 8000);
        return;
    }
    const QString dir = QFileDialog::getExistingDirectory(this, "Record the 3D view into folder");
    if (!dir.isEmpty())
        startRecording(dir);
}

int MainWindow::stopRecording() {
    if (m_recordTimer)
        m_recordTimer->stop();
    if (m_ffmpeg) {
        m_ffmpeg->closeWriteChannel();
        m_ffmpeg->waitForFinished(10000);
        delete m_ffmpeg;
        m_ffmpeg = nullptr;
    }
    return m_recordFrames;
}

void MainWindow::startRecording(const QString& dir) {
    if (!m_view)
        return;
    m_recordDir = dir;
    m_recordFrames = 0;
    const QString ffmpeg = QStandardPaths::findExecutable("ffmpeg");
    if (!ffmpeg.isEmpty()) {
        const QSize sz = m_view->size() * m_view->devicePixelRatioF();
        m_ffmpeg = new QProcess(this);
        m_ffmpeg->start(ffmpeg, {"-y", "-f", "rawvideo", "-pix_fmt", "rgba", "-s",
                                 QString("%1x%2").arg(sz.width() & ~1).arg(sz.height() & ~1), "-r", "25", "-i", "-",
                                 "-pix_fmt", "yuv420p", "-vcodec", "libx264", m_recordDir + "/hexafly.mp4"});
    }
    if (!m_recordTimer) {
        m_recordTimer = new QTimer(this);
        m_recordTimer->setInterval(40);
        connect(m_recordTimer, &QTimer::timeout, this, [this] { recordFrame(); });
    }
    m_recordTimer->start();
}

void MainWindow::recordFrame() {
    QImage img = m_view->grabFramebuffer().convertToFormat(QImage::Format_RGBA8888);
    if (m_ffmpeg && m_ffmpeg->state() == QProcess::Running) {
        img = img.copy(0, 0, img.width() & ~1, img.height() & ~1);
        m_ffmpeg->write(reinterpret_cast<const char*>(img.constBits()), img.sizeInBytes());
    } else {
        img.save(QString("%1/frame_%2.png").arg(m_recordDir).arg(m_recordFrames, 6, 10, QChar('0')));
    }
    ++m_recordFrames;
}

void MainWindow::setPhasesFromUi(double phi2, double phi3) {
    m_worker->post([phi2, phi3](Simulation& s, LearningSession&) { s.controller().setPhases({phi2, phi3}); });
    m_phiLabel->setText(QString("imposed (%1°, %2°)").arg(phi2).arg(phi3));
    showLegLags(phi2, phi3);
}

void MainWindow::showLegLags(double phi2, double phi3) {
    const auto lags = legLags({phi2, phi3});
    for (auto& [leg, spin] : m_legLags) {  // show the per-leg lags the pair implies, without re-posting
        const QSignalBlocker block(spin);
        spin->setValue(int(std::lround(lags[legIndex(leg)])) % 360);
    }
}

void MainWindow::setGait(Gait g) {
    const PhasePair p = gaitPhases(g);
    m_updatingUi = true;
    m_phi2->setValue(int(p.phi2));
    m_phi3->setValue(int(p.phi3));
    m_updatingUi = false;
    setPhasesFromUi(p.phi2, p.phi3);
}

void MainWindow::refresh() {
    const double t0 = double(m_clock->nsecsElapsed()) * 1e-6;
    refreshContents();
    if (m_refreshDurations.size() < 100000)
        m_refreshDurations.push_back(double(m_clock->nsecsElapsed()) * 1e-6 - t0);
}

void MainWindow::refreshContents() {
    if (m_replay) {  // the timeline drives every view; the live simulation is paused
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
        drawLearned();
    for (const SimSample& s : fresh)
        m_samples.push_back(s);
    while (!m_samples.empty() && m_samples.back().t - m_samples.front().t > m_bufferS)
        m_samples.pop_front();
    takeLatestSnapshot();
    if (!fresh.empty())
        updatePlots();
    updateStatus();
}

// The Motor Map docks from the iterations held (weights over time, the lattice after the last).
void MainWindow::drawLearned() {
    if (m_learned.empty())
        return;
    const int neurons = int(m_learned.back().wIn.size());
    QVector<double> t;
    std::vector<QVector<double>> win(neurons), wout(neurons);
    for (const LearnSample& l : m_learned) {
        t.push_back(l.it.tS);
        for (int n = 0; n < neurons && n < int(l.wIn.size()); ++n) {
            win[n].push_back(l.wIn[n]);
            wout[n].push_back(l.wOut2[n]);
        }
    }
    for (int n = 0; n < neurons; ++n) {
        m_mapIn->setSeries(QString("w_in %1").arg(n + 1), t, win[n], TimeSeriesPlot::paletteColor(n));
        m_mapOut->setSeries(QString("w_out %1").arg(n + 1), t, wout[n], TimeSeriesPlot::paletteColor(n));
    }
    setPlotTitle(
        m_lattice,
        QString("Lattice (iteration %1, winner %2)").arg(m_learned.back().it.index).arg(m_learned.back().winner + 1));
    m_mapIn->replot();
    m_mapOut->replot();
    const LearnSample& last = m_learned.back();
    const int side = int(std::lround(std::sqrt(double(neurons))));
    m_lattice->setMap(side, side, last.wIn, last.wOut2, last.wOut3, last.winner);
    m_lattice->replot();
}

void MainWindow::takeLatestSnapshot() {
    if (!m_replay && m_worker->takeSnapshot(&m_last, &m_snapshotSeen)) {
        m_haveSnapshot = true;
        // While the Motor Map acts, the phase controls show the phases it imposes.
        if (m_learnMode->currentIndex() != 0 && !m_phi2->isSliderDown() && !m_phi3->isSliderDown()) {
            m_updatingUi = true;
            m_phi2->setValue(int(std::lround(m_last.phi2)) % 360);
            m_phi3->setValue(int(std::lround(m_last.phi3)) % 360);
            m_updatingUi = false;
            showLegLags(m_last.phi2, m_last.phi3);
            m_phiLabel->setText(
                QString("Motor Map: (%1°, %2°)").arg(m_last.phi2, 0, 'f', 1).arg(m_last.phi3, 0, 'f', 1));
        }
        if (m_view && m_follow->isChecked())
            m_view->setLookAtCentre(m_last.body.xyz.x(), m_last.body.xyz.y(), 0.4);  // keeps the orbit's angles
    }
}

void MainWindow::updatePlots() {
    if (m_samples.empty())
        return;
    const double dt = m_samples.size() > 1 ? m_samples[1].t - m_samples[0].t : 0.01;
    std::vector<std::array<bool, 6>> contact, cmd;
    QVector<double> t, v, ref;
    // The speed over the preceding two cycles, in the robot's own body lengths (physics/derived.h).
    WindowedSpeed speed(2 * stepPeriodS(), m_last.bodyLengthMm);
    for (std::size_t k = 0; k < m_samples.size(); ++k) {
        const SimSample& s = m_samples[k];
        contact.push_back(s.contact);
        cmd.push_back(s.stanceCommanded);
        t.push_back(s.t);
        ref.push_back(s.vRef);
        v.push_back(speed.add(s.t, s.x, s.y));
        if (!std::isfinite(v.back())) {  // not enough history yet: no point (Qwt draws NaN badly)
            v.pop_back();
            t.pop_back();
            ref.pop_back();
        }
    }
    // Stepping diagram: the last 10 s.
    const std::size_t keep = std::min<std::size_t>(contact.size(), std::size_t(10.0 / dt));
    std::vector<std::array<bool, 6>> c10(contact.end() - long(keep), contact.end()),
        m10(cmd.end() - long(keep), cmd.end());
    m_stepping->setContacts(m_samples[m_samples.size() - keep].t, dt, c10, &m10);
    m_stepping->replot();
    if (m_replay ? m_replay->learning() : m_learnMode->currentIndex() != 0)
        m_speed->setSeries("reference", t, ref, QColor(200, 0, 0), TimeSeriesPlot::Style::Line, Qt::DashLine);
    m_speed->setSeries("speed", t, v, QColor(0, 0, 0));
    m_speed->replot();
    m_cnnPanel->setSamples(m_samples);
    // Phase portrait (last 3 s) and each leg's lag behind L1 from the command cells' angles.
    QVector<double> px, py;
    std::array<QVector<double>, 5> lags;
    QVector<double> tl;
    for (std::size_t k = 0; k < m_samples.size(); ++k) {
        const SimSample& smp = m_samples[k];
        if (smp.t >= m_samples.back().t - 3.0) {
            px.push_back(smp.cellX1[3]);
            py.push_back(smp.cellX2[3]);
        }
        if (k % 5 != 0)
            continue;
        tl.push_back(smp.t);
        const double l1Angle = std::atan2(smp.cellX2[3], smp.cellX1[3]);
        for (int j = 1; j < 6; ++j) {
            double lag = (l1Angle - std::atan2(smp.cellX2[3 + j], smp.cellX1[3 + j])) * 180.0 / 3.14159265358979323846;
            lag = std::fmod(lag + 720.0, 360.0);
            lags[j - 1].push_back(lag);
        }
    }
    m_portrait->setSeries("L1", px, py, TimeSeriesPlot::paletteColor(0));
    m_portrait->replot();
    for (int j = 1; j < 6; ++j)
        m_phases->setSeries(legName(kAllLegs[j]), tl, lags[j - 1], TimeSeriesPlot::paletteColor(j),
                            TimeSeriesPlot::Style::Markers);
    m_phases->replot();
}

void MainWindow::updateStatus() {
    if (m_replay) {
        QString s = QString("replay: %1   t = %2 s   frame %3 of %4   phases (%5°, %6°)")
                        .arg(QString::fromStdString(m_replay->recording().title()))
                        .arg(m_last.time, 0, 'f', 2)
                        .arg(m_timeline->frame() + 1)
                        .arg(m_timeline->frames())
                        .arg(m_last.phi2, 0, 'f', 0)
                        .arg(m_last.phi3, 0, 'f', 0);
        if (!m_learned.empty())
            s += QString("   iteration %1, %2 BL/s")
                     .arg(m_learned.back().it.index)
                     .arg(m_learned.back().it.speedBlS, 0, 'f', 3);
        if (!m_last.upright)
            s += "   FALLEN";
        if (!m_replay->recording().truncated().empty())
            s += "   (recording ends early: " + QString::fromStdString(m_replay->recording().truncated()) + ")";
        m_status->setText(s);
        return;
    }
    QString s = QString("t = %1 s   RTF %2   ").arg(m_last.time, 0, 'f', 2).arg(m_worker->realTimeFactor(), 0, 'f', 1);
    s += QString("phases (%1°, %2°)   ").arg(m_last.phi2, 0, 'f', 0).arg(m_last.phi3, 0, 'f', 0);
    s += m_worker->paused() ? "paused" : "running";
    s += QString("   Motor Map: %1").arg(m_learnMode->currentText());
    if (!m_learned.empty())
        s += QString(" (iteration %1, last speed %2 BL/s)")
                 .arg(m_learned.back().it.index)
                 .arg(m_learned.back().it.speedBlS, 0, 'f', 3);
    if (!m_last.upright)
        s += "   FALLEN";
    if (const QString w = m_bound->warning(); !w.isEmpty())
        s += "   " + w;
    const std::string err = m_worker->error();
    if (!err.empty())
        s += "   " + QString::fromStdString(err);
    m_status->setText(s);
    reportNewError(err);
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

void MainWindow::saveScreenshot() {
    const QString f = QFileDialog::getSaveFileName(this, "Save screenshot", "hexafly.png", "PNG (*.png)");
    if (f.isEmpty())
        return;
    if (!grab().save(f))
        QMessageBox::warning(this, "Screenshot", "Could not write " + f);
}

TimeSeriesPlot* MainWindow::cnnPlot() const {
    return m_cnnPanel->plot();
}

std::vector<std::pair<QwtPlot*, QString>> MainWindow::plots() const {
    return {{m_stepping, "stepping"},    {m_speed, "speed"},
            {m_cnnPanel->plot(), "cnn"}, {m_portrait, "portrait"},
            {m_phases, "leg_phases"},    {m_mapIn, "motor_map_in"},
            {m_mapOut, "motor_map_out"}, {m_lattice, "motor_map_lattice"}};
}

std::vector<MainWindow::ExportJob> MainWindow::exportJobs(const QString& dir) const {
    std::vector<ExportJob> jobs;
    for (const auto& [plot, name] : plots()) {
        for (const char* suffix : {".png", ".svg", ".pdf"}) {
            const QString file = dir + "/" + name + suffix;
            jobs.push_back({name + suffix, [plot = plot, file] { exportPlot(plot, file); }});
        }
        const QString file = dir + "/" + name + ".csv";
        jobs.push_back({name + ".csv", [plot = plot, file] { exportPlotData(plot, file); }});
    }
    jobs.push_back({"samples.csv", [this, dir] { exportSamplesCsv(dir + "/samples.csv"); }});
    return jobs;
}

QStringList MainWindow::exportAllPlots(const QString& dir) const {
    QStringList written;
    for (const ExportJob& j : exportJobs(dir)) {
        j.write();
        written << j.name;
    }
    return written;
}

void MainWindow::exportPlots() {
    const QString dir = QFileDialog::getExistingDirectory(this, "Export every plot (PNG, SVG, PDF, CSV) to folder");
    if (dir.isEmpty())
        return;
    // One file per turn of the event loop (each takes 10-50 ms; all at once blocked the
    // interface for ~300 ms in the GUI monkey test): progress in the status bar.
    auto jobs = std::make_shared<std::vector<ExportJob>>(exportJobs(dir));
    using Step = std::function<void(std::size_t)>;
    auto next = std::make_shared<Step>();
    // The pending timer holds the chain; the chain itself holds only a weak reference.
    *next = [this, jobs, weak = std::weak_ptr<Step>(next), dir](std::size_t k) {
        if (k == jobs->size()) {
            statusBar()->showMessage(QString("wrote %1 files to %2").arg(jobs->size()).arg(dir), 8000);
            return;
        }
        try {
            (*jobs)[k].write();
        } catch (const std::exception& e) {
            QMessageBox::warning(this, "Export", e.what());
            return;
        }
        statusBar()->showMessage(QString("exporting plots: %1 of %2").arg(k + 1).arg(jobs->size()));
        QTimer::singleShot(0, this, [step = weak.lock(), k] { (*step)(k + 1); });
    };
    (*next)(0);
}

}  // namespace hexafly
