#include "core/cpg/contact_gait.h"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <limits>

#include "core/cnn/rotation.h"

namespace hexafly {

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The circular mean of two angles (deg, in [0, 360)).
double meanAngleDeg(double a, double b) {
    const double x = std::cos(degToRad(a)) + std::cos(degToRad(b)), y = std::sin(degToRad(a)) + std::sin(degToRad(b));
    return wrapDeg360(radToDeg(std::atan2(y, x)));
}
}  // namespace

ContactGaitMeter::ContactGaitMeter(int cycles, double periodS)
    : m_cycles(std::max(1, cycles)), m_periodS(periodS > 0 ? periodS : 1.5) {
    reset();
}

void ContactGaitMeter::setPeriod(double periodS) {
    if (!(periodS > 0))
        throw std::invalid_argument("contact gait meter: the stepping period must be > 0 s");
    m_periodS = periodS;
    reset();
}

void ContactGaitMeter::reset() {
    m_touchdown.fill(kNan);
    m_liftoff.fill(kNan);
    for (auto& m : m_mids)
        m.clear();
    m_down.fill(0.0);
    m_haveCycle = false;
    m_duties.clear();
    m_last.fill(false);
}

void ContactGaitMeter::endBout(int j) {
    const double start = m_touchdown[j], end = m_liftoff[j];
    m_touchdown[j] = m_liftoff[j] = kNan;
    if (end - start < 0.2 * m_periodS)
        return;  // a tap, not a stance
    const double mid = 0.5 * (start + end);
    m_mids[j].push_back(mid);
    if (m_mids[j].size() > std::size_t(m_cycles) + 3)
        m_mids[j].pop_front();
    if (j != 0)
        return;
    if (m_haveCycle && mid > m_cycleStart) {  // L1's bout closes a cycle: its duty factors
        std::array<double, kLegCount> d{};
        for (int k = 0; k < kLegCount; ++k)
            d[k] = std::min(1.0, m_down[k] / (mid - m_cycleStart));
        m_duties.push_back(d);
        if (int(m_duties.size()) > m_cycles)
            m_duties.pop_front();
    }
    m_haveCycle = true;
    m_cycleStart = mid;
    m_down.fill(0.0);
}

void ContactGaitMeter::update(double t, const std::array<bool, kLegCount>& contact) {
    const double dt = t - m_lastT;
    for (int j = 0; j < kLegCount; ++j)
        m_down[j] += m_last[j] && contact[j] ? dt : 0.0;  // (a foot down over the whole step)
    for (int j = 0; j < kLegCount; ++j) {
        if (contact[j]) {
            if (std::isnan(m_touchdown[j]))
                m_touchdown[j] = t;  // a bout begins
            m_liftoff[j] = kNan;     // (or a short lift is merged into it)
        } else if (!std::isnan(m_touchdown[j])) {
            if (std::isnan(m_liftoff[j]))
                m_liftoff[j] = m_lastT;  // the foot was last down at the step before
            else if (t - m_liftoff[j] > 0.1 * m_periodS)
                endBout(j);
        }
    }
    m_last = contact;
    m_lastT = t;
}

std::optional<ContactGaitReading> ContactGaitMeter::reading() const {
    const auto& ref = m_mids[0];
    if (ref.size() < std::size_t(m_cycles) + 1 || int(m_duties.size()) < m_cycles)
        return std::nullopt;
    const double period = (ref.back() - ref[ref.size() - 1 - std::size_t(m_cycles)]) / m_cycles;
    if (!(period > 0) || m_lastT - ref.back() > 2.0 * period)
        return std::nullopt;
    ContactGaitReading r;
    for (int j = 1; j < kLegCount; ++j) {  // each leg's midpoint inside each of L1's last cycles
        double c = 0, s = 0;
        int n = 0;
        for (std::size_t i = ref.size() - std::size_t(m_cycles); i < ref.size(); ++i) {
            const double t0 = ref[i - 1], t1 = ref[i];
            for (double tj : m_mids[j])
                if (tj >= t0 && tj < t1) {
                    const double a = degToRad(360.0 * (tj - t0) / (t1 - t0));
                    c += std::cos(a), s += std::sin(a), ++n;
                    break;
                }
        }
        if (n == 0)
            return std::nullopt;
        r.lagsDeg[j] = wrapDeg360(radToDeg(std::atan2(s, c)));
    }
    for (int j = 0; j < kLegCount; ++j) {
        double sum = 0;
        for (const auto& d : m_duties)
            sum += d[j];
        r.duty[j] = sum / double(m_duties.size());
    }
    const auto lag = [&](LegId leg) { return r.lagsDeg[std::size_t(legIndex(leg))]; };
    r.phases = {meanAngleDeg(lag(LegId::L2), wrapDeg360(lag(LegId::R2) + 180.0)),
                meanAngleDeg(lag(LegId::L3), wrapDeg360(lag(LegId::R3) - 180.0))};
    r.distanceDeg = std::numeric_limits<double>::infinity();
    for (Gait g : {Gait::G1, Gait::G2, Gait::G3}) {
        const double d = phaseDistanceDeg(r.phases, gaitPhases(g));
        if (d < r.distanceDeg)
            r.distanceDeg = d, r.nearest = g;
    }
    return r;
}

void ContactGaitTally::add(double dt, const std::optional<ContactGaitReading>& r, const PhasePair& commanded) {
    if (!r) {
        unreadS += dt;
        return;
    }
    if (r->named())
        namedS[std::size_t(r->nearest)] += dt;
    else
        freeS += dt;
    readS += dt;
    commandGapSumDeg += dt * phaseDistanceDeg(r->phases, commanded);
}

double ContactGaitTally::meanCommandGapDeg() const {
    return readS > 0 ? commandGapSumDeg / readS : std::nan("");
}

}  // namespace hexafly
