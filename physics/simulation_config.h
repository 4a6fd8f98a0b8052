// What a simulation is built from: the robot file, the world, the arena, the sensors and the
// controller. Plain data with no ODE type, so experiment specifications and the workbench can
// hold one without seeing the physics engine.
#pragma once

#include <string>

#include "core/cpg/controller_config.h"
#include "physics/world_config.h"

namespace hexafly {

struct SimulationConfig {
    std::string robotFile;  ///< robot description (URDF); required
    WorldConfig world;
    ArenaConfig arena;
    SensorConfig sensors;
    ControllerConfig controller;
    double cpgWarmupS = 12.0;       ///< s of controller-only run before the robot moves (phase locking)
    double startX = 0, startY = 0;  ///< mm, body start position
    double startYawDeg = 0;         ///< deg, body start heading
    double dropHeight = 0.002;      ///< mm between the robot's lowest point and the floor at start
};

/// Checks a configuration; throws std::invalid_argument naming the field.
void validateSimulationConfig(const SimulationConfig& c);

}  // namespace hexafly
