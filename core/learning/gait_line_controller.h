// A classical speed controller that needs no learning, the baseline against which the paper's
// claim that "a non-linear mapping provided by the MM is needed" is measured
// (docs/MODEL.md §3). It moves the phases along the gait line, the straight line through
// Table 5.1's gaits G3 (180, 0), G2 (240, 120) and G1 (270, 180), continued past G1 to the
// corner (360, 360) = (0, 0) where a side's legs step together:
//     (phi2, phi3) = (180 + 180 u, 360 u),   u in [0, 1]   (G3: u = 0, G2: 1/3, G1: 1/2).
// Table 5.1's speeds fall from G3 (0.77 BL/s) to G1 (0.6) along it, so one sign serves the
// whole line: after every measured window, an integral law u += gain (v - v_ref), u clamped to
// [0, 1] (no wind-up past the ends); the phases step towards the line's point at u, the step
// shortened (not turned) to at most Table 5.2's |lambda| <= 40 deg per phase (the map's own
// bound), so phases on the line stay on it and a start off it (e.g. Fig. 5.10's fastest
// point) joins it in a few windows.
#pragma once

#include "core/cpg/gait.h"

namespace hexafly {

struct GaitLineParams {
    /// u per BL/s of error: 1.5 is half the dead-beat gain of Table 5.1's slope from G3 to G1
    /// (0.17 BL/s over u = 0.5), so the loop stays stable where the line is up to 4x steeper.
    double gain = 1.5;
    double maxStepDeg = 40.0;  ///< largest increment of either phase per window (Table 5.2's lambda)
};

/// The gait line's point at u (wrapped to [0, 360)).
PhasePair gaitLinePoint(double u);
/// The u in [0, 1] whose point is nearest p on the torus.
double nearestGaitLineU(const PhasePair& p);

class GaitLineController {
public:
    /// Throws std::invalid_argument when the gain is not positive or the step not in (0, 180].
    explicit GaitLineController(const GaitLineParams& p = {});

    /// The increment for the window just measured (error = v - v_ref, BL/s) from the current
    /// phases. The first call (or the first after restart()) starts from the point of the line
    /// nearest the phases and moves u from there.
    PhaseIncrement step(double errorBlS, const PhasePair& current);
    /// The last step's trial failed (a fall): u goes back to where it was before it.
    void undo() { m_u = m_uBefore; }
    /// The plant's phases were set anew: the next step starts from them again.
    void restart() { m_started = false; }

    double u() const { return m_u; }
    const GaitLineParams& params() const { return m_p; }

    template <class Ar> void state(Ar& ar) { ar(m_started, m_u, m_uBefore); }

private:
    GaitLineParams m_p;
    bool m_started = false;
    double m_u = 0, m_uBefore = 0;
};

}  // namespace hexafly
