// Asymptotic (time) phase of a cell state on its limit cycle, in degrees: 0 at p* (the cycle's
// crossing of x2 = 0 with x1 > 0), increasing uniformly in time at 360 per period.
// The cycle's geometric angle atan2(x2, x1) runs up to ~3 deg ahead of or behind the time phase
// (docs/MODEL.md §4); this map removes that distortion so instantaneous lags between cells are exact
// on the cycle. Built once by integrating the free cell over one period.
#pragma once

#include <vector>

#include "core/cnn/cell.h"

namespace hexafly {

class CyclePhase {
public:
    explicit CyclePhase(const CellParams& p, int samples = 3600);
    /// Time phase of x in [0, 360), from its geometric angle.
    double phaseDeg(const Vec2& x) const;

private:
    std::vector<double> m_angle;  ///< geometric angle (deg, unwrapped, increasing) at uniform time phases
};

}  // namespace hexafly
