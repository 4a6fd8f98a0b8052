// Shared by the Motor Map tests: a map whose lattice tiles the phase torus (input e and the
// phases, fixed input weights, signed error-scaled steps, as the default map), and its input
// at given phases.
#pragma once

#include <cmath>

#include "learning/motor_map.h"

namespace hexafly::maptest {

inline MotorMapParams tiledMapParams() {
    MotorMapParams p;
    p.inputDim = 5;
    p.tiledAngleRadius = 0.1;
    p.inputFixed = true;
    p.errorScaledSteps = true;
    p.signedSteps = true;
    p.errorScaleBlS = 0.25;
    return p;
}

/// The map's input at phases (phi2, phi3) deg, error e (BL/s).
inline MotorMap::Vec at(double phi2, double phi3, double e = 0.25) {
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    MotorMap::Vec v(5);
    v << e, 0.1 * std::cos(phi2 * kDeg), 0.1 * std::sin(phi2 * kDeg), 0.1 * std::cos(phi3 * kDeg),
        0.1 * std::sin(phi3 * kDeg);
    return v;
}

}  // namespace hexafly::maptest
