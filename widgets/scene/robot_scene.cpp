#include "widgets/scene/robot_scene.h"

#include <algorithm>

#include <osg/Geode>
#include <osg/Light>
#include <osg/LightSource>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>
#include <osg/Switch>

#include "widgets/scene/fly_geometry.h"
#include "widgets/scene/osg_pose.h"

namespace hexafly {

namespace {
// The robot's weight (nN) at Earth's gravity, for the force arrows' scale.
double weightOf(const RobotDescription& robot) {
    double m = 0;
    for (const LinkDescription& l : robot.links)
        m += l.mass;
    return m * 9810.0;
}

osg::ref_ptr<osg::Node> shapeNode(const Shape& s, const osg::Vec4& color) {
    osg::ref_ptr<osg::Shape> shape;
    switch (s.type) {
    case ShapeType::Sphere: shape = new osg::Sphere(osg::Vec3(), float(s.radius)); break;
    case ShapeType::Capsule: shape = new osg::Capsule(osg::Vec3(), float(s.radius), float(s.length)); break;
    case ShapeType::Cylinder: shape = new osg::Cylinder(osg::Vec3(), float(s.radius), float(s.length)); break;
    case ShapeType::Box:
        shape = new osg::Box(osg::Vec3(), float(s.size.x()), float(s.size.y()), float(s.size.z()));
        break;
    case ShapeType::Mesh: return nullptr;  // meshes: not drawn yet (primitives carry the geometry)
    }
    auto* hints = new osg::TessellationHints;
    hints->setDetailRatio(0.6f);
    auto* drawable = new osg::ShapeDrawable(shape.get(), hints);
    drawable->setColor(color);
    auto* geode = new osg::Geode;
    geode->addDrawable(drawable);
    auto* xf = new osg::MatrixTransform(toOsg(s.origin));
    xf->addChild(geode);
    return xf;
}

osg::ref_ptr<osg::Node> box(double x, double y, double z, double sx, double sy, double sz, const osg::Vec4& color) {
    auto* d =
        new osg::ShapeDrawable(new osg::Box(osg::Vec3(float(x), float(y), float(z)), float(sx), float(sy), float(sz)));
    d->setColor(color);
    auto* g = new osg::Geode;
    g->addDrawable(d);
    return g;
}
}  // namespace

RobotScene::RobotScene(const RobotDescription& robot, const ArenaConfig& arena, const SensorConfig& sensors,
                       double nearMm, Look look)
    : m_look(look), m_overlays(sensors, nearMm, robot.bodyLength, weightOf(robot)) {
    m_root = new osg::Group;
    // Arena: floor tiles (a checkerboard helps to see motion), walls, obstacles.
    const double half = arena.walls ? arena.size / 2 : 40.0;
    const double tile = 5.0;
    for (double x = -half; x < half - 1e-9; x += tile)
        for (double y = -half; y < half - 1e-9; y += tile) {
            const bool dark = (int(std::floor((x + half) / tile)) + int(std::floor((y + half) / tile))) % 2 == 0;
            m_root->addChild(box(x + tile / 2, y + tile / 2, -0.05, tile, tile, 0.1,
                                 dark ? osg::Vec4(0.80f, 0.82f, 0.85f, 1) : osg::Vec4(0.90f, 0.91f, 0.93f, 1)));
        }
    if (arena.walls) {
        const double t = arena.wallThickness, h = arena.wallHeight, len = arena.size + 2 * t;
        const osg::Vec4 wall(0.55f, 0.60f, 0.68f, 1);
        m_root->addChild(box(half + t / 2, 0, h / 2, t, len, h, wall));
        m_root->addChild(box(-half - t / 2, 0, h / 2, t, len, h, wall));
        m_root->addChild(box(0, half + t / 2, h / 2, len, t, h, wall));
        m_root->addChild(box(0, -half - t / 2, h / 2, len, t, h, wall));
    }
    for (const Obstacle& o : arena.obstacles)
        m_root->addChild(box(o.x, o.y, o.height / 2, o.sizeX, o.sizeY, o.height, osg::Vec4(0.75f, 0.45f, 0.30f, 1)));

    // Robot: one transform per link with its visual shapes.
    for (std::size_t i = 0; i < robot.links.size(); ++i) {
        const LinkDescription& l = robot.links[i];
        const osg::Vec4 color = i == 0 ? osg::Vec4(0.55f, 0.35f, 0.20f, 1) : osg::Vec4(0.25f, 0.22f, 0.20f, 1);
        osg::ref_ptr<osg::MatrixTransform> xf = new osg::MatrixTransform;
        for (const Shape& s : l.visuals) {
            osg::ref_ptr<osg::Node> n = look == Look::Fly ? flyShapeNode(s, l.name, i == 0) : nullptr;
            if (!n)
                n = shapeNode(s, color);
            if (n)
                xf->addChild(n.get());
        }
        if (i == 0 && look == Look::Fly)
            if (auto wings = foldedWings(l.visuals))
                xf->addChild(wings.get());
        m_root->addChild(xf.get());
        m_links.push_back(xf);
    }
    // A soft shadow under the body, about the size of its footprint.
    m_shadow = new osg::MatrixTransform;
    m_shadow->addChild(blobShadow(float(0.65 * robot.bodyLength), float(0.42 * robot.bodyLength)).get());
    m_root->addChild(m_shadow.get());
    m_root->addChild(m_overlays.root());
}

RobotScene::~RobotScene() = default;

osg::Group* RobotScene::root() const {
    return m_root.get();
}

void RobotScene::update(const SimSnapshot& s) {
    for (std::size_t i = 0; i < m_links.size() && i < s.links.size(); ++i)
        m_links[i]->setMatrix(toOsg(s.links[i]));
    const double heading = s.headingDeg * 3.14159265358979 / 180.0;  // the shadow: centred under the thorax
    const Eigen::Vector3d centre = s.body.xyz + s.body.rot * Eigen::Vector3d(-0.5 * s.bodyLengthMm * 0.3, 0, 0);
    m_shadow->setMatrix(osg::Matrix::rotate(float(heading), osg::Vec3(0, 0, 1)) *
                        osg::Matrix::translate(float(centre.x()), float(centre.y()), 0.01f));
    m_overlays.update(s);
}

}  // namespace hexafly
