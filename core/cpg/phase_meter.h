// Phase measurement: each leg's lag behind L1 from upward zero crossings of a per-leg signal
// (the command cells' x1 for the CPG, or any other oscillating channel).
// For every complete L1 cycle [t0, t1) the lag of leg j is 360 (tj - t0)/(t1 - t0), tj its
// crossing inside the cycle; the reported lag is the circular mean over the last cycles.
#pragma once

#include <array>
#include <deque>
#include <optional>

#include "core/cpg/legs.h"
#include "core/io/state_archive.h"

namespace hexafly {

class PhaseMeter {
public:
    explicit PhaseMeter(int cyclesToAverage = 4);

    void reset();
    /// Feeds one sample per leg at time t (s). Crossings are interpolated linearly between samples.
    void update(double t, const std::array<double, kLegCount>& signal);

    /// Lags in [0, 360), kAllLegs order; nullopt until enough complete cycles were seen.
    std::optional<std::array<double, kLegCount>> lagsDeg() const;
    /// Mean period of L1's last cycles (s); nullopt until two crossings were seen.
    std::optional<double> periodS() const;
    int cyclesToAverage() const { return m_cycles; }

    /// Checkpoint state (io/state_archive.h): the members that change while it runs.
    template <class Ar> void state(Ar& ar) { ar(m_hasPrevious, m_prevT, m_prev, m_crossings); }

private:
    int m_cycles;
    bool m_hasPrevious = false;
    double m_prevT = 0;
    std::array<double, kLegCount> m_prev{};
    std::array<std::deque<double>, kLegCount> m_crossings;
};

}  // namespace hexafly
