// The tangent basis of a contact's friction pyramid (ContactParams::Pyramid): ODE's
// dContactApprox1 bounds the friction force along two tangent directions separately,
// |F1|, |F2| <= mu N, a square pyramid. By default its sides lie along the world's axes; a
// sliding contact's may instead be turned so that direction 1 lies along its slip.
#pragma once

#include <cmath>
#include <optional>

#include <Eigen/Core>

namespace hexafly {

/// The unit direction of the tangential slip of a contact with unit normal `normal` whose
/// bodies move at `relativeVelocity` (mm/s) with respect to each other at the contact point;
/// none when the contact slides slower than `slidingSpeed` (it sticks) or the input is not finite.
inline std::optional<Eigen::Vector3d> slipDirection(const Eigen::Vector3d& normal,
                                                    const Eigen::Vector3d& relativeVelocity, double slidingSpeed) {
    const Eigen::Vector3d v = relativeVelocity - relativeVelocity.dot(normal) * normal;
    const double speed = v.norm();
    if (!(speed > slidingSpeed) || !std::isfinite(speed))
        return std::nullopt;
    return Eigen::Vector3d(v / speed);
}

}  // namespace hexafly
