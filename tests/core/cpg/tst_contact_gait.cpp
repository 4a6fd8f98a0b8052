// Tests for core/cpg/contact_gait.cpp on synthetic contacts: feet that step at a gait's lags
// with a given duty factor read as that gait, also when the hind feet stay down longer at both
// ends (as the swing gates keep them), a pair far from Table 5.1 as free, a robot that stops
// stepping as unread; the tally adds the times up.
#include <cmath>

#include <gtest/gtest.h>

#include "core/cpg/contact_gait.h"

using namespace hexafly;

namespace {
// Every foot down for its duty factor of each period, centred a quarter period after its own
// lag (the CPG's lags of p); hindExtra lengthens the hind feet's bouts at both ends.
std::array<bool, kLegCount> contactsAt(double t, const PhasePair& p, double duty, double hindExtra = 0,
                                       double period = 1.5) {
    const auto lags = legLags(p);
    std::array<bool, kLegCount> c{};
    for (int j = 0; j < kLegCount; ++j) {
        const double cyc = std::fmod(t / period - lags[j] / 360.0 + 10.0, 1.0);
        const double d = duty + (j >= 4 ? hindExtra : 0.0);
        c[j] = std::fabs(cyc - 0.25) < d / 2 || std::fabs(cyc - 1.25) < d / 2;
    }
    return c;
}

ContactGaitMeter walked(const PhasePair& p, double duty, double untilS, double hindExtra = 0) {
    ContactGaitMeter m;
    for (int i = 1; i * 0.01 <= untilS; ++i)
        m.update(i * 0.01, contactsAt(i * 0.01, p, duty, hindExtra));
    return m;
}
}  // namespace

TEST(ContactGait, FeetThatStepAtAGaitsLagsReadAsThatGait) {
    const ContactGaitMeter m = walked(gaitPhases(Gait::G2), 0.6, 12.0);
    const auto r = m.reading();
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->phases.phi2, 240, 2.5);
    EXPECT_NEAR(r->phases.phi3, 120, 2.5);
    EXPECT_EQ(r->nearest, Gait::G2);
    EXPECT_TRUE(r->named());
    for (double d : r->duty)
        EXPECT_NEAR(d, 0.6, 0.02);
    EXPECT_NEAR(r->lagsDeg[std::size_t(legIndex(LegId::R1))], 180, 2.5);
}

TEST(ContactGait, FeetKeptDownLongerAtBothEndsStillReadAsTheirGait) {
    // The hind feet down 0.75 of the cycle, the others 0.55: touchdowns 36 deg earlier behind,
    // the bouts' midpoints where the CPG put them.
    const auto r = walked(gaitPhases(Gait::G3), 0.55, 12.0, 0.2).reading();
    ASSERT_TRUE(r);
    EXPECT_LT(r->distanceDeg, 3.0);
    EXPECT_EQ(r->nearest, Gait::G3);
    EXPECT_NEAR(r->duty[4], 0.75, 0.02);
    EXPECT_NEAR(r->duty[0], 0.55, 0.02);
}

TEST(ContactGait, ATapInSwingAndALiftInStanceAreNotStanceBouts) {
    // G2 with every hind foot tapping the ground for 50 ms mid-swing and L1 lifting for 50 ms
    // mid-stance (what the hind feet of a slow gait do on the robot).
    ContactGaitMeter m;
    const PhasePair g2 = gaitPhases(Gait::G2);
    const auto lags = legLags(g2);
    for (int i = 1; i * 0.01 <= 12.0; ++i) {
        const double t = i * 0.01;
        auto c = contactsAt(t, g2, 0.6);
        for (int j : {4, 5}) {
            const double cyc = std::fmod(t / 1.5 - lags[j] / 360.0 + 10.0, 1.0);
            c[j] = c[j] || std::fabs(cyc - 0.75) < 0.017;  // (swing is 0.55-0.95 of the cycle)
        }
        const double l1 = std::fmod(t / 1.5 + 10.0, 1.0);
        c[0] = c[0] && std::fabs(l1 - 0.25) >= 0.017;
        m.update(t, c);
    }
    const auto r = m.reading();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->nearest, Gait::G2);
    EXPECT_LT(r->distanceDeg, 3.0);
}

TEST(ContactGait, APairFarFromTable51IsAFreeGait) {
    // (135, 225): 142 deg from G1 and G3 (sqrt(135^2 + 45^2)), 148 from G2 (sqrt(2) 105).
    // (10-ms samples of a 1.5-s cycle: a touchdown is placed within 1.2 deg.)
    const auto r = walked({135, 225}, 0.55, 12.0).reading();
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->phases.phi2, 135, 2.5);
    EXPECT_NEAR(r->phases.phi3, 225, 2.5);
    EXPECT_FALSE(r->named());
    EXPECT_NEAR(r->distanceDeg, std::hypot(135.0, 45.0), 3.0);
}

TEST(ContactGait, NoReadingBeforeTwoCyclesOrAfterTheFeetStopStepping) {
    EXPECT_FALSE(walked(gaitPhases(Gait::G1), 0.6, 2.0).reading());
    ContactGaitMeter m = walked(gaitPhases(Gait::G1), 0.6, 12.0);
    ASSERT_TRUE(m.reading());
    std::array<bool, kLegCount> down{};
    down.fill(true);
    for (int i = 1; i <= 400; ++i)  // 4 s with every foot down
        m.update(12.0 + i * 0.01, down);
    EXPECT_FALSE(m.reading());
}

TEST(ContactGait, TheTallyAddsTimeByGaitAndTheGapToTheCommand) {
    ContactGaitTally tally;
    ContactGaitReading g3;
    g3.phases = {190, 10};
    g3.nearest = Gait::G3;
    g3.distanceDeg = phaseDistanceDeg(g3.phases, gaitPhases(Gait::G3));
    ContactGaitReading free = g3;
    free.distanceDeg = 90;
    tally.add(0.5, g3, gaitPhases(Gait::G3));
    tally.add(0.25, free, {190, 10});
    tally.add(0.25, std::nullopt, {190, 10});
    EXPECT_DOUBLE_EQ(tally.namedS[2], 0.5);
    EXPECT_DOUBLE_EQ(tally.freeS, 0.25);
    EXPECT_DOUBLE_EQ(tally.unreadS, 0.25);
    EXPECT_NEAR(tally.meanCommandGapDeg(), (0.5 * std::hypot(10.0, 10.0) + 0.25 * 0.0) / 0.75, 1e-12);
}
