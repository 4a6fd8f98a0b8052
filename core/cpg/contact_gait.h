// The gait the feet walk, read from the ground contacts alone (what Fig. 5.7's stepping
// diagram shows): each leg's lag behind L1 from the midpoints of its stance bouts, its duty
// factor, the phase pair (phi2, phi3) those lags make, and the nearest gait of Table 5.1. The
// CPG imposes its phases on the joints; the feet may step otherwise (a slipping foot, a turn,
// a leg that stays down), so this is a measurement, not the command. (Midpoints, not
// touchdowns: the swing gates keep a foot down past AEP and PEP by a different phase for
// each leg pair, which shifts touchdowns against one another by up to 27 deg but leaves the
// bout's midpoint where the CPG put it.)
#pragma once

#include <array>
#include <deque>
#include <optional>

#include "core/cpg/gait.h"
#include "core/cpg/legs.h"
#include "core/io/state_archive.h"

namespace hexafly {

/// A measured phase pair within this many degrees (torus distance) of a gait of Table 5.1 is
/// that gait; farther from all three, a free gait.
inline constexpr double kNamedGaitRadiusDeg = 30.0;

struct ContactGaitReading {
    /// phi2, phi3 from the legs' lags: the circular means of L2's lag and R2's lag + 180,
    /// of L3's lag and R3's lag - 180 (the CPG's contralateral antiphase, cpg/gait.h).
    PhasePair phases;
    std::array<double, kLegCount> lagsDeg{};  ///< each leg's stance midpoint's lag behind L1's
    std::array<double, kLegCount> duty{};     ///< fraction of the last cycles each foot was down
    Gait nearest = Gait::G1;
    double distanceDeg = 0;  ///< torus distance from `phases` to the nearest gait
    bool named() const { return distanceDeg <= kNamedGaitRadiusDeg; }
};

class ContactGaitMeter {
public:
    /// Lags and duty factors are averaged over the last `cycles` complete cycles of L1 (from
    /// one of its stance midpoints to the next). A stance bout is a foot down with lifts
    /// shorter than 0.1 of the stepping period `periodS` merged into it, and at least 0.2 of
    /// the period long (a swinging foot that taps the ground is not a stance).
    explicit ContactGaitMeter(int cycles = 2, double periodS = 1.5);

    /// One sample per step: which feet touch the ground at time t (s).
    void update(double t, const std::array<bool, kLegCount>& contact);
    /// Forget the cycles seen (e.g. a robot put back on its feet).
    void reset();
    /// A new stepping period (a live change): the cycles seen belong to the old one, so they
    /// are forgotten too.
    void setPeriod(double periodS);
    double period() const { return m_periodS; }
    /// nullopt until every leg has ended a stance bout in the last complete cycles, and when
    /// L1 has not ended one for two of its cycles (the feet stopped stepping).
    std::optional<ContactGaitReading> reading() const;

    template <class Ar> void state(Ar& ar) {
        ar(m_touchdown, m_liftoff, m_mids, m_down, m_cycleStart, m_haveCycle, m_duties, m_last, m_lastT);
    }

private:
    /// Leg j's bout [m_touchdown, m_liftoff] has ended: its midpoint, and for L1 a cycle.
    void endBout(int j);

    int m_cycles;
    double m_periodS;
    std::array<double, kLegCount> m_touchdown{};       ///< the current bout's start (NaN: in the air)
    std::array<double, kLegCount> m_liftoff{};         ///< its foot's lift, pending a merge (NaN: down)
    std::array<std::deque<double>, kLegCount> m_mids;  ///< the last stance bouts' midpoints (s)
    std::array<double, kLegCount> m_down{};            ///< contact time since L1's last midpoint
    double m_cycleStart = 0;
    bool m_haveCycle = false;
    std::deque<std::array<double, kLegCount>> m_duties;  ///< per complete cycle, newest last
    std::array<bool, kLegCount> m_last{};
    double m_lastT = 0;
};

/// Time spent in each gait over a run: Table 5.1's three (within kNamedGaitRadiusDeg), free,
/// and unread (no reading yet, or the robot not upright), and how far the feet's phases were
/// from the CPG's.
struct ContactGaitTally {
    std::array<double, 3> namedS{};  ///< G1, G2, G3
    double freeS = 0, unreadS = 0;
    double commandGapSumDeg = 0;  ///< sum over read steps of the distance, contacts to command
    double readS = 0;
    void add(double dt, const std::optional<ContactGaitReading>& r, const PhasePair& commanded);
    double meanCommandGapDeg() const;

    template <class Ar> void state(Ar& ar) { ar(namedS, freeS, unreadS, commandGapSumDeg, readS); }
};

}  // namespace hexafly
