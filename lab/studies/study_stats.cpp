#include "lab/studies/study_stats.h"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/binomial.hpp>

namespace hexafly {

double tQuantile975(int df) {
    static const double table[] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
                                   2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
                                   2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
    if (df < 1)
        return std::nan("");
    if (df <= 30)
        return table[df - 1];
    // Cornish-Fisher expansion about the normal quantile; < 1e-4 off for df > 30.
    const double z = 1.959964, z3 = z * z * z, z5 = z3 * z * z;
    return z + (z3 + z) / (4.0 * df) + (5 * z5 + 16 * z3 + 3 * z) / (96.0 * df * df);
}

Describe describe(const std::vector<double>& values) {
    std::vector<double> v;
    for (double x : values)
        if (std::isfinite(x))
            v.push_back(x);
    Describe d;
    d.n = int(v.size());
    if (v.empty()) {
        d.mean = d.sd = d.se = d.median = d.q25 = d.q75 = d.ciLo = d.ciHi = std::nan("");
        return d;
    }
    double sum = 0;
    for (double x : v)
        sum += x;
    d.mean = sum / d.n;
    double ss = 0;
    for (double x : v)
        ss += (x - d.mean) * (x - d.mean);
    d.sd = d.n > 1 ? std::sqrt(ss / (d.n - 1)) : std::nan("");
    d.se = d.n > 1 ? d.sd / std::sqrt(double(d.n)) : std::nan("");
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    auto quantile = [&](double q) {
        const double h = (d.n - 1) * q;
        const auto lo = std::size_t(std::floor(h));
        const std::size_t hi = std::min(lo + 1, s.size() - 1);
        return s[lo] + (h - double(lo)) * (s[hi] - s[lo]);
    };
    d.median = quantile(0.5);
    d.q25 = quantile(0.25);
    d.q75 = quantile(0.75);
    const double half = d.n > 1 ? tQuantile975(d.n - 1) * d.se : std::nan("");
    d.ciLo = d.mean - half;
    d.ciHi = d.mean + half;
    return d;
}

nlohmann::ordered_json toJson(const Describe& d) {
    auto num = [](double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); };
    return {{"n", d.n},
            {"mean", num(d.mean)},
            {"sd", num(d.sd)},
            {"se", num(d.se)},
            {"median", num(d.median)},
            {"q25", num(d.q25)},
            {"q75", num(d.q75)},
            {"ci95", {num(d.ciLo), num(d.ciHi)}}};
}

double fisherExactTwoSided(int a, int b, int c, int d) {
    const int row1 = a + b, row2 = c + d, col1 = a + c, n = a + b + c + d;
    auto logChoose = [](int nn, int k) {
        return std::lgamma(nn + 1.0) - std::lgamma(k + 1.0) - std::lgamma(nn - k + 1.0);
    };
    auto logP = [&](int x) { return logChoose(row1, x) + logChoose(row2, col1 - x) - logChoose(n, col1); };
    const double observed = logP(a);
    double p = 0;
    for (int x = std::max(0, col1 - row2); x <= std::min(row1, col1); ++x)
        if (logP(x) <= observed + 1e-7)
            p += std::exp(logP(x));
    return std::min(1.0, p);
}

double mcnemarExactP(int b, int c) {
    const int n = b + c;
    if (n == 0)
        return 1.0;
    const boost::math::binomial_distribution<double> d(n, 0.5);
    return std::min(1.0, 2.0 * boost::math::cdf(d, double(std::min(b, c))));
}

std::pair<double, double> clopperPearson95(int k, int n) {
    using B = boost::math::binomial_distribution<double>;
    if (n <= 0)
        return {std::nan(""), std::nan("")};
    // Each side at 2.5% (the two-sided interval).
    return {B::find_lower_bound_on_p(n, k, 0.025, B::clopper_pearson_exact_interval),
            B::find_upper_bound_on_p(n, k, 0.025, B::clopper_pearson_exact_interval)};
}

}  // namespace hexafly
