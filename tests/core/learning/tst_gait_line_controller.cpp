// Tests for core/learning/gait_line_controller.cpp: the line through Table 5.1's gaits, the
// nearest point of a start off it, the integral law with its clamps and its 40-deg steps, and
// the controller in place of the map in a SpeedLearner (nothing learned), against hand-worked
// cases.
#include <cmath>

#include <gtest/gtest.h>

#include "core/learning/gait_line_controller.h"
#include "core/learning/speed_learner.h"

using namespace hexafly;

namespace {
void expectPhases(const PhasePair& p, double phi2, double phi3) {
    EXPECT_NEAR(p.phi2, phi2, 1e-9);
    EXPECT_NEAR(p.phi3, phi3, 1e-9);
}
}  // namespace

TEST(GaitLine, PassesThroughTheGaitsOfTable51) {
    expectPhases(gaitLinePoint(0.0), 180, 0);          // G3
    expectPhases(gaitLinePoint(1.0 / 3.0), 240, 120);  // G2
    expectPhases(gaitLinePoint(0.5), 270, 180);        // G1
    expectPhases(gaitLinePoint(1.0), 0, 0);            // (360, 360): a side's legs together
    EXPECT_NEAR(nearestGaitLineU(gaitPhases(Gait::G2)), 1.0 / 3.0, 1e-6);
    EXPECT_NEAR(nearestGaitLineU(gaitPhases(Gait::G1)), 0.5, 1e-6);
    EXPECT_NEAR(nearestGaitLineU(gaitPhases(Gait::G3)), 0.0, 1e-6);
}

TEST(GaitLine, AStartOffTheLineJoinsItsNearestPoint) {
    // Fig. 5.10's start (135, 225): near u = 1/2 + d the squared distance is
    // (135 + 180 d)^2 + (45 - 360 d)^2 = 20250 + 16200 d + 162000 d^2, least at d = -0.05
    // (G3 and G1 tie at 20250, the minimum is 19845).
    const double u = nearestGaitLineU({135, 225});
    EXPECT_NEAR(u, 0.45, 1e-6);
    expectPhases(gaitLinePoint(u), 261, 162);
}

TEST(GaitLineController, IntegratesTheErrorAndStepsAtMostFortyDegrees) {
    GaitLineController c;  // gain 1.5 per BL/s, 40-deg steps
    // From G2 (u = 1/3), 0.1 BL/s too fast: u = 1/3 + 0.15, the point (267, 174); the step
    // (+27, +54) is shortened to (+20, +40), along the line.
    const PhaseIncrement a = c.step(0.1, gaitPhases(Gait::G2));
    EXPECT_NEAR(c.u(), 1.0 / 3.0 + 0.15, 1e-9);
    EXPECT_NEAR(a.dphi2, 20, 1e-9);
    EXPECT_NEAR(a.dphi3, 40, 1e-9);
    // Where the phases got to (260, 160), on target: u stays, the step finishes the way.
    const PhaseIncrement b = c.step(0.0, {260, 160});
    EXPECT_NEAR(c.u(), 1.0 / 3.0 + 0.15, 1e-9);
    EXPECT_NEAR(b.dphi2, 7, 1e-9);
    EXPECT_NEAR(b.dphi3, 14, 1e-9);
    // A failed trial takes back the last step's move of u.
    c.step(0.2, {267, 174});
    EXPECT_NEAR(c.u(), 1.0 / 3.0 + 0.45, 1e-9);
    c.undo();
    EXPECT_NEAR(c.u(), 1.0 / 3.0 + 0.15, 1e-9);
}

TEST(GaitLineController, StopsAtTheEndsOfTheLine) {
    GaitLineController c;
    const PhaseIncrement a = c.step(-0.5, gaitPhases(Gait::G3));  // too slow at the fast end
    EXPECT_EQ(c.u(), 0.0);
    EXPECT_EQ(a.dphi2, 0.0);
    EXPECT_EQ(a.dphi3, 0.0);
    c.step(5.0, gaitPhases(Gait::G3));  // far too fast: the slow end, no further
    EXPECT_EQ(c.u(), 1.0);
    c.restart();  // phases set anew: the next step starts from them
    c.step(0.0, gaitPhases(Gait::G1));
    EXPECT_NEAR(c.u(), 0.5, 1e-6);
    EXPECT_THROW(GaitLineController(GaitLineParams{0.0, 40}), std::invalid_argument);
    EXPECT_THROW(GaitLineController(GaitLineParams{1.0, 200}), std::invalid_argument);
}

TEST(GaitLineController, StandsInForTheMapInASpeedLearnerWhichLearnsNothing) {
    MotorMap map(MotorMapParams{}, 7);
    const MotorMap before = map;
    SpeedLearner l(&map, SpeedProtocol{}, ReferenceProfile::constant(0.5));
    l.useGaitLine({});
    // A plant that walks 0.6 BL/s whatever its phases, at G1: every window is 0.1 too fast.
    PhasePair phases = gaitPhases(Gait::G1);
    double x = 0;
    int actions = 0;
    for (int i = 1; i <= 1000; ++i) {  // 10 s: two windows
        x += 0.6 * 2.5 * 0.01;
        l.setPhases(phases);
        if (const auto inc = l.update(i * 0.01, {x, 0}, false)) {
            phases = applyIncrement(phases, *inc);
            ++actions;
        }
    }
    ASSERT_EQ(actions, 2);
    ASSERT_EQ(l.iterations().size(), 2u);
    EXPECT_NEAR(l.gaitLine()->u(), 0.5 + 2 * 1.5 * 0.1, 1e-6);
    EXPECT_EQ(l.iterations()[1].winner, -1);
    EXPECT_NEAR(l.iterations()[1].dphi2, 20, 1e-6) << "the logged action is the controller's";
    EXPECT_FALSE(l.iterations()[1].improved);
    for (int i = 0; i < map.neurons(); ++i) {
        EXPECT_EQ(map.wOut(i), before.wOut(i)) << "the map neither acts nor learns (neuron " << i << ")";
        EXPECT_EQ(map.wIn(i), before.wIn(i)) << i;
    }
}
