// What can be drawn over the robot, each switched on or off: the head rays (green, red when
// nearer than the reflex's threshold), the feet in contact, the centre of mass with the
// support polygon of the feet in contact, the thorax's trail on the floor, and the contact
// force on each foot as an arrow (|F| / (|F| + weight) body lengths). Moved from
// snapshots. Built on any thread; once shown, changed only on the thread that draws the
// view (scene/osg_view_widget.h).
#pragma once

#include <array>
#include <deque>

#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osg/Switch>
#include <osg/ref_ptr>

#include "physics/snapshot.h"
#include "physics/world_config.h"

namespace hexafly {

enum class Overlay { Rays, Contacts, Support, Trail, Forces };
inline constexpr int kOverlayCount = 5;

class SceneOverlays {
public:
    /// nearMm: the reflex's trigger distance (a ray nearer than it is drawn red); bodyLength
    /// (mm) and weight (nN) scale the force arrows.
    SceneOverlays(const SensorConfig& sensors, double nearMm, double bodyLength, double weight);
    osg::Node* root() const { return m_root.get(); }
    void set(Overlay o, bool on);
    bool on(Overlay o) const;
    void update(const SimSnapshot& s);

private:
    SensorConfig m_sensors;
    double m_nearMm, m_bodyLength, m_weight;
    osg::ref_ptr<osg::Switch> m_root;
    osg::ref_ptr<osg::Geometry> m_rays, m_support, m_trail, m_forces;
    osg::ref_ptr<osg::MatrixTransform> m_com;
    std::array<osg::ref_ptr<osg::MatrixTransform>, kLegCount> m_feet;
    std::array<osg::ref_ptr<osg::Switch>, kLegCount> m_footSwitches;
    std::deque<osg::Vec3> m_trailPoints;
};

}  // namespace hexafly
