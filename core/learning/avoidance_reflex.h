// The reflexive path of Fig. 5.3 (docs/MODEL.md §1): when the head's distance rays see an
// obstacle closer than the trigger distance, turn towards the freer side (the inner side's
// stride reversed or shortened, the outer side's kept: the session sets the legs' stride
// factors) until the ray has been clear for an extra cycle and at least the minimum turning
// time has passed. A turn that does not clear the way within stuckCycles (the robot is wedged,
// e.g. in a corner) gives way to backing up for backUpCycles (every leg's stride reversed: the
// robot walks backwards), then a turn to the other side (by default it turns the other way at
// once: backing up into a corner can jam the legs). While it acts, Motor Map learning is
// inhibited.
#pragma once

#include "core/cpg/primitives.h"
#include "core/io/state_archive.h"

namespace hexafly {

struct AvoidanceParams {
    double triggerDistanceMm = 3.75;  ///< 1.5 BL [hexafly's, the paper is silent]
    double minTurnCycles = 2.0;       ///< turn at least this long [hexafly's, the paper is silent]
    double clearCycles = 1.0;         ///< ...and until the front ray is clear this long
    double stuckCycles = 6.0;         ///< a turn still blocked after this long backs up [hexafly's]
    double backUpCycles = 0.0;        ///< how long it backs up first; 0: just turn the other way [hexafly's]
    /// While turning, the inner side's stride factor (CpgController::setStrideFactor): -1
    /// reverses it (turning on the spot); 0 steps in place (a pivot about the
    /// inner legs).
    double innerStride = -1.0;
    /// ...and the outer side's: 1 walks it on as before; with innerStride = -outerStride the
    /// turn stays on the spot at a smaller amplitude.
    double outerStride = 1.0;
    /// How the factors reach the legs: the whole leg or the coxa alone, in swing or at once.
    StrideChange strideChange{true, true};
    double stepPeriodS = 1.5;
    bool enabled = true;
    /// For the learning session: a robot wedged (its turn blocked both ways) is lifted, faced to
    /// the arena's centre and put down where it was [hexafly's, the paper is silent]; false: the
    /// reflex goes on trying one side and the other.
    bool wedgeLift = true;
};

class AvoidanceReflex {
public:
    explicit AvoidanceReflex(const AvoidanceParams& p) : m_p(p) {}

    static constexpr int kBackUp = 2;
    /// Rays: left (+20 deg), front, right (-20 deg) distances in mm. Returns the turning side:
    /// +1 turn left (flip the left legs), -1 turn right, kBackUp back up (flip all), 0 walk normally.
    int update(double tS, double leftMm, double frontMm, double rightMm);

    bool active() const { return m_side != 0; }
    const AvoidanceParams& params() const { return m_p; }
    /// A new stepping period (a live change): the reflex's durations, counted in cycles, follow
    /// it from now on (a turn under way keeps the time it has already turned).
    void setStepPeriod(double s) { m_p.stepPeriodS = s; }
    int side() const { return m_side; }
    int events() const { return m_events; }
    /// Times a blocked turn had to back up or turn the other way.
    int escapes() const { return m_escapes; }
    /// Ends the current manoeuvre (e.g. after the robot was moved): walk normally.
    void cancel() { m_side = 0; }

    /// Checkpoint state (io/state_archive.h): the members that change while it runs.
    template <class Ar> void state(Ar& ar) { ar(m_side, m_events, m_escapes, m_nextSide, m_since, m_clearSince); }

private:
    AvoidanceParams m_p;
    int m_side = 0;
    int m_events = 0;
    int m_escapes = 0;
    int m_nextSide = 0;  ///< the side to turn to after backing up
    double m_since = 0;
    double m_clearSince = -1;
};

}  // namespace hexafly
