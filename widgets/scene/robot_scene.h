// The 3D scene of a simulation, built from the robot description and the arena config, and
// moved from snapshots (the physics owns no render node): the robot drawn as a fly (its
// shapes with a fly's look: scene/fly_geometry.h) or as its plain shapes, a soft shadow, and
// the overlays (scene/scene_overlays.h). Built on any thread; once shown, changed only on
// the thread that draws the view (scene/osg_view_widget.h).
#pragma once

#include <array>
#include <vector>

#include <osg/ref_ptr>

#include "physics/robot_description.h"
#include "physics/snapshot.h"
#include "physics/world_config.h"
#include "widgets/scene/scene_overlays.h"

namespace osg {
class Group;
class MatrixTransform;
class Switch;
}  // namespace osg

namespace hexafly {

class RobotScene {
public:
    enum class Look { Fly, Shapes };
    /// nearMm: the reflex's trigger distance, for the rays overlay.
    RobotScene(const RobotDescription& robot, const ArenaConfig& arena, const SensorConfig& sensors = {},
               double nearMm = 3.75, Look look = Look::Fly);
    ~RobotScene();
    osg::Group* root() const;
    /// Moves the links, the shadow and the overlays to the snapshot's state.
    void update(const SimSnapshot& s);
    void setOverlay(Overlay o, bool on) { m_overlays.set(o, on); }
    bool overlay(Overlay o) const { return m_overlays.on(o); }
    Look look() const { return m_look; }

private:
    Look m_look;
    osg::ref_ptr<osg::Group> m_root;
    std::vector<osg::ref_ptr<osg::MatrixTransform>> m_links;
    osg::ref_ptr<osg::MatrixTransform> m_shadow;
    SceneOverlays m_overlays;
};

}  // namespace hexafly
