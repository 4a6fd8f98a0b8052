#include "derived.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

double staticStabilityMargin(const std::vector<Eigen::Vector2d>& support, const Eigen::Vector2d& point) {
    if (support.empty())
        return -std::numeric_limits<double>::infinity();
    // Convex hull (Andrew's monotone chain), counter-clockwise.
    std::vector<Eigen::Vector2d> pts = support, hull;
    std::sort(pts.begin(), pts.end(),
              [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    for (int pass = 0; pass < 2; ++pass) {
        const std::size_t start = hull.size();
        for (const Eigen::Vector2d& p : pts) {
            while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0)
                hull.pop_back();
            hull.push_back(p);
        }
        hull.pop_back();
        std::reverse(pts.begin(), pts.end());
    }
    if (hull.empty())
        hull.push_back(pts.front());
    double d = std::numeric_limits<double>::infinity();
    bool inside = hull.size() >= 3;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const Eigen::Vector2d& a = hull[i];
        const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
        d = std::min(d, segmentDistance(a, b, point));
        if (hull.size() >= 3 && cross(a, b, point) < 0)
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
