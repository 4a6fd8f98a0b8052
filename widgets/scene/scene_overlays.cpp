#include "widgets/scene/scene_overlays.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <osg/Geode>
#include <osg/LineWidth>
#include <osg/ShapeDrawable>

namespace hexafly {

namespace {

constexpr std::size_t kTrailPoints = 3000;  // about 10 minutes at one point per 0.2 mm

osg::ref_ptr<osg::Geometry> lines(GLenum mode, float width) {
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setUseDisplayList(false);
    g->setUseVertexBufferObjects(true);
    g->setDataVariance(osg::Object::DYNAMIC);
    g->setVertexArray(new osg::Vec3Array);
    g->setColorArray(new osg::Vec4Array, osg::Array::BIND_PER_VERTEX);
    g->addPrimitiveSet(new osg::DrawArrays(mode, 0, 0));
    osg::StateSet* ss = g->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    ss->setAttributeAndModes(new osg::LineWidth(width));
    return g;
}

void setLines(osg::Geometry* g, const std::vector<osg::Vec3>& pts, const std::vector<osg::Vec4>& colours) {
    auto* v = static_cast<osg::Vec3Array*>(g->getVertexArray());
    auto* c = static_cast<osg::Vec4Array*>(g->getColorArray());
    v->assign(pts.begin(), pts.end());
    c->assign(colours.begin(), colours.end());
    v->dirty();
    c->dirty();
    static_cast<osg::DrawArrays*>(g->getPrimitiveSet(0))->setCount(GLsizei(pts.size()));
    g->dirtyBound();
}

osg::ref_ptr<osg::MatrixTransform> sphere(float r, const osg::Vec4& colour) {
    auto* d = new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), r));
    d->setColor(colour);
    auto* g = new osg::Geode;
    g->addDrawable(d);
    osg::ref_ptr<osg::MatrixTransform> xf = new osg::MatrixTransform;
    xf->addChild(g);
    return xf;
}

osg::Vec3 v3(const Eigen::Vector3d& p, double z) {
    return osg::Vec3(float(p.x()), float(p.y()), float(z));
}

}  // namespace

SceneOverlays::SceneOverlays(const SensorConfig& sensors, double nearMm, double bodyLength, double weight)
    : m_sensors(sensors), m_nearMm(nearMm), m_bodyLength(bodyLength), m_weight(std::max(weight, 1e-12)),
      m_root(new osg::Switch) {
    auto geode = [](osg::Geometry* g) {
        auto* n = new osg::Geode;
        n->addDrawable(g);
        return n;
    };
    m_rays = lines(GL_LINES, 2);
    m_root->addChild(geode(m_rays.get()), false);
    auto* contacts = new osg::Group;  // a red dot under each foot that touches
    for (int j = 0; j < kLegCount; ++j) {
        m_feet[j] = sphere(0.07f, osg::Vec4(0.9f, 0.1f, 0.1f, 1));
        m_footSwitches[j] = new osg::Switch;
        m_footSwitches[j]->addChild(m_feet[j].get(), false);
        contacts->addChild(m_footSwitches[j].get());
    }
    m_root->addChild(contacts, true);
    auto* support = new osg::Group;
    m_support = lines(GL_LINE_LOOP, 2);
    support->addChild(geode(m_support.get()));
    m_com = sphere(0.09f, osg::Vec4(1.0f, 0.8f, 0.0f, 1));
    support->addChild(m_com.get());
    m_root->addChild(support, false);
    m_trail = lines(GL_LINE_STRIP, 2);
    m_root->addChild(geode(m_trail.get()), false);
    m_forces = lines(GL_LINES, 3);
    m_root->addChild(geode(m_forces.get()), false);
}

void SceneOverlays::set(Overlay o, bool on) {
    m_root->setValue(unsigned(o), on);
}

bool SceneOverlays::on(Overlay o) const {
    return m_root->getValue(unsigned(o));
}

void SceneOverlays::update(const SimSnapshot& s) {
    // Head rays, horizontal from the front of the body, as the simulation casts them.
    const Eigen::Vector3d fwd = s.body.rot.col(0);
    const double heading = std::atan2(fwd.y(), fwd.x());
    const Eigen::Vector3d origin = s.body.xyz + s.body.rot * Eigen::Vector3d(m_sensors.rayOriginForward, 0, 0);
    std::vector<osg::Vec3> pts;
    std::vector<osg::Vec4> cols;
    for (std::size_t i = 0; i < s.rayDistance.size() && i < m_sensors.rayAnglesDeg.size(); ++i) {
        const double a = heading + m_sensors.rayAnglesDeg[i] * 3.14159265358979 / 180.0;
        const double d = s.rayDistance[i];
        const osg::Vec4 c = d < m_nearMm ? osg::Vec4(0.9f, 0.1f, 0.1f, 1) : osg::Vec4(0.1f, 0.7f, 0.2f, 1);
        pts.push_back(v3(origin, origin.z()));
        pts.push_back(v3(origin + d * Eigen::Vector3d(std::cos(a), std::sin(a), 0), origin.z()));
        cols.insert(cols.end(), {c, c});
    }
    setLines(m_rays.get(), pts, cols);
    // Feet in contact.
    for (int j = 0; j < kLegCount; ++j) {
        m_feet[j]->setMatrix(osg::Matrix::translate(v3(s.footPosition[j], 0.0)));
        m_footSwitches[j]->setValue(0, s.footContact[j]);
    }
    // Support polygon (the feet in contact, in angular order round their centroid) and the
    // centre of mass's ground projection: yellow inside, red outside (negative margin).
    std::vector<Eigen::Vector3d> feet;
    for (int j = 0; j < kLegCount; ++j)
        if (s.footContact[j])
            feet.push_back(s.footPosition[j]);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& f : feet)
        c += f / double(feet.size());
    std::sort(feet.begin(), feet.end(), [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        return std::atan2(a.y() - c.y(), a.x() - c.x()) < std::atan2(b.y() - c.y(), b.x() - c.x());
    });
    pts.clear();
    cols.clear();
    for (const auto& f : feet) {
        pts.push_back(v3(f, 0.02));
        cols.push_back(osg::Vec4(0.95f, 0.75f, 0.0f, 1));
    }
    setLines(m_support.get(), pts, cols);
    m_com->setMatrix(osg::Matrix::translate(v3(s.centreOfMass, 0.02)));
    // Contact forces: an arrow from each loaded foot, with a head of two short strokes.
    pts.clear();
    cols.clear();
    const osg::Vec4 magenta(0.85f, 0.1f, 0.8f, 1);
    for (int j = 0; j < kLegCount; ++j) {
        // Saturating length: |F| / (|F| + W) body lengths (W the robot's weight): a foot that
        // carries the weight draws half a body length, the adhesion's peaks never more than one.
        const double mag = s.footForce[j].norm();
        const Eigen::Vector3d f =
            mag > 0 ? s.footForce[j] / mag * (m_bodyLength * mag / (mag + m_weight)) : Eigen::Vector3d::Zero().eval();
        if (f.norm() < 0.02)
            continue;
        const Eigen::Vector3d a = s.footPosition[j], b = a + f;
        const Eigen::Vector3d back = -0.25 * f, side = f.cross(Eigen::Vector3d::UnitX()).normalized() * 0.12 * f.norm();
        for (const Eigen::Vector3d& e :
             {a, b, b, Eigen::Vector3d(b + back + side), b, Eigen::Vector3d(b + back - side)})
            pts.push_back(v3(e, e.z()));
        cols.insert(cols.end(), 6, magenta);
    }
    setLines(m_forces.get(), pts, cols);
    // The thorax's trail on the floor; a jump (a reset, a seek) starts a new one.
    const osg::Vec3 here = v3(s.body.xyz, 0.015);
    if (!m_trailPoints.empty() && (here - m_trailPoints.back()).length() > 5.0f)
        m_trailPoints.clear();
    if (m_trailPoints.empty() || (here - m_trailPoints.back()).length() > 0.2f) {
        m_trailPoints.push_back(here);
        if (m_trailPoints.size() > kTrailPoints)
            m_trailPoints.pop_front();
        pts.assign(m_trailPoints.begin(), m_trailPoints.end());
        cols.assign(pts.size(), osg::Vec4(0.15f, 0.35f, 0.85f, 1));
        setLines(m_trail.get(), pts, cols);
    }
}

}  // namespace hexafly
