// The reflexive path of Fig. 5.3 (SPEC §3.6): when the head's distance rays see an obstacle
// closer than the trigger distance, turn on the spot (the coxa gain of one side's legs is
// flipped, so they protract in stance and the body yaws) towards the freer side, until the
// ray has been clear for an extra cycle and at least the minimum turning time has passed.
// While it acts, Motor Map learning is inhibited.
#pragma once

namespace hexafly {

struct AvoidanceParams {
    double triggerDistanceMm = 3.75;  ///< 1.5 BL [SPEC proposal]
    double minTurnCycles = 2.0;       ///< turn at least this long [SPEC proposal]
    double clearCycles = 1.0;         ///< ...and until the front ray is clear this long
    double stepPeriodS = 1.5;
    bool enabled = true;
};

class AvoidanceReflex {
public:
    explicit AvoidanceReflex(const AvoidanceParams& p) : m_p(p) {}

    /// Rays: left (+20 deg), front, right (-20 deg) distances in mm. Returns the turning side:
    /// +1 turn left (flip the left legs), -1 turn right, 0 walk normally.
    int update(double tS, double leftMm, double frontMm, double rightMm);

    bool active() const { return m_side != 0; }
    int side() const { return m_side; }
    int events() const { return m_events; }

private:
    AvoidanceParams m_p;
    int m_side = 0;
    int m_events = 0;
    double m_since = 0;
    double m_clearSince = -1;
};

}  // namespace hexafly
