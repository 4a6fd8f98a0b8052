#include "physics/body_measures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hexafly {

double planarSpeedBlS(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double seconds, double bodyLengthMm) {
    if (!(seconds > 0) || !(bodyLengthMm > 0))
        return std::nan("");
    return (to - from).head<2>().norm() / seconds / bodyLengthMm;
}

namespace {
double segmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

double staticStabilityMargin(const Eigen::Vector2d* support, std::size_t n, const Eigen::Vector2d& point) {
    if (n == 0)
        return -std::numeric_limits<double>::infinity();
    if (n > kMaxSupportPoints)
        throw std::invalid_argument("staticStabilityMargin: more than 16 support points");
    // Convex hull (Andrew's monotone chain), counter-clockwise, in fixed-size arrays.
    std::array<Eigen::Vector2d, kMaxSupportPoints> pts;
    std::copy(support, support + n, pts.begin());
    std::sort(pts.begin(), pts.begin() + long(n),
              [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    std::array<Eigen::Vector2d, 2 * kMaxSupportPoints + 1> hull;
    std::size_t h = 0;
    for (int pass = 0; pass < 2; ++pass) {
        const std::size_t start = h;
        for (std::size_t k = 0; k < n; ++k) {
            const Eigen::Vector2d& p = pass == 0 ? pts[k] : pts[n - 1 - k];
            while (h >= start + 2 && cross(hull[h - 2], hull[h - 1], p) <= 0)
                --h;
            hull[h++] = p;
        }
        --h;  // the last point starts the other chain
    }
    if (h == 0)
        hull[h++] = pts[0];
    double d = std::numeric_limits<double>::infinity();
    bool inside = h >= 3;
    for (std::size_t i = 0; i < h; ++i) {
        const Eigen::Vector2d& a = hull[i];
        const Eigen::Vector2d& b = hull[(i + 1) % h];
        d = std::min(d, segmentDistance(a, b, point));
        if (h >= 3 && cross(a, b, point) < 0)
            inside = false;
    }
    return inside ? d : -d;
}

double WindowedSpeed::add(double t, double x, double y) {
    m_samples.push_back({t, x, y});
    while (m_samples.size() > 1 && t - m_samples.front().t > m_window)  // the oldest sample inside the window
        m_samples.pop_front();
    const Sample& a = m_samples.front();
    const double span = t - a.t;
    if (span <= 0.5 * m_window)
        return std::nan("");
    return std::hypot(x - a.x, y - a.y) / span / m_bodyLength;
}

}  // namespace hexafly
