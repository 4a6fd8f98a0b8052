// Everything a viewer or logger needs about one instant of the simulation, copied out after
// a step. Plain values: safe to hand to another thread.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/cnn/cell.h"
#include "core/cpg/command_network.h"
#include "core/cpg/legs.h"
#include "physics/hexapod.h"
#include "physics/robot_description.h"

namespace hexafly {

struct SimSnapshot {
    std::int64_t step = 0;                                   ///< physics steps done
    double time = 0;                                         ///< s, = step * dt
    double bodyLengthMm = 0;                                 ///< the robot's own body length (the BL of speeds)
    Pose body;                                               ///< root link frame in the world (mm)
    Eigen::Vector3d bodyVelocity = Eigen::Vector3d::Zero();  ///< mm/s
    double headingDeg = 0;                                   ///< yaw of the body's x axis, deg
    double rollDeg = 0, pitchDeg = 0;
    bool upright = true;                                    ///< body z axis within 60 deg of vertical
    std::vector<Pose> links;                                ///< every link frame, description order
    std::array<bool, kLegCount> footContact{};              ///< measured: foot touches the environment
    std::array<bool, kLegCount> stanceCommanded{};          ///< CPG: coxa neuron retracting
    std::array<bool, kLegCount> footHeld{};                 ///< tarsal adhesion pulled the foot in the last step
    std::array<Eigen::Vector3d, kLegCount> footPosition{};  ///< world frame, mm
    /// Contact force on each foot over the last step (mg mm/s^2 = nN, world frame; ODE's joint
    /// feedback, including the adhesion's reaction; zero in the air).
    std::array<Eigen::Vector3d, kLegCount> footForce{};
    Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero();  ///< whole robot, world frame, mm
    /// Static stability margin (mm): distance from the centre of mass's ground projection to
    /// the nearest edge of the support polygon of the feet in contact; negative outside it.
    double stabilityMarginMm = 0;
    std::array<double, kJointChannels> jointAngleDeg{};  ///< controller convention
    std::array<double, kJointChannels> jointTargetDeg{};
    std::vector<double> rayDistance;  ///< mm, per head ray; the ray length when clear
    std::array<Vec2, kCommandCells> commandCells{};
    double phi2 = 0, phi3 = 0;  ///< deg, current phases
    int contactCount = 0;       ///< contact joints this step
};

}  // namespace hexafly
