// Derived quantities computed once, here, for headless runs and the workbench alike: speeds in
// body lengths per second from the robot's own body length, and windowed speeds.
#pragma once

#include <deque>
#include <vector>

#include <Eigen/Core>

namespace hexafly {

/// Planar (x, y) speed between two body positions (mm) over `seconds`, in BL/s.
double planarSpeedBlS(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double seconds, double bodyLengthMm);

/// Signed distance (mm) from a point (the centre of mass's ground projection) to the edge of
/// the convex hull of the support points: positive inside, negative outside (also for fewer
/// than three points, whose "polygon" has no inside). -inf without support points. At most
/// kMaxSupportPoints points (no allocation: it runs in every simulation step).
double staticStabilityMargin(const Eigen::Vector2d* support, std::size_t n, const Eigen::Vector2d& point);
inline double staticStabilityMargin(const std::vector<Eigen::Vector2d>& support, const Eigen::Vector2d& point) {
    return staticStabilityMargin(support.data(), support.size(), point);
}
inline constexpr std::size_t kMaxSupportPoints = 16;

/// The planar speed over the last `windowS` seconds of a stream of body positions, in BL/s.
class WindowedSpeed {
public:
    WindowedSpeed(double windowS, double bodyLengthMm) : m_window(windowS), m_bodyLength(bodyLengthMm) {}
    /// Adds a sample; returns the speed over the window ending at t, or NaN while less than
    /// half a window of history exists.
    double add(double t, double x, double y);
    void clear() { m_samples.clear(); }
    double window() const { return m_window; }

private:
    struct Sample {
        double t, x, y;
    };
    double m_window, m_bodyLength;
    std::deque<Sample> m_samples;
};

}  // namespace hexafly
