// A robot as read from its description file (URDF, plus two hexafly elements): links with
// inertia and shapes, revolute joints with limits and their controller command mapping.
// Plain data; physics/hexapod.cpp turns it into ODE bodies and joints.
// Units are the file's: hexafly's robots use mm, mg, s (force nN, torque nN*mm).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hexafly {

/// Bad robot file: the message names the file, the line and the field.
struct RobotFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Pose {
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
    Pose operator*(const Pose& o) const { return {xyz + rot * o.xyz, rot * o.rot}; }
    Pose inverse() const { return {-(rot.transpose() * xyz), rot.transpose()}; }
};

enum class ShapeType { Sphere, Capsule, Cylinder, Box, Mesh };

struct Shape {
    std::string name;
    ShapeType type = ShapeType::Sphere;
    Pose origin;                                     ///< in the link frame
    double radius = 0;                               ///< sphere, capsule, cylinder
    double length = 0;                               ///< capsule (cylinder part), cylinder; along local y
    Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box
    std::string mesh;                                ///< mesh file (visual only)
};

struct LinkDescription {
    std::string name;
    double mass = 0;
    Pose inertialOrigin;                                ///< COM and principal frame, in the link frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, in the inertial frame
    std::vector<Shape> visuals;
    std::vector<Shape> collisions;
    int line = 0;
};

struct JointDescription {
    std::string name;
    std::string parent, child;
    Pose origin;                                      ///< child link frame at q = 0, in the parent frame
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit, in the joint (child) frame
    double lower = 0, upper = 0;                      ///< rad
    double effort = 0;                                ///< max torque (servo FMax)
    double velocity = 0;                              ///< rad/s, servo speed limit
    std::string command;                              ///< controller channel, e.g. "L1.femur"
    double zeroDeg = 0;                               ///< q = command - zeroDeg
    int line = 0;
};

struct RobotDescription {
    std::string file;
    std::string name;
    double bodyLength = 0;                 ///< length unit; speeds are reported in BL/s
    std::vector<LinkDescription> links;    ///< links[0] is the root
    std::vector<JointDescription> joints;  ///< in file order; parents before children

    const LinkDescription* link(const std::string& n) const;
    int linkIndex(const std::string& n) const;
};

/// Reads and validates a robot file. Throws RobotFileError.
/// requiredCommands: controller channels that must each be mapped to exactly one joint.
RobotDescription loadRobotDescription(const std::string& file, const std::vector<std::string>& requiredCommands);

/// The same from the file's text; `file` names it in the messages.
RobotDescription parseRobotDescription(const std::string& xml, const std::string& file,
                                       const std::vector<std::string>& requiredCommands);

/// URDF's fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpyToMatrix(double roll, double pitch, double yaw);

}  // namespace hexafly
