// Tests for physics/body_measures.cpp: speeds from the robot's body length and the static stability
// margin of a support polygon.
#include <cmath>

#include <gtest/gtest.h>

#include "physics/body_measures.h"

using namespace hexafly;

TEST(Derived, PlanarSpeedIsInBodyLengthsPerSecond) {
    EXPECT_DOUBLE_EQ(planarSpeedBlS({0, 0, 0}, {3, 4, 9}, 2.0, 2.5), 1.0);  // 5 mm in 2 s, BL 2.5 mm; z ignored
    EXPECT_TRUE(std::isnan(planarSpeedBlS({0, 0, 0}, {1, 0, 0}, 0.0, 2.5)));
}

TEST(Derived, StabilityMarginIsTheSignedDistanceToTheSupportPolygon) {
    const std::vector<Eigen::Vector2d> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};  // an inner point too
    EXPECT_NEAR(staticStabilityMargin(square, {1, 1}), 1.0, 1e-12);
    EXPECT_NEAR(staticStabilityMargin(square, {0.5, 1}), 0.5, 1e-12);
    EXPECT_NEAR(staticStabilityMargin(square, {3, 1}), -1.0, 1e-12);
    EXPECT_NEAR(staticStabilityMargin(square, {3, 3}), -std::sqrt(2.0), 1e-12);
    const std::vector<Eigen::Vector2d> tripod{{1, 1}, {-1, 0}, {1, -1}};
    EXPECT_GT(staticStabilityMargin(tripod, {0.5, 0}), 0);
    EXPECT_LT(staticStabilityMargin(tripod, {-1.5, 0}), 0);
    // Two feet have no inside: on their segment the margin is 0, beside it negative.
    EXPECT_NEAR(staticStabilityMargin({{0, 0}, {2, 0}}, {1, 0.5}), -0.5, 1e-12);
    EXPECT_TRUE(std::isinf(staticStabilityMargin({}, {0, 0})));
}

TEST(Derived, WindowedSpeedWaitsForHalfAWindow) {
    WindowedSpeed w(2.0, 2.5);
    // Along x = 2.5 t (1 BL/s): nothing until more than half a window of history exists.
    for (int k = 0; k <= 5; ++k) {
        const double t = 0.5 * k, v = w.add(t, 2.5 * t, 0);
        if (t <= 1.0)
            EXPECT_TRUE(std::isnan(v)) << t;
        else
            EXPECT_NEAR(v, 1.0, 1e-12) << t;
    }
    // A jump at t = 3: the window starts at the oldest sample inside it (t = 1, x = 2.5).
    EXPECT_NEAR(w.add(3.0, 8.75, 0), (8.75 - 2.5) / 2.0 / 2.5, 1e-12);
}
