// Gaits as phase pairs (Table 5.1) and the per-leg lags they imply.
// phi2 = lag of L2 behind L1, phi3 = lag of L3 behind L1, degrees. The front pair is fixed
// (R1 lags L1 by 180), and the middle and hind pairs are contralateral antiphase:
//   L1 0, R1 180, L2 phi2, R2 phi2 - 180, L3 phi3, R3 phi3 + 180   (mod 360).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "core/cpg/legs.h"

namespace hexafly {

struct PhasePair {
    double phi2 = 270.0;  ///< deg, lag of L2 behind L1, in [0, 360)
    double phi3 = 180.0;  ///< deg, lag of L3 behind L1, in [0, 360)
};

/// A phase increment (what the Motor Map outputs): added to the current pair, never set.
struct PhaseIncrement {
    double dphi2 = 0.0;  ///< deg
    double dphi3 = 0.0;  ///< deg
};

enum class Gait { G1, G2, G3 };

/// Table 5.1 presets: G1 (270, 180), G2 (240, 120), G3 tripod (180, 0).
PhasePair gaitPhases(Gait gait);
const char* gaitName(Gait gait);
std::optional<Gait> parseGait(const std::string& name);

/// The signed difference to - from of two phases on the circle, in [-180, 180] deg.
double phaseDiffDeg(double to, double from);
/// The distance (deg) between two phase pairs on the torus.
double phaseDistanceDeg(const PhasePair& a, const PhasePair& b);

/// Adds an increment and wraps both phases into [0, 360).
PhasePair applyIncrement(const PhasePair& p, const PhaseIncrement& inc);

/// Lag of every leg behind L1 (degrees in [0, 360)), in kAllLegs order.
std::array<double, kLegCount> legLags(const PhasePair& p);

}  // namespace hexafly
