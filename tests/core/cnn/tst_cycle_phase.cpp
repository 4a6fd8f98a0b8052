// Tests for core/cnn/cycle_phase.cpp: the time phase grows uniformly along the cycle.
#include <gtest/gtest.h>

#include "core/cnn/cycle_phase.h"
#include "core/cnn/rotation.h"

using namespace hexafly;

TEST(CyclePhase, UniformInTimeOnTheCycle) {
    const CellParams p;
    const CycleProperties c = measureFreeCycle(p);
    const CyclePhase map(p);
    Vec2 x = c.pStar;
    const int n = 7800;
    const double h = c.period / n;
    double worst = 0;
    for (int i = 0; i <= n; ++i) {
        const double expected = wrapDeg360(360.0 * i / n);
        worst = std::max(worst, std::fabs(wrapDeg180(map.phaseDeg(x) - expected)));
        const Vec2 k1 = cellField(p, x), k2 = cellField(p, x + 0.5 * h * k1), k3 = cellField(p, x + 0.5 * h * k2),
                   k4 = cellField(p, x + h * k3);
        x += (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_LT(worst, 0.05);
    // The geometric angle alone is off by up to 3.13 deg (SPEC §1): the map must correct it.
    double maxDistortion = 0;
    for (double g = 0; g < 360; g += 0.5) {
        const Vec2 q(std::cos(degToRad(g)), std::sin(degToRad(g)));
        maxDistortion = std::max(maxDistortion, std::fabs(wrapDeg180(map.phaseDeg(q) - g)));
    }
    EXPECT_NEAR(maxDistortion, 3.13, 0.1);
}
