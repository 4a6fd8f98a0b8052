#include "core/learning/gait_line_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/cnn/rotation.h"

namespace hexafly {

namespace {
double torusDistance2(const PhasePair& a, const PhasePair& b) {
    const double d2 = phaseDiffDeg(a.phi2, b.phi2), d3 = phaseDiffDeg(a.phi3, b.phi3);
    return d2 * d2 + d3 * d3;
}
}  // namespace

PhasePair gaitLinePoint(double u) {
    return {wrapDeg360(180.0 + 180.0 * u), wrapDeg360(360.0 * u)};
}

double nearestGaitLineU(const PhasePair& p) {
    // The line is short (one turn of phi2 over half the torus): a fine search, then refined.
    double best = 0, bestD = torusDistance2(p, gaitLinePoint(0));
    const int n = 720;
    for (int i = 1; i <= n; ++i) {
        const double u = double(i) / n, d = torusDistance2(p, gaitLinePoint(u));
        if (d < bestD)
            best = u, bestD = d;
    }
    for (double h = 0.5 / n; h > 1e-9; h *= 0.5)
        for (double u : {best - h, best + h})
            if (u >= 0 && u <= 1 && torusDistance2(p, gaitLinePoint(u)) < bestD)
                best = u, bestD = torusDistance2(p, gaitLinePoint(u));
    return best;
}

GaitLineController::GaitLineController(const GaitLineParams& p) : m_p(p) {
    if (!(p.gain > 0) || !std::isfinite(p.gain))
        throw std::invalid_argument("gait line controller: the gain must be > 0");
    if (!(p.maxStepDeg > 0 && p.maxStepDeg <= 180))
        throw std::invalid_argument("gait line controller: the largest step must be in (0, 180] deg");
}

PhaseIncrement GaitLineController::step(double errorBlS, const PhasePair& current) {
    if (!m_started) {
        m_u = nearestGaitLineU(current);
        m_started = true;
    }
    m_uBefore = m_u;
    if (std::isfinite(errorBlS))
        m_u = std::clamp(m_u + m_p.gain * errorBlS, 0.0, 1.0);  // too fast (e > 0): towards the slow end
    const PhasePair to = gaitLinePoint(m_u);
    const double d2 = phaseDiffDeg(to.phi2, current.phi2), d3 = phaseDiffDeg(to.phi3, current.phi3);
    const double longest = std::max(std::fabs(d2), std::fabs(d3));
    const double k = longest > m_p.maxStepDeg ? m_p.maxStepDeg / longest : 1.0;  // shortened, not turned
    return {k * d2, k * d3};
}

}  // namespace hexafly
