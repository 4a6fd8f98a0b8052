#include "core/cnn/cycle_phase.h"

#include <algorithm>
#include <cmath>

#include "core/cnn/rotation.h"

namespace hexafly {

CyclePhase::CyclePhase(const CellParams& p, int samples) {
    const CycleProperties c = measureFreeCycle(p);
    const Mat2 a = cellTemplate(p);
    const double h = c.period / samples;
    Vec2 x = c.pStar;
    m_angle.reserve(samples + 1);
    double prev = 0, unwrapped = 0;
    for (int i = 0; i <= samples; ++i) {
        const double g = radToDeg(std::atan2(x.y(), x.x()));
        if (i > 0) {
            double d = g - prev;
            while (d < -180)
                d += 360;
            while (d > 180)
                d -= 360;
            unwrapped += d;
        }
        prev = g;
        m_angle.push_back(unwrapped);
        const Vec2 k1 = cellField(p, a, x);
        const Vec2 k2 = cellField(p, a, x + 0.5 * h * k1);
        const Vec2 k3 = cellField(p, a, x + 0.5 * h * k2);
        const Vec2 k4 = cellField(p, a, x + h * k3);
        x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    // Close the table exactly at 360 so the inverse is periodic.
    const double scale = 360.0 / m_angle.back();
    for (double& v : m_angle)
        v *= scale;
}

double CyclePhase::phaseDeg(const Vec2& x) const {
    const double g = wrapDeg360(radToDeg(std::atan2(x.y(), x.x())));
    const auto it = std::upper_bound(m_angle.begin(), m_angle.end(), g);
    const std::size_t i = std::clamp<std::size_t>(std::size_t(it - m_angle.begin()), 1, m_angle.size() - 1);
    const double f = (g - m_angle[i - 1]) / (m_angle[i] - m_angle[i - 1]);
    const double n = double(m_angle.size() - 1);
    return wrapDeg360(360.0 * ((double(i - 1) + f) / n));
}

}  // namespace hexafly
