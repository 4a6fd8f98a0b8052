#include "core/cnn/cell.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <Eigen/Eigenvalues>

namespace hexafly {

double cellOutput(CellOutput kind, double x) {
    if (kind == CellOutput::Tanh)
        return std::tanh(x);
    return 0.5 * (std::fabs(x + 1.0) - std::fabs(x - 1.0));
}

double cellOutputSlope(CellOutput kind, double x) {
    if (kind == CellOutput::Tanh) {
        const double c = std::cosh(x);
        return 1.0 / (c * c);
    }
    return std::fabs(x) < 1.0 ? 1.0 : 0.0;
}

Mat2 cellTemplate(const CellParams& p) {
    Mat2 a;
    a << 1.0 + p.mu + p.eps, -p.s1, p.s2, 1.0 + p.mu - p.eps;
    return a;
}

Vec2 cellField(const CellParams& p, const Vec2& x) {
    return cellField(p, cellTemplate(p), x);
}

Mat2 cellJacobian(const CellParams& p, const Vec2& x) {
    const Mat2 a = cellTemplate(p);
    const double a1 = cellOutputSlope(p.output, x.x());
    const double a2 = cellOutputSlope(p.output, x.y());
    Mat2 j = a;
    j.col(0) *= a1;
    j.col(1) *= a2;
    return j - Mat2::Identity();
}

double supSymmetricJacobianEigenvalue(const CellParams& p) {
    const Mat2 a = cellTemplate(p);
    double best = -std::numeric_limits<double>::infinity();
    for (double a1 : {0.0, 1.0}) {
        for (double a2 : {0.0, 1.0}) {
            Mat2 j = a;
            j.col(0) *= a1;
            j.col(1) *= a2;
            j -= Mat2::Identity();
            const Mat2 js = 0.5 * (j + j.transpose());
            Eigen::SelfAdjointEigenSolver<Mat2> es(js, Eigen::EigenvaluesOnly);
            best = std::max(best, es.eigenvalues().maxCoeff());
        }
    }
    return best;
}

namespace {
Vec2 rk4Step(const CellParams& p, const Mat2& a, const Vec2& x, double h) {
    const Vec2 k1 = cellField(p, a, x);
    const Vec2 k2 = cellField(p, a, x + 0.5 * h * k1);
    const Vec2 k3 = cellField(p, a, x + 0.5 * h * k2);
    const Vec2 k4 = cellField(p, a, x + h * k3);
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}
}  // namespace

namespace {
CycleProperties integrateFreeCycle(const CellParams& p) {
    const Mat2 a = cellTemplate(p);
    const double h = 0.002;
    Vec2 x(0.5, 0.0);
    // Transient: long enough for the default cell (growth rate 0.23) to reach its cycle.
    for (int i = 0; i < 60000; ++i)
        x = rk4Step(p, a, x, h);
    if (!x.allFinite() || x.norm() < 1e-6)
        throw std::invalid_argument("cell parameters give no limit cycle (state decays to a fixed point)");

    // Record upward crossings of x2 = 0 with x1 > 0 (theta = 0), interpolated linearly.
    std::vector<double> crossings;
    std::vector<double> crossX1;
    double t = 0, maxAbsX1 = 0, maxY = -1e300;
    const int maxSteps = 400000;
    for (int i = 0; i < maxSteps && crossings.size() < 5; ++i) {
        const Vec2 next = rk4Step(p, a, x, h);
        if (x.y() < 0.0 && next.y() >= 0.0 && next.x() > 0.0) {
            const double f = x.y() / (x.y() - next.y());
            crossings.push_back(t + f * h);
            crossX1.push_back(x.x() + f * (next.x() - x.x()));
        }
        if (!crossings.empty()) {
            maxAbsX1 = std::max(maxAbsX1, std::fabs(next.x()));
            maxY = std::max(maxY, cellOutput(p.output, next.x()));
        }
        x = next;
        t += h;
    }
    if (crossings.size() < 5)
        throw std::invalid_argument("cell parameters give no limit cycle (no periodic crossing of x2 = 0)");
    const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
    const double prev = crossings[crossings.size() - 2];
    if (std::fabs((crossings.back() - prev) - period) > 1e-3 * period)
        throw std::invalid_argument("cell parameters give no stable limit cycle (period not settled)");

    CycleProperties c;
    c.period = period;
    c.x1Amplitude = maxAbsX1;
    c.outputAmplitude = maxY;
    c.pStar = Vec2(crossX1.back(), 0.0);
    return c;
}

}  // namespace

// A pure function of the cell's parameters that takes ~20 ms (60000 RK4 steps): every
// simulation builds a controller, so the result is remembered for the parameter sets seen
// (exact values; a failure is not remembered and throws again).
CycleProperties measureFreeCycle(const CellParams& p) {
    using Key = std::tuple<double, double, double, double, double, double, int>;
    static std::mutex mutex;
    static std::map<Key, CycleProperties> cache;
    const Key key{p.mu, p.eps, p.s1, p.s2, p.i1, p.i2, int(p.output)};
    for (const double v : {p.mu, p.eps, p.s1, p.s2, p.i1, p.i2})
        if (!std::isfinite(v))  // not a key a map can order
            return integrateFreeCycle(p);
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (const auto it = cache.find(key); it != cache.end())
            return it->second;
    }
    const CycleProperties c = integrateFreeCycle(p);
    std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() >= 256)  // a bound for programs that sweep the cell's parameters
        cache.clear();
    cache.emplace(key, c);
    return c;
}

}  // namespace hexafly
