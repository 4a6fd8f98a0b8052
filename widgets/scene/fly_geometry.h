// Geometry for the fly's look, generated from the robot description's own shapes so that the
// picture and the physics agree: surfaces of revolution (a capsule that tapers, with colours
// per ring for the abdomen's stripes), the compound eyes, folded translucent wings and a soft
// blob shadow. Built on any thread; once shown, changed only on the thread that draws the
// view (scene/osg_view_widget.h).
#pragma once

#include <functional>
#include <vector>

#include <osg/Geometry>
#include <osg/ref_ptr>

namespace osg {
class Node;
}

namespace hexafly {

struct Shape;

/// A ring of a surface of revolution about the local z axis.
struct ProfileRing {
    float z = 0, r = 0;
    osg::Vec4 colour;
};

/// The closed surface through the rings (ascending z, r >= 0), segments around, with normals.
osg::ref_ptr<osg::Geometry> revolvedSurface(const std::vector<ProfileRing>& rings, int segments = 20);

/// A capsule along z (cylinder length `length`, as osg::Capsule) whose radius goes from r0 at
/// -length/2 to r1 at +length/2, each end closed by a cap of its radius; colour(z) per ring.
/// capRings and bodyRings: the detail (thin leg segments need little).
std::vector<ProfileRing> taperedCapsule(float r0, float r1, float length,
                                        const std::function<osg::Vec4(float z)>& colour, int capRings = 6,
                                        int bodyRings = 12);

/// The node for a visual shape in the fly's look (name and link say what it is: head, thorax,
/// abdomen, a leg segment, a tarsus); nullptr for a mesh shape.
osg::ref_ptr<osg::Node> flyShapeNode(const Shape& s, const std::string& link, bool root);

/// Two translucent wings folded over the abdomen, in the root link's frame; sized from the
/// thorax and abdomen shapes of the root link (none when it has no abdomen).
osg::ref_ptr<osg::Node> foldedWings(const std::vector<Shape>& rootVisuals);

/// A soft elliptical shadow on the floor (semi-axes a along x, b along y), drawn unlit.
osg::ref_ptr<osg::Node> blobShadow(float a, float b);

}  // namespace hexafly
