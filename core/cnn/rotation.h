// Planar rotation R(phi) of Eq. 5.7 and degree helpers.
#pragma once

#include <cmath>

#include "core/cnn/cell.h"

namespace hexafly {

constexpr double kPi = 3.14159265358979323846;

inline double degToRad(double deg) {
    return deg * kPi / 180.0;
}
inline double radToDeg(double rad) {
    return rad * 180.0 / kPi;
}

/// Wraps an angle in degrees into [0, 360).
inline double wrapDeg360(double deg) {
    double w = std::fmod(deg, 360.0);
    if (w < 0)
        w += 360.0;
    if (w >= 360.0)
        w -= 360.0;
    return w;
}

/// Wraps an angle in degrees into (-180, 180].
inline double wrapDeg180(double deg) {
    double w = wrapDeg360(deg);
    return w > 180.0 ? w - 360.0 : w;
}

/// R(phi) = [[cos, -sin], [sin, cos]]: counter-clockwise rotation by phi (degrees).
inline Mat2 rotationDeg(double phiDeg) {
    const double c = std::cos(degToRad(phiDeg));
    const double s = std::sin(degToRad(phiDeg));
    Mat2 r;
    r << c, -s, s, c;
    return r;
}

}  // namespace hexafly
