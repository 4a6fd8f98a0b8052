#include "physics/robot_description.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/io/text_file.h"

namespace hexafly {

using tinyxml2::XMLElement;

const LinkDescription* RobotDescription::link(const std::string& n) const {
    const int i = linkIndex(n);
    return i < 0 ? nullptr : &links[i];
}

int RobotDescription::linkIndex(const std::string& n) const {
    for (std::size_t i = 0; i < links.size(); ++i)
        if (links[i].name == n)
            return int(i);
    return -1;
}

Eigen::Matrix3d rpyToMatrix(double roll, double pitch, double yaw) {
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

namespace {

constexpr double kMaxMagnitude = 1e12;             // any number in a robot file
constexpr double kMaxCoordinate = 1e4;             // mm or rad: positions, orientations, axes, sizes
constexpr double kMinLength = 1e-4;                // mm: the smallest shape size (0.1 um)
constexpr double kMinMass = 1e-6, kMaxMass = 1e9;  // mg: 1 ng to 1 t

class Reader {
public:
    explicit Reader(std::string file) : m_file(std::move(file)) {}

    [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
        std::ostringstream s;
        s << m_file;
        if (e)
            s << ":" << e->GetLineNum();
        s << ": " << what;
        throw RobotFileError(s.str());
    }

    std::string attr(const XMLElement* e, const char* name, const std::string& ctx) const {
        const char* v = e->Attribute(name);
        if (!v)
            fail(e, ctx + ": <" + e->Name() + "> needs attribute '" + name + "'");
        return v;
    }

    double number(const XMLElement* e, const char* name, const std::string& ctx) const {
        const std::string text = attr(e, name, ctx);
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
            fail(e, ctx + ": <" + e->Name() + " " + name + "> is not a finite number: '" + text + "'");
        if (std::fabs(v) > kMaxMagnitude)  // mm, mg, s: nothing a robot needs is this large
            fail(e, ctx + ": <" + e->Name() + " " + name + "> = " + text + " is out of range (|value| <= 1e12)");
        return v;
    }

    double optionalNumber(const XMLElement* e, const char* name, double def, const std::string& ctx) const {
        return e->Attribute(name) ? number(e, name, ctx) : def;
    }

    Eigen::Vector3d vec3(const XMLElement* e, const char* name, const Eigen::Vector3d& def,
                         const std::string& ctx) const {
        const char* v = e->Attribute(name);
        if (!v)
            return def;
        std::istringstream in(v);
        Eigen::Vector3d r;
        std::string extra;
        if (!(in >> r.x() >> r.y() >> r.z()) || (in >> extra) || !r.allFinite())
            fail(e, ctx + ": <" + e->Name() + " " + name + "> needs three finite numbers, got '" + v + "'");
        // Positions (mm), angles (rad), axes and sizes: a bound that keeps ODE's geometry finite.
        if (r.cwiseAbs().maxCoeff() > kMaxCoordinate)
            fail(e, ctx + ": <" + e->Name() + " " + name + "> = '" + v + "' is out of range (each |value| <= 1e4)");
        return r;
    }

    Pose origin(const XMLElement* parent, const std::string& ctx) const {
        Pose p;
        if (const XMLElement* o = parent->FirstChildElement("origin")) {
            p.xyz = vec3(o, "xyz", Eigen::Vector3d::Zero(), ctx);
            const Eigen::Vector3d rpy = vec3(o, "rpy", Eigen::Vector3d::Zero(), ctx);
            p.rot = rpyToMatrix(rpy.x(), rpy.y(), rpy.z());
        }
        return p;
    }

    double positive(const XMLElement* e, const char* name, const std::string& ctx) const {
        const double v = number(e, name, ctx);
        if (v <= 0)
            fail(e, ctx + ": <" + e->Name() + " " + name + "> must be > 0, got " + attr(e, name, ctx));
        return v;
    }

    // A shape's size: in [1e-4, 1e4] mm.
    double length(const XMLElement* e, const char* name, const std::string& ctx) const {
        const double v = positive(e, name, ctx);
        if (v < kMinLength || v > kMaxCoordinate)
            fail(e, ctx + ": <" + e->Name() + " " + name + "> = " + attr(e, name, ctx) +
                        " mm is out of range ([1e-4, 1e4])");
        return v;
    }

    Shape shape(const XMLElement* e, const std::string& ctx) const {
        Shape s;
        if (const char* n = e->Attribute("name"))
            s.name = n;
        s.origin = origin(e, ctx);
        const XMLElement* g = e->FirstChildElement("geometry");
        if (!g || !g->FirstChildElement())
            fail(e, ctx + ": <" + e->Name() + "> needs a <geometry> with a shape");
        const XMLElement* k = g->FirstChildElement();
        const std::string kind = k->Name();
        if (kind == "sphere") {
            s.type = ShapeType::Sphere;
            s.radius = length(k, "radius", ctx);
        } else if (kind == "capsule") {
            s.type = ShapeType::Capsule;
            s.radius = length(k, "radius", ctx);
            s.length = length(k, "length", ctx);
        } else if (kind == "cylinder") {
            s.type = ShapeType::Cylinder;
            s.radius = length(k, "radius", ctx);
            s.length = length(k, "length", ctx);
        } else if (kind == "box") {
            s.type = ShapeType::Box;
            s.size = vec3(k, "size", Eigen::Vector3d::Zero(), ctx);
            if (!(s.size.array() >= kMinLength).all())
                fail(k, ctx + ": <box size> must be three numbers in [1e-4, 1e4] mm");
        } else if (kind == "mesh") {
            s.type = ShapeType::Mesh;
            s.mesh = attr(k, "filename", ctx);
        } else {
            fail(k, ctx + ": unknown geometry <" + kind + "> (known: sphere, capsule, cylinder, box, mesh)");
        }
        return s;
    }

    LinkDescription link(const XMLElement* e) const {
        LinkDescription l;
        l.line = e->GetLineNum();
        l.name = attr(e, "name", "link");
        const std::string ctx = "link '" + l.name + "'";
        const XMLElement* in = e->FirstChildElement("inertial");
        if (!in)
            fail(e, ctx + ": needs an <inertial> (every simulated link has mass)");
        l.inertialOrigin = origin(in, ctx);
        const XMLElement* m = in->FirstChildElement("mass");
        if (!m)
            fail(in, ctx + ": <inertial> needs <mass value>");
        l.mass = number(m, "value", ctx);
        if (!(l.mass >= kMinMass && l.mass <= kMaxMass))
            fail(m, ctx + ": mass must be in [1e-6, 1e9] mg, got " + attr(m, "value", ctx));
        const XMLElement* i = in->FirstChildElement("inertia");
        if (!i)
            fail(in, ctx + ": <inertial> needs <inertia>");
        const double ixx = number(i, "ixx", ctx), iyy = number(i, "iyy", ctx), izz = number(i, "izz", ctx);
        const double ixy = optionalNumber(i, "ixy", 0, ctx), ixz = optionalNumber(i, "ixz", 0, ctx),
                     iyz = optionalNumber(i, "iyz", 0, ctx);
        l.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
        const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(l.inertia).eigenvalues();
        if (ev.minCoeff() <= 0)
            fail(i, ctx + ": inertia matrix must be positive definite");
        if (ev(0) + ev(1) < ev(2) * (1 - 1e-9))
            fail(i, ctx + ": inertia violates the triangle inequality (no physical body has it)");
        // A body's radius of gyration about each principal axis, sqrt(I / m), lies between a
        // thousandth of the smallest and the largest size a shape may have; and no principal
        // moment is below 1e-6 of the largest (a rod 1000 times longer than thick has 6e-6).
        // Outside these ODE's integrator divides by almost nothing and faults inside a step.
        if (std::sqrt(ev(0) / l.mass) < kMinLength * 1e-3 || std::sqrt(ev(2) / l.mass) > kMaxCoordinate)
            fail(i, ctx + ": inertia does not fit the mass (each sqrt(I / m) must be in [1e-7, 1e4] mm)");
        if (ev(0) < 1e-6 * ev(2))
            fail(i, ctx + ": inertia is degenerate (smallest principal moment < 1e-6 of the largest)");
        for (const XMLElement* v = e->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
            l.visuals.push_back(shape(v, ctx));
        for (const XMLElement* c = e->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
            Shape s = shape(c, ctx);
            if (s.type == ShapeType::Mesh)
                fail(c, ctx + ": mesh collision shapes are not supported (use primitives; meshes are for visuals)");
            l.collisions.push_back(s);
        }
        return l;
    }

    JointDescription joint(const XMLElement* e) const {
        JointDescription j;
        j.line = e->GetLineNum();
        j.name = attr(e, "name", "joint");
        const std::string ctx = "joint '" + j.name + "'";
        const std::string type = attr(e, "type", ctx);
        if (type != "revolute")
            fail(e, ctx + ": type '" + type + "' is not supported (hexafly robots use revolute joints)");
        const XMLElement* p = e->FirstChildElement("parent");
        const XMLElement* c = e->FirstChildElement("child");
        if (!p || !c)
            fail(e, ctx + ": needs <parent link> and <child link>");
        j.parent = attr(p, "link", ctx);
        j.child = attr(c, "link", ctx);
        j.origin = origin(e, ctx);
        if (const XMLElement* a = e->FirstChildElement("axis")) {
            const Eigen::Vector3d axis = vec3(a, "xyz", Eigen::Vector3d::UnitX(), ctx);
            if (axis.norm() < 1e-9)
                fail(a, ctx + ": <axis xyz> must not be zero");
            j.axis = axis.normalized();
        }
        const XMLElement* lim = e->FirstChildElement("limit");
        if (!lim)
            fail(e, ctx + ": a revolute joint needs <limit lower upper effort velocity>");
        j.lower = number(lim, "lower", ctx);
        j.upper = number(lim, "upper", ctx);
        if (!(j.lower < j.upper) || j.lower <= -M_PI || j.upper >= M_PI)
            fail(lim, ctx + ": limits need -pi < lower < upper < pi (rad)");
        j.effort = positive(lim, "effort", ctx);
        j.velocity = positive(lim, "velocity", ctx);
        if (j.velocity > 1e4)
            fail(lim, ctx + ": <limit velocity> = " + attr(lim, "velocity", ctx) + " rad/s is out of range (<= 1e4)");
        if (const XMLElement* cmd = e->FirstChildElement("hexafly:command")) {
            j.command = attr(cmd, "name", ctx);
            j.zeroDeg = number(cmd, "zero_deg", ctx);
            if (std::fabs(j.zeroDeg) > 360)
                fail(cmd, ctx + ": <hexafly:command zero_deg> must be in [-360, 360] deg");
        }
        return j;
    }

private:
    std::string m_file;
};

// Exactly one root, put first; joints ordered parents before children (the links form a tree).
void orderAsTree(RobotDescription& d, const std::set<std::string>& children, const Reader& r, const XMLElement* robot) {
    std::vector<std::string> roots;
    for (const auto& l : d.links)
        if (!children.count(l.name))
            roots.push_back(l.name);
    if (roots.size() != 1)
        r.fail(robot, "the links must form one tree with a single root; roots found: " + std::to_string(roots.size()));
    const int rootIndex = d.linkIndex(roots[0]);
    std::rotate(d.links.begin(), d.links.begin() + rootIndex, d.links.begin() + rootIndex + 1);
    std::set<std::string> placed{roots[0]};
    std::vector<JointDescription> ordered;
    while (ordered.size() < d.joints.size()) {
        bool progress = false;
        for (const auto& j : d.joints)
            if (placed.count(j.parent) && !placed.count(j.child)) {
                placed.insert(j.child);
                ordered.push_back(j);
                progress = true;
            }
        if (!progress)
            r.fail(robot, "the joints contain a cycle");
    }
    d.joints = std::move(ordered);
}

// Every command a joint carries is one the controller drives, and every one it drives is mapped.
void checkCommands(const RobotDescription& d, const std::set<std::string>& commands,
                   const std::vector<std::string>& requiredCommands) {
    for (const auto& cmd : commands) {
        if (std::find(requiredCommands.begin(), requiredCommands.end(), cmd) == requiredCommands.end()) {
            const auto it = std::find_if(d.joints.begin(), d.joints.end(),
                                         [&](const JointDescription& j) { return j.command == cmd; });
            std::ostringstream s;
            s << d.file << ":" << it->line << ": joint '" << it->name << "': unknown command '" << cmd
              << "' (the controller drives L1..R3 .coxa/.femur/.tibia)";
            throw RobotFileError(s.str());
        }
    }
    for (const auto& req : requiredCommands)
        if (!commands.count(req))
            throw RobotFileError(d.file + ": no joint is driven by controller command '" + req +
                                 "' (add <hexafly:command name=\"" + req + "\" zero_deg=...> to a joint)");
}

}  // namespace

RobotDescription loadRobotDescription(const std::string& file, const std::vector<std::string>& requiredCommands) {
    const std::string text = readTextFileOr<RobotFileError>(file, "robot");
    return parseRobotDescription(text, file, requiredCommands);
}

RobotDescription parseRobotDescription(const std::string& xml, const std::string& file,
                                       const std::vector<std::string>& requiredCommands) {
    Reader r(file);
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
        std::ostringstream s;
        s << file << ":" << doc.ErrorLineNum() << ": malformed XML: " << doc.ErrorStr();
        throw RobotFileError(s.str());
    }
    const XMLElement* robot = doc.FirstChildElement("robot");
    if (!robot)
        r.fail(doc.RootElement(), "the root element must be <robot>");
    RobotDescription d;
    d.file = file;
    d.name = r.attr(robot, "name", "robot");
    const XMLElement* model = robot->FirstChildElement("hexafly:model");
    if (!model)
        r.fail(robot, "needs <hexafly:model body_length=...> (the length that speeds are normalised by)");
    d.bodyLength = r.length(model, "body_length", "hexafly:model");

    std::map<std::string, int> linkLine;
    for (const XMLElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
        LinkDescription l = r.link(e);
        if (!linkLine.emplace(l.name, l.line).second)
            r.fail(e,
                   "link '" + l.name + "' is defined twice (first on line " + std::to_string(linkLine[l.name]) + ")");
        d.links.push_back(std::move(l));
    }
    if (d.links.empty())
        r.fail(robot, "the robot has no <link>");

    std::set<std::string> jointNames, children, commands;
    for (const XMLElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
        JointDescription j = r.joint(e);
        const std::string ctx = "joint '" + j.name + "'";
        if (!jointNames.insert(j.name).second)
            r.fail(e, ctx + " is defined twice");
        if (!d.link(j.parent))
            r.fail(e, ctx + ": unknown parent link '" + j.parent + "'");
        if (!d.link(j.child))
            r.fail(e, ctx + ": unknown child link '" + j.child + "'");
        if (!children.insert(j.child).second)
            r.fail(e, ctx + ": link '" + j.child + "' already has a parent joint");
        if (!j.command.empty() && !commands.insert(j.command).second)
            r.fail(e, ctx + ": command '" + j.command + "' is mapped to two joints");
        d.joints.push_back(std::move(j));
    }
    orderAsTree(d, children, r, robot);
    checkCommands(d, commands, requiredCommands);
    return d;
}

}  // namespace hexafly
