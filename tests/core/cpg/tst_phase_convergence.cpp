// Tests for the command network's phase locking (core/cpg/cpg_controller.cpp driving
// core/cpg/command_network.cpp): from random initial states the measured lags converge to the
// imposed ones (SPEC §7), for the gait presets and for arbitrary phase pairs.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/cnn/cycle_phase.h"
#include "core/cnn/rotation.h"
#include "core/cpg/cpg_controller.h"

using namespace hexafly;

namespace {
constexpr double kDt = 0.001;

double worstLagError(const CpgController& c, const PhasePair& p) {
    const auto lags = c.phaseMeter().lagsDeg();
    EXPECT_TRUE(lags.has_value());
    if (!lags)
        return 1e9;
    const auto imposed = legLags(p);
    double worst = 0;
    for (int j = 0; j < kLegCount; ++j)
        worst = std::max(worst, std::fabs(wrapDeg180((*lags)[j] - imposed[j])));
    return worst;
}

double runAndMeasure(const PhasePair& p, std::uint64_t seed, double seconds = 25.0) {
    ControllerConfig cfg;
    cfg.phases = p;
    CpgController c(cfg, seed);
    for (int i = 0; i < int(seconds / kDt); ++i)
        c.tick(kDt);
    return worstLagError(c, p);
}
}  // namespace

TEST(PhaseConvergence, QuarterTurnGaitsAreExact) {
    // G1 and G3 edge phases are multiples of 90 deg: the locked subspace is exactly invariant.
    for (std::uint64_t seed : {1u, 2u, 3u, 42u, 1234u}) {
        EXPECT_LT(runAndMeasure(gaitPhases(Gait::G1), seed), 0.05) << "G1 seed " << seed;
        EXPECT_LT(runAndMeasure(gaitPhases(Gait::G3), seed), 0.05) << "G3 seed " << seed;
    }
}

TEST(PhaseConvergence, G2WithinOneAndAHalfDegrees) {
    for (std::uint64_t seed : {1u, 7u, 99u}) {
        const double e = runAndMeasure(gaitPhases(Gait::G2), seed);
        EXPECT_LT(e, 1.5) << "seed " << seed;
        EXPECT_GT(e, 0.1) << "G2 is not exactly invariant: an exact result would mean the test measures nothing";
    }
}

TEST(PhaseConvergence, ArbitraryPairsOnAGridAndAtRandom) {
    std::vector<PhasePair> pairs;
    for (double p2 = 0; p2 < 360; p2 += 45)
        for (double p3 = 22.5; p3 < 360; p3 += 45)
            pairs.push_back({p2, p3});
    std::mt19937_64 rng(2024);
    for (int i = 0; i < 16; ++i)
        pairs.push_back({double(rng() % 36000) / 100.0, double(rng() % 36000) / 100.0});
    std::uint64_t seed = 10;
    for (const PhasePair& p : pairs)
        EXPECT_LT(runAndMeasure(p, seed++, 20.0), 1.5) << "phi2 " << p.phi2 << " phi3 " << p.phi3;
}

TEST(PhaseConvergence, SwitchG1ToG2SettlesWithinSixModelUnits) {
    ControllerConfig cfg;
    CpgController c(cfg, 5);
    for (int i = 0; i < 20000; ++i)
        c.tick(kDt);
    c.setPhases(gaitPhases(Gait::G2));
    const CyclePhase phase(cfg.cell);
    const double tau = c.stepPeriod() / c.cycle().period;  // s per model unit
    const auto imposed = legLags(gaitPhases(Gait::G2));
    auto instantaneousError = [&]() {
        const double ref = phase.phaseDeg(c.commandState(commandCellOfLeg(LegId::L1)));
        double worst = 0;
        for (LegId leg : kAllLegs) {
            const double lag = ref - phase.phaseDeg(c.commandState(commandCellOfLeg(leg)));
            worst = std::max(worst, std::fabs(wrapDeg180(lag - imposed[legIndex(leg)])));
        }
        return worst;
    };
    EXPECT_GT(instantaneousError(), 25.0);  // right after the switch the net is still in G1
    const int settleTicks = int(std::ceil(6.0 * tau / kDt));
    for (int i = 0; i < settleTicks; ++i)
        c.tick(kDt);
    // From 6 model units on, the error stays below 3 deg (checked over two more cycles).
    for (int i = 0; i < 3000; ++i) {
        c.tick(kDt);
        ASSERT_LT(instantaneousError(), 3.0) << "at " << (i * kDt) << " s after settling";
    }
}

TEST(PhaseConvergence, LagConventionReversesTheWave) {
    // With phase_sign = +1 (literal leads) the imposed angles become leads: L2 then *lags* L1
    // by 360 - phi2.
    ControllerConfig cfg;
    cfg.phaseSign = +1;
    cfg.phases = gaitPhases(Gait::G1);
    CpgController c(cfg, 3);
    for (int i = 0; i < 25000; ++i)
        c.tick(kDt);
    const auto lags = c.phaseMeter().lagsDeg();
    ASSERT_TRUE(lags);
    EXPECT_NEAR(wrapDeg180((*lags)[legIndex(LegId::L2)] - 90.0), 0.0, 0.05);
    EXPECT_NEAR(wrapDeg180((*lags)[legIndex(LegId::L3)] - 180.0), 0.0, 0.05);
}

TEST(PhaseConvergence, MeasuredPeriodFollowsTheSetting) {
    for (double period : {0.8, 1.5, 3.0}) {
        ControllerConfig cfg;
        cfg.stepPeriodS = period;
        CpgController c(cfg, 1);
        for (int i = 0; i < int(12 * period / kDt); ++i)
            c.tick(kDt);
        ASSERT_TRUE(c.phaseMeter().periodS());
        EXPECT_NEAR(*c.phaseMeter().periodS(), period, 2e-3 * period);
    }
}
