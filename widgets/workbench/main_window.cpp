#include "workbench/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <cmath>

#include "plots/figure_export.h"
#include "plots/stepping_diagram_plot.h"
#include "plots/time_series_plot.h"
#include "scene/osg_view_widget.h"
#include "scene/robot_scene.h"

#include <osg/Group>

namespace hexafly {

MainWindow::MainWindow(const SimulationConfig& config, std::uint64_t seed, bool glAvailable)
    : m_worker(std::make_unique<SimWorker>(config, seed)), m_seed(seed) {
    setWindowTitle("hexafly — CNN-CPG hexapod workbench");
    if (glAvailable) {
        m_view = new OsgViewWidget;
        const RobotDescription desc = loadRobotDescription(config.robotFile, jointChannelNames());
        m_scene = std::make_unique<RobotScene>(desc, config.arena);
        m_view->setSceneData(m_scene->root());
        m_view->setHome(-6.0, -6.5, 4.5, -0.6, 0.0, 0.4);  // behind-left, above: floor and legs visible
        m_view->setFrameCallback([this] {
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
    m_status = new QLabel;
    statusBar()->addPermanentWidget(m_status, 1);
    QSettings settings("hexafly", "workbench");
    restoreGeometry(settings.value("geometry").toByteArray());
    restoreState(settings.value("state").toByteArray());
    m_timer = new QTimer(this);
    m_timer->setInterval(40);  // 25 Hz: plots and the 3D view redraw at the GUI's rate, not per step
    connect(m_timer, &QTimer::timeout, this, [this] { refresh(); });
    m_timer->start();
    m_play->setChecked(true);  // the workbench opens running; Space pauses
}

MainWindow::~MainWindow() { m_worker.reset(); }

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
        m_worker->setPaused(!on);
        m_play->setText(on ? "Pause" : "Play");
    });
    auto* step = new QAction("Step", this);
    step->setShortcut(QKeySequence("S"));
    step->setShortcutContext(Qt::ApplicationShortcut);
    connect(step, &QAction::triggered, this, [this] { m_worker->stepOnce(1); });
    auto* reset = new QAction("Reset", this);
    reset->setShortcut(QKeySequence("Ctrl+R"));
    connect(reset, &QAction::triggered, this, [this] {
        SimulationConfig c = m_worker->config();
        c.controller.phases = {double(m_phi2->value()), double(m_phi3->value())};
        c.controller.stepPeriodS = m_period->value();
        m_samples.clear();
        m_worker->reset(c, m_seed);
    });
    for (QAction* a : {m_play, step, reset}) {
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
    QMenu* file = menuBar()->addMenu("&File");
    auto* shot = file->addAction("Save screenshot…", this, [this] { saveScreenshot(); });
    shot->setShortcut(QKeySequence("Ctrl+Shift+S"));
    auto* exp = file->addAction("Export plots…", this, [this] { exportPlots(); });
    exp->setShortcut(QKeySequence("Ctrl+E"));
    file->addSeparator();
    auto* quit = file->addAction("Quit", this, [this] { close(); });
    quit->setShortcut(QKeySequence::Quit);
}

void MainWindow::buildDocks() {
    setDockNestingEnabled(true);
    auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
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
    m_period->setRange(0.3, 10.0);
    m_period->setSingleStep(0.1);
    m_period->setSuffix(" s");
    m_period->setValue(m_worker->config().controller.stepPeriodS);
    connect(m_period, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
            [this](double v) { m_worker->post([v](Simulation& s) { s.controller().setStepPeriod(v); }); });
    form->addRow("stepping period", m_period);
    m_follow = new QCheckBox("camera follows the robot");
    m_follow->setChecked(true);
    form->addRow("", m_follow);
    dock("Controls", "controlsDock", controls, Qt::LeftDockWidgetArea);

    m_stepping = new SteppingDiagramPlot("Stepping diagram (contact black, CPG stance grey)");
    m_stepping->setMinimumSize(300, 170);
    dock("Stepping diagram", "steppingDock", m_stepping, Qt::BottomDockWidgetArea);
    m_speed = new TimeSeriesPlot("Speed (BL/s, over the last 2 cycles)");
    m_speed->setAxisTitles("time (s)", "BL/s");
    m_speed->setAxisScale(QwtPlot::yLeft, 0.0, 1.2);
    m_speed->setMinimumSize(300, 150);
    dock("Speed", "speedDock", m_speed, Qt::RightDockWidgetArea);
    m_cnn = new TimeSeriesPlot("CNN command cells x1");
    m_cnn->setAxisTitles("time (s)", "x1");
    m_cnn->setAxisScale(QwtPlot::yLeft, -1.2, 1.2);
    m_cnn->setMinimumSize(300, 150);
    dock("CNN states", "cnnDock", m_cnn, Qt::RightDockWidgetArea);
}

void MainWindow::setPhasesFromUi(double phi2, double phi3) {
    m_worker->post([phi2, phi3](Simulation& s) { s.controller().setPhases({phi2, phi3}); });
    m_phiLabel->setText(QString("imposed (%1°, %2°)").arg(phi2).arg(phi3));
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
    std::vector<SimSample> fresh;
    m_worker->drainSamples(&fresh);
    for (const SimSample& s : fresh)
        m_samples.push_back(s);
    while (!m_samples.empty() && m_samples.back().t - m_samples.front().t > m_bufferS)
        m_samples.pop_front();
    if (m_worker->takeSnapshot(&m_last, &m_snapshotSeen)) {
        m_haveSnapshot = true;
        if (m_view && m_follow->isChecked())
            m_view->setLookAtCentre(m_last.body.xyz.x(), m_last.body.xyz.y(), 0.4);  // keeps the orbit's angles
    }
    if (!fresh.empty())
        updatePlots();
    updateStatus();
    if (m_view)
        m_view->update();
}

void MainWindow::updatePlots() {
    if (m_samples.empty())
        return;
    const double dt = m_samples.size() > 1 ? m_samples[1].t - m_samples[0].t : 0.01;
    std::vector<std::array<bool, 6>> contact, cmd;
    QVector<double> t, v;
    std::array<QVector<double>, 6> cells;
    const double window = 2 * m_worker->config().controller.stepPeriodS;
    for (std::size_t k = 0; k < m_samples.size(); ++k) {
        const SimSample& s = m_samples[k];
        contact.push_back(s.contact);
        cmd.push_back(s.stanceCommanded);
        t.push_back(s.t);
        for (int c = 0; c < 6; ++c)
            cells[c].push_back(s.cellX1[3 + c]);
        // speed over the preceding window
        std::size_t back = k;
        while (back > 0 && s.t - m_samples[back - 1].t <= window)
            --back;
        const double span = s.t - m_samples[back].t;
        v.push_back(span > 0.5 * window ? std::hypot(s.x - m_samples[back].x, s.y - m_samples[back].y) / span / 2.5
                                        : std::nan(""));
    }
    // Stepping diagram: the last 10 s.
    const std::size_t keep = std::min<std::size_t>(contact.size(), std::size_t(10.0 / dt));
    std::vector<std::array<bool, 6>> c10(contact.end() - long(keep), contact.end()), m10(cmd.end() - long(keep), cmd.end());
    m_stepping->setContacts(m_samples[m_samples.size() - keep].t, dt, c10, &m10);
    m_stepping->replot();
    m_speed->setSeries("speed", t, v, QColor(0, 0, 0));
    m_speed->replot();
    for (int c = 0; c < 6; ++c)
        m_cnn->setSeries(legName(kAllLegs[c]), t, cells[c], TimeSeriesPlot::paletteColor(c));
    m_cnn->replot();
}

void MainWindow::updateStatus() {
    QString s = QString("t = %1 s   RTF %2   ").arg(m_last.time, 0, 'f', 2).arg(m_worker->realTimeFactor(), 0, 'f', 1);
    s += QString("phases (%1°, %2°)   ").arg(m_last.phi2, 0, 'f', 0).arg(m_last.phi3, 0, 'f', 0);
    s += m_worker->paused() ? "paused" : "running";
    if (!m_last.upright)
        s += "   FALLEN";
    const std::string err = m_worker->error();
    if (!err.empty())
        s += "   " + QString::fromStdString(err);
    m_status->setText(s);
}

void MainWindow::saveScreenshot() {
    const QString f = QFileDialog::getSaveFileName(this, "Save screenshot", "hexafly.png", "PNG (*.png)");
    if (f.isEmpty())
        return;
    if (!grab().save(f))
        QMessageBox::warning(this, "Screenshot", "Could not write " + f);
}

void MainWindow::exportPlots() {
    const QString dir = QFileDialog::getExistingDirectory(this, "Export plots to folder");
    if (dir.isEmpty())
        return;
    try {
        exportPlot(m_stepping, dir + "/stepping.svg");
        exportPlot(m_speed, dir + "/speed.svg");
        exportPlot(m_cnn, dir + "/cnn.svg");
        exportPlot(m_stepping, dir + "/stepping.png");
        exportPlot(m_speed, dir + "/speed.png");
        exportPlot(m_cnn, dir + "/cnn.png");
    } catch (const std::exception& e) {
        QMessageBox::warning(this, "Export", e.what());
    }
}

}  // namespace hexafly
