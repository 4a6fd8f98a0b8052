// Tests for core/cnn/cell.cpp: the Eq. 5.1 cell against SPEC §1 and §2.5.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/cnn/cell.h"

using namespace hexafly;

TEST(Cell, DefaultCycleMatchesSpec) {
    const CycleProperties c = measureFreeCycle(CellParams{});
    EXPECT_NEAR(c.period, 7.80023, 1e-3);
    EXPECT_NEAR(c.x1Amplitude, 1.01561, 1e-4);
    EXPECT_NEAR(c.pStar.x(), 1.012365, 1e-4);
    EXPECT_NEAR(c.outputAmplitude, 0.768074, 1e-4);
}

TEST(Cell, PiecewiseLinearOutputCycle) {
    CellParams p;
    p.output = CellOutput::PiecewiseLinear;
    const CycleProperties c = measureFreeCycle(p);
    EXPECT_NEAR(c.period, 8.0644, 2e-3);
    EXPECT_NEAR(c.x1Amplitude, 1.4652, 2e-3);
}

TEST(Cell, OriginIsUnstableFocus) {
    const Mat2 j = cellJacobian(CellParams{}, Vec2::Zero());
    Eigen::EigenSolver<Mat2> es(j);
    EXPECT_NEAR(es.eigenvalues()(0).real(), 0.23, 1e-12);
    EXPECT_NEAR(std::fabs(es.eigenvalues()(0).imag()), 1.0, 1e-12);
}

TEST(Cell, SupSymmetricJacobianMatchesClosedFormAndGrid) {
    const CellParams p;
    const double closed = -1.0 + ((1 + p.mu) + std::sqrt((1 + p.mu) * (1 + p.mu) + 1.0)) / 2.0;
    EXPECT_NEAR(supSymmetricJacobianEigenvalue(p), closed, 1e-12);
    EXPECT_NEAR(supSymmetricJacobianEigenvalue(p), 0.407606, 1e-6);
    // A grid over |x| <= 8 may approach but never exceed the corner supremum.
    double best = -1e9;
    for (double x1 = -8; x1 <= 8; x1 += 0.05)
        for (double x2 = -8; x2 <= 8; x2 += 0.05) {
            const Mat2 j = cellJacobian(p, Vec2(x1, x2));
            const Mat2 js = 0.5 * (j + j.transpose());
            best = std::max(best, Eigen::SelfAdjointEigenSolver<Mat2>(js).eigenvalues().maxCoeff());
        }
    EXPECT_LE(best, supSymmetricJacobianEigenvalue(p) + 1e-12);
    EXPECT_GT(best, 0.4075);
}

TEST(Cell, SupFollowsParameters) {
    CellParams p;
    p.mu = 0.5;
    p.s1 = p.s2 = 2.0;
    const double closed = -1.0 + ((1 + p.mu) + std::sqrt((1 + p.mu) * (1 + p.mu) + 4.0)) / 2.0;
    EXPECT_NEAR(supSymmetricJacobianEigenvalue(p), closed, 1e-12);
}

TEST(Cell, RotationEquivarianceOnlyForQuarterTurns) {
    // f(R x) = R f(x) exactly iff phi is a multiple of 90 degrees (SPEC §1 symmetry fact).
    const CellParams p;
    const Vec2 x(0.7, -1.1);
    for (double deg : {0.0, 90.0, 180.0, 270.0, 30.0, 120.0}) {
        const double r = deg * M_PI / 180.0;
        Mat2 rot;
        rot << std::cos(r), -std::sin(r), std::sin(r), std::cos(r);
        const double err = (cellField(p, rot * x) - rot * cellField(p, x)).norm();
        if (std::fmod(deg, 90.0) == 0.0)
            EXPECT_LT(err, 1e-12) << deg;
        else
            EXPECT_GT(err, 1e-3) << deg;
    }
}

TEST(Cell, NoOscillationIsAnError) {
    CellParams p;
    p.mu = -0.3;  // origin becomes a stable focus
    EXPECT_THROW(measureFreeCycle(p), std::invalid_argument);
}
