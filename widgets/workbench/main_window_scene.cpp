// MainWindow's 3D scene: built from a robot, an arena and the head sensors (the live
// simulation's or a recording's), drawn as a fly or as the plain shapes, with the overlays
// the View menu switches.
#include "workbench/main_window.h"

#include <QAction>
#include <QMenu>
#include <osg/Group>

#include "scene/osg_view_widget.h"
#include "scene/robot_scene.h"

namespace hexafly {

void MainWindow::rebuildScene(const RobotDescription& robot, const ArenaConfig& arena, const SensorConfig& sensors) {
    if (!m_view)
        return;
    m_sceneSource = {robot, arena, sensors};
    m_scene = std::make_unique<RobotScene>(robot, arena, sensors, m_worker->spec().avoidance.triggerDistanceMm,
                                           m_flyLook ? RobotScene::Look::Fly : RobotScene::Look::Shapes);
    for (int o = 0; o < kOverlayCount; ++o)
        m_scene->setOverlay(Overlay(o), m_overlayOn[std::size_t(o)]);
    m_view->setSceneData(m_scene->root());
    if (m_haveSnapshot)
        m_scene->update(m_last);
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
                m_scene->setOverlay(o, on);
        });
    }
}

}  // namespace hexafly
