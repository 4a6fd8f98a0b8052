// The leg kinematic model the primitives were designed on (docs/MODEL.md §4, §5): a vertical leg
// plane yawing about the coxa base, a coxa link at a fixed -60 deg elevation, femur and tibia
// pitching in the plane, and a rigid tarsus bent +35 deg from the tibia. Lengths in mm.
// Frame: thorax origin, x forward, y left, z up from the ground.
#pragma once

#include <Eigen/Core>

#include "core/cpg/legs.h"
#include "core/cpg/primitives.h"

namespace hexafly {

struct LegGeometry {
    double baseX = 0;          ///< mm, coxa base, forward of the thorax origin
    double baseY = 0;          ///< mm, coxa base, to the left (mirrored for right legs)
    double baseHeight = 0.55;  ///< mm, coxa base above the ground
    double coxaLength = 0;     ///< mm
    double femurLength = 0;    ///< mm (incl. trochanter)
    double tibiaLength = 0;    ///< mm
    double tarsusLength = 0;   ///< mm (tarsomeres 1-5)
    double tarsusBendDeg = 35.0;
};

/// NeuroMechFly-proportioned geometry (docs/MODEL.md §5) (left side).
LegGeometry defaultLegGeometry(LegType type);

/// Tarsus-tip position for the given leg-plane angles.
Eigen::Vector3d footPosition(const LegGeometry& g, const LegAngles& a, bool leftSide);

}  // namespace hexafly
