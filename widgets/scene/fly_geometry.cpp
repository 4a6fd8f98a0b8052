#include "widgets/scene/fly_geometry.h"

#include <cmath>

#include <Eigen/Geometry>
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/LightModel>
#include <osg/Material>
#include <osg/MatrixTransform>

#include "physics/robot_description.h"
#include "widgets/scene/osg_pose.h"

namespace hexafly {

namespace {

constexpr float kPi = 3.14159265358979f;

osg::ref_ptr<osg::Node> placed(osg::Geometry* g, const Pose& origin, float shininess) {
    auto* geode = new osg::Geode;
    geode->addDrawable(g);
    auto* mat = new osg::Material;
    mat->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
    mat->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.35f, 0.33f, 0.3f, 1));
    mat->setShininess(osg::Material::FRONT_AND_BACK, shininess);
    geode->getOrCreateStateSet()->setAttributeAndModes(mat);
    auto* xf = new osg::MatrixTransform(toOsg(origin));
    xf->addChild(geode);
    return xf;
}

void translucent(osg::StateSet* ss) {
    ss->setMode(GL_BLEND, osg::StateAttribute::ON);
    ss->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    ss->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0, 1, false));  // no depth writes
    ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
}

// Which end of a leg segment's capsule is distal: the one its midpoint lies towards from the
// link's joint (the link origin), along the capsule's axis.
bool distalIsPlusZ(const Shape& s) {
    const Eigen::Vector3d axis = s.origin.rot.col(2);
    return axis.dot(s.origin.xyz) >= 0;
}

bool endsWith(const std::string& s, const char* tail) {
    const std::string t(tail);
    return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

}  // namespace

osg::ref_ptr<osg::Geometry> revolvedSurface(const std::vector<ProfileRing>& rings, int segments) {
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    auto* v = new osg::Vec3Array;
    auto* n = new osg::Vec3Array;
    auto* c = new osg::Vec4Array;
    const std::size_t m = rings.size();
    for (std::size_t i = 0; i < m; ++i) {
        // The profile's normal: perpendicular to the neighbouring rings' chord.
        const ProfileRing& a = rings[i == 0 ? 0 : i - 1];
        const ProfileRing& b = rings[i + 1 < m ? i + 1 : m - 1];
        float dz = b.z - a.z, dr = b.r - a.r;
        const float len = std::sqrt(dz * dz + dr * dr);
        float nr = len > 0 ? dz / len : 1, nz = len > 0 ? -dr / len : 0;
        for (int k = 0; k <= segments; ++k) {
            const float phi = 2 * kPi * float(k) / float(segments);
            const float cx = std::cos(phi), sy = std::sin(phi);
            v->push_back(osg::Vec3(rings[i].r * cx, rings[i].r * sy, rings[i].z));
            n->push_back(osg::Vec3(nr * cx, nr * sy, nz));
            c->push_back(rings[i].colour);
        }
    }
    g->setVertexArray(v);
    g->setNormalArray(n, osg::Array::BIND_PER_VERTEX);
    g->setColorArray(c, osg::Array::BIND_PER_VERTEX);
    for (std::size_t i = 0; i + 1 < m; ++i) {
        auto* strip = new osg::DrawElementsUInt(GL_TRIANGLE_STRIP);
        for (int k = 0; k <= segments; ++k) {
            strip->push_back(unsigned(i * std::size_t(segments + 1) + std::size_t(k)));
            strip->push_back(unsigned((i + 1) * std::size_t(segments + 1) + std::size_t(k)));
        }
        g->addPrimitiveSet(strip);
    }
    return g;
}

std::vector<ProfileRing> taperedCapsule(float r0, float r1, float length,
                                        const std::function<osg::Vec4(float z)>& colour, int capRings, int bodyRings) {
    std::vector<ProfileRing> rings;
    const int cap = capRings;
    const float z0 = -length / 2, z1 = length / 2;
    for (int k = 0; k <= cap; ++k) {  // the lower cap, from its pole
        const float a = -kPi / 2 + kPi / 2 * float(k) / float(cap);
        const float z = z0 + r0 * std::sin(a);
        rings.push_back({z, r0 * std::cos(a), colour(z)});
    }
    const int body = bodyRings;
    for (int k = 1; k < body; ++k) {
        const float f = float(k) / float(body);
        const float z = z0 + f * length;
        rings.push_back({z, r0 + f * (r1 - r0), colour(z)});
    }
    for (int k = 0; k <= cap; ++k) {  // the upper cap, to its pole
        const float a = kPi / 2 * float(k) / float(cap);
        const float z = z1 + r1 * std::sin(a);
        rings.push_back({z, r1 * std::cos(a), colour(z)});
    }
    return rings;
}

osg::ref_ptr<osg::Node> flyShapeNode(const Shape& s, const std::string& link, bool root) {
    const float r = float(s.radius), len = float(s.length);
    const osg::Vec4 cuticle(0.62f, 0.42f, 0.22f, 1), dark(0.22f, 0.14f, 0.08f, 1), leg(0.30f, 0.21f, 0.13f, 1);
    if (s.type == ShapeType::Mesh)
        return nullptr;
    if (root && s.name == "head" && s.type == ShapeType::Sphere) {
        auto* group = new osg::Group;
        group->addChild(
            placed(revolvedSurface(taperedCapsule(r, r, 0, [&](float) { return cuticle; })).get(), s.origin, 30));
        // Compound eyes: two large red hemispheres on the sides of the head, slightly forward.
        for (int side : {-1, 1}) {
            Pose eye = s.origin;
            eye.xyz += s.origin.rot * Eigen::Vector3d(0.25 * r, side * 0.55 * r, 0.12 * r);
            eye.rot =
                s.origin.rot * Eigen::AngleAxisd(double(side) * kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
            const float er = 0.62f * r;
            group->addChild(placed(revolvedSurface(taperedCapsule(er, er, 0,
                                                                  [](float z) {
                                                                      return z > 0 ? osg::Vec4(0.70f, 0.06f, 0.05f, 1)
                                                                                   : osg::Vec4(0.5f, 0.04f, 0.04f, 1);
                                                                  }))
                                       .get(),
                                   eye, 90));
        }
        return group;
    }
    if (root && s.name == "abdomen" && s.type == ShapeType::Capsule) {
        // Stripes: dark bands across the abdomen, the tip darker.
        const float band = (len + 2 * r) / 7;
        return placed(revolvedSurface(taperedCapsule(r, r, len,
                                                     [&](float z) {
                                                         const int k = int(std::floor((z + len / 2 + r) / band));
                                                         return k % 2 == 1 ? dark : cuticle;
                                                     }))
                          .get(),
                      s.origin, 40);
    }
    if (s.type == ShapeType::Capsule) {
        // A leg segment: it tapers towards its distal end; a tarsus is thinner and paler.
        const bool tarsus = s.name == "tarsus";
        const bool segment = endsWith(link, "_coxa") || endsWith(link, "_femur") || endsWith(link, "_tibia") || tarsus;
        const float taper = segment ? (tarsus ? 0.55f : 0.72f) : 1.0f;
        const bool plus = distalIsPlusZ(s);
        const osg::Vec4 colour = root ? cuticle : tarsus ? osg::Vec4(0.42f, 0.30f, 0.18f, 1) : leg;
        const float r0 = plus ? r : r * taper, r1 = plus ? r * taper : r;
        // Thin segments: a coarser mesh (18 of them are drawn every frame).
        return placed(revolvedSurface(taperedCapsule(
                                          r0, r1, len, [&](float) { return colour; }, root ? 6 : 3, root ? 12 : 2),
                                      root ? 20 : 10)
                          .get(),
                      s.origin, root ? 30 : 60);
    }
    if (s.type == ShapeType::Sphere)
        return placed(revolvedSurface(taperedCapsule(r, r, 0, [&](float) { return root ? cuticle : leg; })).get(),
                      s.origin, 30);
    return nullptr;  // boxes and cylinders: RobotScene draws them plainly
}

osg::ref_ptr<osg::Node> foldedWings(const std::vector<Shape>& rootVisuals) {
    const Shape* thorax = nullptr;
    const Shape* abdomen = nullptr;
    for (const Shape& s : rootVisuals) {
        if (s.name == "thorax")
            thorax = &s;
        if (s.name == "abdomen")
            abdomen = &s;
    }
    if (!thorax || !abdomen)
        return nullptr;
    // From the back of the thorax's top to beyond the abdomen's tip.
    const double top = std::max(thorax->origin.xyz.z() + thorax->radius, abdomen->origin.xyz.z() + abdomen->radius);
    const double x0 = thorax->origin.xyz.x() - 0.2 * thorax->length;
    const double x1 = abdomen->origin.xyz.x() - 0.5 * abdomen->length - abdomen->radius - 0.15;
    const double a = (x0 - x1) / 2, b = 0.32 * a;
    auto* group = new osg::Group;
    for (int side : {-1, 1}) {
        osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
        auto* v = new osg::Vec3Array;
        auto* c = new osg::Vec4Array;
        v->push_back(osg::Vec3());
        c->push_back(osg::Vec4(0.85f, 0.88f, 0.95f, 0.30f));
        for (int k = 0; k <= 32; ++k) {
            const double t = 2 * kPi * k / 32.0;
            v->push_back(osg::Vec3(float(a * std::cos(t)), float(b * std::sin(t)), 0));
            c->push_back(osg::Vec4(0.75f, 0.78f, 0.88f, 0.40f));
        }
        g->setVertexArray(v);
        g->setColorArray(c, osg::Array::BIND_PER_VERTEX);
        auto* normals = new osg::Vec3Array;
        normals->push_back(osg::Vec3(0, 0, 1));
        g->setNormalArray(normals, osg::Array::BIND_OVERALL);
        g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_FAN, 0, GLsizei(v->size())));
        g->addPrimitiveSet(new osg::DrawArrays(GL_LINE_LOOP, 1, 32));  // the wing's edge vein
        auto* geode = new osg::Geode;
        geode->addDrawable(g.get());
        translucent(geode->getOrCreateStateSet());
        auto* twoSided = new osg::LightModel;  // lit from above and below
        twoSided->setTwoSided(true);
        geode->getOrCreateStateSet()->setAttributeAndModes(twoSided);
        // Folded: the wing's root at the thorax, its long axis backwards and a little outwards.
        const osg::Matrix m =
            osg::Matrix::translate(float(-a), 0, 0) * osg::Matrix::rotate(float(side) * 0.16f, osg::Vec3(0, 0, 1)) *
            osg::Matrix::translate(float(x0), float(side) * 0.05f, float(top + 0.02 + 0.01 * (side + 1)));
        auto* xf = new osg::MatrixTransform(m);
        xf->addChild(geode);
        group->addChild(xf);
    }
    return group;
}

osg::ref_ptr<osg::Node> blobShadow(float a, float b) {
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    auto* v = new osg::Vec3Array;
    auto* c = new osg::Vec4Array;
    const int rings = 6, segs = 32;
    for (int i = 0; i <= rings; ++i) {
        const float f = float(i) / float(rings);
        for (int k = 0; k <= segs; ++k) {
            const float t = 2 * kPi * float(k) / float(segs);
            v->push_back(osg::Vec3(f * a * std::cos(t), f * b * std::sin(t), 0));
            c->push_back(osg::Vec4(0, 0, 0, 0.38f * (1 - f * f)));  // soft edge
        }
    }
    g->setVertexArray(v);
    g->setColorArray(c, osg::Array::BIND_PER_VERTEX);
    for (int i = 0; i < rings; ++i) {
        auto* strip = new osg::DrawElementsUInt(GL_TRIANGLE_STRIP);
        for (int k = 0; k <= segs; ++k) {
            strip->push_back(unsigned(i * (segs + 1) + k));
            strip->push_back(unsigned((i + 1) * (segs + 1) + k));
        }
        g->addPrimitiveSet(strip);
    }
    auto* geode = new osg::Geode;
    geode->addDrawable(g.get());
    osg::StateSet* ss = geode->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    translucent(ss);
    return geode;
}

}  // namespace hexafly
