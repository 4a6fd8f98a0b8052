#include "core/cpg/phase_meter.h"

#include <algorithm>
#include <cmath>

#include "core/cnn/rotation.h"

namespace hexafly {

PhaseMeter::PhaseMeter(int cyclesToAverage) : m_cycles(std::max(1, cyclesToAverage)) {}

void PhaseMeter::reset() {
    m_hasPrevious = false;
    for (auto& c : m_crossings)
        c.clear();
}

void PhaseMeter::update(double t, const std::array<double, kLegCount>& signal) {
    if (m_hasPrevious) {
        const std::size_t keep = std::size_t(m_cycles) + 3;
        for (int j = 0; j < kLegCount; ++j) {
            if (m_prev[j] < 0.0 && signal[j] >= 0.0) {
                const double f = m_prev[j] / (m_prev[j] - signal[j]);
                m_crossings[j].push_back(m_prevT + f * (t - m_prevT));
                if (m_crossings[j].size() > keep)
                    m_crossings[j].pop_front();
            }
        }
    }
    m_prev = signal;
    m_prevT = t;
    m_hasPrevious = true;
}

std::optional<double> PhaseMeter::periodS() const {
    const auto& c = m_crossings[0];
    if (c.size() < 2)
        return std::nullopt;
    const std::size_t n = std::min<std::size_t>(c.size() - 1, std::size_t(m_cycles));
    return (c.back() - c[c.size() - 1 - n]) / double(n);
}

std::optional<std::array<double, kLegCount>> PhaseMeter::lagsDeg() const {
    const auto& ref = m_crossings[0];
    std::array<double, kLegCount> sumCos{}, sumSin{};
    std::array<int, kLegCount> count{};
    // Walk the last complete L1 cycles, newest first.
    int used = 0;
    for (std::size_t i = ref.size(); i >= 2 && used < m_cycles; --i, ++used) {
        const double t0 = ref[i - 2], t1 = ref[i - 1];
        for (int j = 0; j < kLegCount; ++j) {
            for (double tj : m_crossings[j]) {
                if (tj >= t0 && tj < t1) {
                    const double a = degToRad(360.0 * (tj - t0) / (t1 - t0));
                    sumCos[j] += std::cos(a);
                    sumSin[j] += std::sin(a);
                    ++count[j];
                    break;
                }
            }
        }
    }
    if (used < m_cycles)
        return std::nullopt;
    std::array<double, kLegCount> lags{};
    for (int j = 0; j < kLegCount; ++j) {
        if (count[j] == 0)
            return std::nullopt;
        lags[j] = wrapDeg360(radToDeg(std::atan2(sumSin[j], sumCos[j])));
    }
    lags[0] = 0.0;
    return lags;
}

}  // namespace hexafly
