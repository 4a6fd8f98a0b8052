// MainWindow's 3D scene: built from a robot, an arena and the head sensors (the live
// simulation's or a recording's), drawn as a fly or as the plain shapes, with the overlays
// the View menu switches.
#include <QAction>
#include <QElapsedTimer>
#include <QMenu>
#include <QTimer>
#include <osg/Group>

#include "physics/hexapod.h"
#include "widgets/scene/osg_view_widget.h"
#include "widgets/scene/robot_scene.h"
#include "widgets/workbench/control_panel.h"
#include "widgets/workbench/main_window.h"

namespace hexafly {

void MainWindow::buildView(const SimulationConfig& config) {
    m_view = new OsgViewWidget;
    rebuildScene(config);
    m_view->setHome(-6.0, -6.5, 4.5, -0.6, 0.0, 0.4);  // behind-left, above: floor and legs visible
    setCentralWidget(m_view);
    auto* viewTimer = new QTimer(this);  // the 3D view runs at up to 60 Hz from the latest snapshot
    viewTimer->setObjectName("viewTimer");
    viewTimer->setInterval(16);
    connect(viewTimer, &QTimer::timeout, this, [this] {
        takeLatestSnapshot();
        showSnapshotInView();
    });
    viewTimer->start();
}

// The scene is the drawing thread's once shown: it moves to a copy of the snapshot there.
void MainWindow::showSnapshotInView() {
    if (!m_view)
        return;
    if (m_haveSnapshot && m_scene)
        m_view->postLatest([scene = m_scene, snapshot = m_last] { scene->update(snapshot); });
    m_view->requestFrame();
}

std::vector<double> MainWindow::frameTimesMs() const {
    return m_view ? m_view->frameTimesMs() : std::vector<double>{};
}

std::uint64_t MainWindow::framesDrawn() const {
    return m_view ? m_view->framesDrawn() : 0;
}

// The 3D scene for a new robot or arena (nothing without an OpenGL view).
void MainWindow::rebuildScene(const SimulationConfig& c) {
    if (m_view)
        rebuildScene(loadRobotDescription(c.robotFile, jointChannelNames()), c.arena, c.sensors);
}

void MainWindow::follow() {
    if (m_view && m_panel->followsRobot())
        m_view->setLookAtCentre(m_last.body.xyz.x(), m_last.body.xyz.y(), 0.4);  // keeps the orbit's angles
}

void MainWindow::rebuildScene(const RobotDescription& robot, const ArenaConfig& arena, const SensorConfig& sensors) {
    if (!m_view)
        return;
    m_sceneSource = {robot, arena, sensors};
    m_scene = std::make_shared<RobotScene>(robot, arena, sensors, m_worker->spec().avoidance.triggerDistanceMm,
                                           m_flyLook ? RobotScene::Look::Fly : RobotScene::Look::Shapes);
    for (int o = 0; o < kOverlayCount; ++o)  // not shown yet: still this thread's to change
        m_scene->setOverlay(Overlay(o), m_overlayOn[std::size_t(o)]);
    if (m_haveSnapshot)
        m_scene->update(m_last);
    m_view->setSceneData(m_scene->root());
}

void MainWindow::buildSceneMenu() {
    m_viewMenu->addSeparator();
    auto* fly = m_viewMenu->addAction("Draw the robot as a fly");
    fly->setCheckable(true);
    fly->setChecked(m_flyLook);
    fly->setToolTip("Off: the plain collision and visual shapes of the robot description");
    fly->setEnabled(m_view != nullptr);
    connect(fly, &QAction::toggled, this, [this](bool on) {
        m_flyLook = on;
        rebuildScene(m_sceneSource.robot, m_sceneSource.arena, m_sceneSource.sensors);
    });
    const std::pair<Overlay, const char*> overlays[] = {
        {Overlay::Rays, "Overlay: head rays"},
        {Overlay::Contacts, "Overlay: feet in contact"},
        {Overlay::Support, "Overlay: centre of mass and support polygon"},
        {Overlay::Trail, "Overlay: the thorax's trail"},
        {Overlay::Forces, "Overlay: contact forces on the feet"}};
    for (const auto& [o, label] : overlays) {
        auto* a = m_viewMenu->addAction(label);
        a->setCheckable(true);
        a->setChecked(m_overlayOn[std::size_t(o)]);
        a->setEnabled(m_view != nullptr);
        a->setObjectName(QString("overlay%1").arg(int(o)));
        connect(a, &QAction::toggled, this, [this, o = o](bool on) {
            m_overlayOn[std::size_t(o)] = on;
            if (m_scene)
                m_view->post([scene = m_scene, o, on] { scene->setOverlay(o, on); });
        });
    }
}

}  // namespace hexafly
