// The paper report's landscape shape (lab/report/report_landscape.h) on a hand-worked grid, and its numbers.
#include <cmath>

#include <gtest/gtest.h>

#include "lab/report/report_experiments.h"
#include "lab/report/report_landscape.h"

using namespace hexafly;

namespace {
// A 4 x 4 grid (90 deg apart) at 0.5 BL/s everywhere but one point.
LandscapeResult grid(double phi2, double phi3, double speed, bool upright = true) {
    LandscapeResult r;
    r.n = 4;
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
            LandscapePoint p;
            p.phi2 = 90.0 * a;
            p.phi3 = 90.0 * b;
            const bool odd = p.phi2 == phi2 && p.phi3 == phi3;
            p.speedBlS = odd ? speed : 0.5;
            p.upright = odd ? upright : true;
            r.points.push_back(p);
        }
    return r;
}
}  // namespace

TEST(ReportLandscape, TheShapeOfAHandWorkedGrid) {
    // G3 (180, 0) at 0.6: the top, nothing faster than G3. mean 0.50625, sd 0.025 (15 dof);
    // departures from the four neighbours' mean: 0.1 at G3, -0.025 at its four neighbours, 0
    // elsewhere: RMS sqrt(0.0125 / 16) = 0.02795, over the sd = 1.118.
    const LandscapeShape s = landscapeShape(grid(180, 0, 0.6), 90);
    EXPECT_EQ(s.points, 16);
    EXPECT_EQ(s.fallen, 0);
    EXPECT_DOUBLE_EQ(s.g3BlS, 0.6);
    EXPECT_DOUBLE_EQ(s.maxBlS, 0.6);
    EXPECT_DOUBLE_EQ(s.aboveG3Share, 0.0);
    EXPECT_NEAR(s.roughness, std::sqrt(0.0125 / 16) / 0.025, 1e-9);
    // A faster point elsewhere: the top moves, 1 of 16 above G3 (at 0.5, all others equal it).
    const LandscapeShape t = landscapeShape(grid(90, 270, 0.7), 90);
    EXPECT_DOUBLE_EQ(t.g3BlS, 0.5);
    EXPECT_DOUBLE_EQ(t.maxBlS, 0.7);
    EXPECT_DOUBLE_EQ(t.aboveG3Share, 1.0 / 16);
    // A fallen point is left out, and so is every point next to it from the roughness.
    const LandscapeShape f = landscapeShape(grid(90, 90, 2.0, false), 90);
    EXPECT_EQ(f.fallen, 1);
    EXPECT_DOUBLE_EQ(f.maxBlS, 0.5);
    EXPECT_TRUE(std::isnan(f.roughness)) << "a flat landscape has no roughness to speak of (sd 0)";
}

TEST(ReportNumbers, PValuesKeepTwoSignificantDigits) {
    // A p of 3.8e-06 printed with a fixed number of decimals read "0.00000".
    EXPECT_EQ(reportP(3.8147e-06), "3.8e-06");
    EXPECT_EQ(reportP(0.0078125), "0.0078");
    EXPECT_EQ(reportP(0.25), "0.25");
    EXPECT_EQ(reportP(1.0), "1");
    EXPECT_EQ(reportP(std::nan("")), "&mdash;");
}
