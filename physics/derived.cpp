#include "derived.h"

#include <cmath>

namespace hexafly {

double planarSpeedBlS(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double seconds, double bodyLengthMm) {
    if (!(seconds > 0) || !(bodyLengthMm > 0))
        return std::nan("");
    return (to - from).head<2>().norm() / seconds / bodyLengthMm;
}

double WindowedSpeed::add(double t, double x, double y) {
    m_samples.push_back({t, x, y});
    while (m_samples.size() > 1 && t - m_samples[1].t >= m_window)
        m_samples.pop_front();
    const Sample& a = m_samples.front();
    const double span = t - a.t;
    if (span <= 0.5 * m_window)
        return std::nan("");
    return std::hypot(x - a.x, y - a.y) / span / m_bodyLength;
}

}  // namespace hexafly
