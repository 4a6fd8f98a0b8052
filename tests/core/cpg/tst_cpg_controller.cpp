// Tests for core/cpg/cpg_controller.cpp: coupling-gain policy, determinism, time keeping and
// parameter validation.
#include <gtest/gtest.h>

#include "core/cpg/cpg_controller.h"

using namespace hexafly;

TEST(CpgController, DefaultGainIsAboveTheBoundWithMargin) {
    CpgController c(ControllerConfig{}, 1);
    EXPECT_NEAR(c.couplingGain(), 1.3 * c.bound().kMin, 1e-12);
    EXPECT_TRUE(c.warnings().empty());
}

TEST(CpgController, GainBelowTheBoundIsAcceptedWithAWarning) {
    ControllerConfig cfg;
    cfg.k = 1.0;
    CpgController c(cfg, 1);
    EXPECT_DOUBLE_EQ(c.couplingGain(), 1.0);
    ASSERT_EQ(c.warnings().size(), 1u);
    EXPECT_NE(c.warnings()[0].find("below the stability bound"), std::string::npos);
    for (int i = 0; i < 1000; ++i)
        c.tick(0.001);
    EXPECT_TRUE(c.state().allFinite());
}

TEST(CpgController, SameSeedSameTrajectoryOtherSeedOtherStart) {
    CpgController a(ControllerConfig{}, 77), b(ControllerConfig{}, 77), other(ControllerConfig{}, 78);
    EXPECT_NE(a.state(), other.state());
    for (int i = 0; i < 3000; ++i) {
        a.tick(0.001);
        b.tick(0.001);
    }
    EXPECT_EQ(a.state(), b.state());
    a.reset(78);
    EXPECT_EQ(a.state(), other.state());
    EXPECT_EQ(a.time(), 0.0);
}

TEST(CpgController, TimeComesFromTheTickCount) {
    CpgController c(ControllerConfig{}, 1);
    for (int i = 0; i < 30000; ++i)
        c.tick(0.001);
    EXPECT_EQ(c.time(), 30.0);
    EXPECT_EQ(c.tickCount(), 30000);
}

TEST(CpgController, InvalidParametersAreRejected) {
    ControllerConfig cfg;
    cfg.stepPeriodS = 0;
    EXPECT_THROW(CpgController(cfg, 1), std::invalid_argument);
    cfg = ControllerConfig{};
    cfg.k = -2;
    EXPECT_THROW(CpgController(cfg, 1), std::invalid_argument);
    cfg = ControllerConfig{};
    cfg.cell.mu = -0.5;
    EXPECT_THROW(CpgController(cfg, 1), std::invalid_argument);
    CpgController c(ControllerConfig{}, 1);
    EXPECT_THROW(c.tick(0), std::invalid_argument);
    EXPECT_THROW(c.tick(std::nan("")), std::invalid_argument);
}

TEST(CpgController, IncrementsAddToTheCurrentPhases) {
    CpgController c(ControllerConfig{}, 1);
    c.addPhaseIncrement({-30, -60});
    EXPECT_NEAR(c.phases().phi2, 240, 1e-12);
    EXPECT_NEAR(c.phases().phi3, 120, 1e-12);
    c.addPhaseIncrement({150, 250});
    EXPECT_NEAR(c.phases().phi2, 30, 1e-12);
    EXPECT_NEAR(c.phases().phi3, 10, 1e-12);
}

TEST(CpgController, SubStepsKeepLongTicksAccurate) {
    // A 10 ms tick is split into RK4 sub-steps no longer than 0.01 model units.
    ControllerConfig cfg;
    cfg.phases = gaitPhases(Gait::G3);
    CpgController fine(cfg, 4), coarse(cfg, 4);
    for (int i = 0; i < 10000; ++i)
        fine.tick(0.001);
    for (int i = 0; i < 1000; ++i)
        coarse.tick(0.01);
    EXPECT_LT((fine.state() - coarse.state()).cwiseAbs().maxCoeff(), 1e-5);
}
