// Tests for core/cpg/phase_meter.cpp on synthetic signals with known lags.
#include <cmath>

#include <gtest/gtest.h>

#include "core/cnn/rotation.h"
#include "core/cpg/phase_meter.h"

using namespace hexafly;

TEST(PhaseMeter, RecoversKnownLags) {
    const std::array<double, kLegCount> lags{0, 180, 200, 20, 100, 280};
    const double period = 1.3;
    PhaseMeter m(4);
    EXPECT_FALSE(m.lagsDeg());
    for (int i = 0; i < 10000; ++i) {
        const double t = i * 0.001;
        std::array<double, kLegCount> s{};
        for (int j = 0; j < kLegCount; ++j)
            s[j] = std::sin(2 * kPi * (t / period - lags[j] / 360.0));
        m.update(t, s);
    }
    ASSERT_TRUE(m.lagsDeg());
    for (int j = 0; j < kLegCount; ++j)
        EXPECT_NEAR(wrapDeg180((*m.lagsDeg())[j] - lags[j]), 0.0, 0.01) << j;
    EXPECT_NEAR(*m.periodS(), period, 1e-5);
}

TEST(PhaseMeter, LagNearZeroWrapsCircularly) {
    // A leg crossing just before L1 has a lag of ~359.9, not ~0 averaged with ~360 into 180.
    PhaseMeter m(4);
    for (int i = 0; i < 8000; ++i) {
        const double t = i * 0.001;
        std::array<double, kLegCount> s{};
        for (int j = 0; j < kLegCount; ++j)
            s[j] = std::sin(2 * kPi * (t - (j == 5 ? -0.0004 : 0.0)));
        m.update(t, s);
    }
    ASSERT_TRUE(m.lagsDeg());
    EXPECT_NEAR(wrapDeg180((*m.lagsDeg())[5]), -0.144, 0.01);
}

TEST(PhaseMeter, NeedsEnoughCycles) {
    PhaseMeter m(4);
    for (int i = 0; i < 3500; ++i) {  // 3.5 cycles: fewer than 4 complete ones
        const double t = i * 0.001;
        std::array<double, kLegCount> s{};
        s.fill(std::sin(2 * kPi * t));
        m.update(t, s);
    }
    EXPECT_FALSE(m.lagsDeg());
}
