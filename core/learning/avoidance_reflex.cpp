#include "core/learning/avoidance_reflex.h"

#include <algorithm>

namespace hexafly {

int AvoidanceReflex::update(double t, double left, double front, double right) {
    if (!m_p.enabled)
        return 0;
    const double nearest = std::min({left, front, right});
    if (m_side == 0) {
        if (nearest < m_p.triggerDistanceMm) {
            m_side = left >= right ? +1 : -1;  // towards the freer side
            m_since = t;
            m_clearSince = -1;
            ++m_events;
        }
        return m_side;
    }
    if (nearest >= m_p.triggerDistanceMm) {
        if (m_clearSince < 0)
            m_clearSince = t;
    } else {
        m_clearSince = -1;
    }
    const double period = m_p.stepPeriodS;
    if (m_side == kBackUp) {  // backing out of a blocked turn, then turning the other way
        if (t - m_since >= m_p.backUpCycles * period) {
            m_side = m_nextSide;
            m_since = t;
            m_clearSince = -1;
        }
        return m_side;
    }
    if (t - m_since >= m_p.minTurnCycles * period && m_clearSince >= 0 &&
        t - m_clearSince >= m_p.clearCycles * period) {
        m_side = 0;
    } else if (m_p.stuckCycles > 0 && t - m_since >= m_p.stuckCycles * period && m_clearSince < 0) {
        m_nextSide = -m_side;  // wedged: back up (if configured), then try the other side
        m_side = m_p.backUpCycles > 0 ? kBackUp : m_nextSide;
        m_since = t;
        ++m_escapes;
    }
    return m_side;
}

}  // namespace hexafly
