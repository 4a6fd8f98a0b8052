// An optional confinement of the Motor Map's phases (φ2, φ3) to a box of the torus
// [the paper's "within the set of stable gaits G1, G2, G3", read as in docs/MODEL.md §2]. The map still
// acts by increments; a phase pushed past an edge is reflected back inside (or, with
// confine(), stops at the edge). Each range is [lo, hi] in degrees
// with 0 <= lo < 360 and lo < hi < lo + 360 (hi may pass 360 to wrap through 0).
#pragma once

#include "core/cpg/gait.h"

namespace hexafly {

struct PhaseRange {
    double lo = 0, hi = 360;
    bool contains(double phiDeg) const;
    /// phi if inside, else the nearer edge (wrapped to [0, 360)).
    double confine(double phiDeg) const;
    /// phi if inside, else mirrored back inside at the nearer edge (an overshoot o past an edge
    /// lands o inside it; at most the range's width).
    double reflect(double phiDeg) const;
};

struct PhaseBox {
    bool enabled = false;
    PhaseRange phi2, phi3;
    PhasePair confine(const PhasePair& p) const;
    PhasePair reflect(const PhasePair& p) const;
    bool contains(const PhasePair& p) const;
};

/// Throws std::invalid_argument naming the range when it is not a valid [lo, hi].
void validatePhaseBox(const PhaseBox& box);

}  // namespace hexafly
