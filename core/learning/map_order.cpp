#include "core/learning/map_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hexafly {

namespace {
std::vector<double> ranks(const std::vector<double>& v) {
    std::vector<std::size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return v[i] < v[j]; });
    std::vector<double> r(v.size());
    for (std::size_t a = 0; a < order.size();) {
        std::size_t b = a;
        while (b + 1 < order.size() && v[order[b + 1]] == v[order[a]])
            ++b;
        const double mean = 0.5 * double(a + b) + 1.0;  // ranks from 1
        for (std::size_t k = a; k <= b; ++k)
            r[order[k]] = mean;
        a = b + 1;
    }
    return r;
}
}  // namespace

double spearmanRho(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size() || a.size() < 2)
        return std::nan("");
    const std::vector<double> ra = ranks(a), rb = ranks(b);
    const double n = double(a.size()), mean = (n + 1.0) / 2.0;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < ra.size(); ++i) {
        sab += (ra[i] - mean) * (rb[i] - mean);
        saa += (ra[i] - mean) * (ra[i] - mean);
        sbb += (rb[i] - mean) * (rb[i] - mean);
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : std::nan("");
}

MapOrder mapOrder(const MotorMap& map) {
    const int n = map.neurons(), cols = map.params().cols;
    std::vector<double> lattice, weights;
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < n; ++i) {
        lo = std::min(lo, map.wIn(i)(0));
        hi = std::max(hi, map.wIn(i)(0));
        for (int j = i + 1; j < n; ++j) {
            lattice.push_back(std::hypot(double(i / cols - j / cols), double(i % cols - j % cols)));
            weights.push_back(std::fabs(map.wIn(i)(0) - map.wIn(j)(0)));
        }
    }
    return {spearmanRho(lattice, weights), n > 0 ? hi - lo : 0.0};
}

}  // namespace hexafly
