// The 3D scene of a simulation, built from the robot description and the arena config, and
// moved from snapshots (the physics owns no render node). GUI thread only.
#pragma once

#include <array>
#include <osg/ref_ptr>
#include <vector>

#include "robot_description.h"
#include "snapshot.h"
#include "world_config.h"

namespace osg {
class Group;
class MatrixTransform;
class Switch;
}  // namespace osg

namespace hexafly {

class RobotScene {
public:
    RobotScene(const RobotDescription& robot, const ArenaConfig& arena);
    ~RobotScene();
    osg::Group* root() const;
    /// Moves the links and the contact markers to the snapshot's state.
    void update(const SimSnapshot& s);

private:
    osg::ref_ptr<osg::Group> m_root;
    std::vector<osg::ref_ptr<osg::MatrixTransform>> m_links;
    std::array<osg::ref_ptr<osg::MatrixTransform>, kLegCount> m_markers;
    std::array<osg::ref_ptr<osg::Switch>, kLegCount> m_markerSwitches;
};

}  // namespace hexafly
