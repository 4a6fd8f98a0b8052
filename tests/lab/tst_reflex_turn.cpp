// The avoidance reflex's turn in front of a wall (physics/learning_session.cpp,
// core/cpg/cpg_controller.cpp's stride factors) on the real robot: from G1, G2, G3 and the
// landscape's fastest point the default turn keeps the robot upright and turns it until every
// head ray is clear, at least as far as the geometry of the wall asks; the paper's reversed-
// coxa turn stays reachable by its two switches.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/cnn/rotation.h"
#include "lab/registry/registry.h"
#include "lab/runners/learning_experiments.h"
#include "physics/learning_session.h"

using namespace hexafly;
using json = nlohmann::json;

namespace {

struct TurnOutcome {
    bool turned = false;      ///< a turn began and ended by the reflex's own clearing rule
    double turnedDeg = 0;     ///< heading change over the first turn, towards its side
    double askedDeg = 0;      ///< the heading the wall-facing ray needs to clear at the turn's end
    double worstTiltDeg = 0;  ///< max |pitch|, |roll| from the turn's start to 3 s after its end
    int falls = 0, rescues = 0, escapes = 0;
};

// The robot starts 9 mm from the +x wall of the walled 60-mm arena, facing it, walking with the
// given phases; the map stays off (the reflex still acts).
TurnOutcome turnAtTheWall(const json& phases) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
    applyParams(spec, {{"controller.phases_deg", phases}});
    spec.sim.startX = 0.5 * spec.sim.arena.size - 9.0;
    Simulation sim(spec.sim, 5);
    const auto session = makeLearningSession(spec, sim);
    session->setMode(LearningSession::Mode::Off);
    TurnOutcome out;
    double startHeading = 0, endT = -1;
    int side = 0;
    while (sim.time() < 40.0 && (endT < 0 || sim.time() < endT + 3.0)) {
        sim.step();
        session->afterStep();
        const SimSnapshot& s = sim.snapshot();
        if (side == 0 && endT < 0 && (session->turningSide() == 1 || session->turningSide() == -1)) {
            side = session->turningSide();
            startHeading = s.headingDeg;
        }
        if (side != 0)
            out.worstTiltDeg = std::max({out.worstTiltDeg, std::fabs(s.pitchDeg), std::fabs(s.rollDeg)});
        if (side != 0 && endT < 0 && session->turningSide() == 0) {
            endT = sim.time();
            out.turned = session->reflex().escapes() == 0 && session->rescues() == 0;
            out.turnedDeg = side * std::remainder(s.headingDeg - startHeading, 360.0);
            // The ray nearest the wall's normal (heading -+ 20 deg) clears the trigger distance
            // from the nose's distance d to the wall once cos(heading -+ 20) <= d / trigger.
            const double h = degToRad(s.headingDeg);
            const double noseX = s.body.xyz.x() + spec.sim.sensors.rayOriginForward * std::cos(h);
            const double d = 0.5 * spec.sim.arena.size - noseX;
            out.askedDeg = 20.0 + radToDeg(std::acos(std::min(1.0, d / spec.avoidance.triggerDistanceMm)));
        }
    }
    out.falls = session->falls();
    out.rescues = session->rescues();
    out.escapes = session->reflex().escapes();
    return out;
}

}  // namespace

TEST(ReflexTurn, TheDefaultTurnKeepsTheRobotUpFromEveryGaitAndClearsTheWall) {
    for (const json& phases : {json{300, 180}, json{240, 120}, json{180, 120}, json{135, 225}}) {
        SCOPED_TRACE("phases " + phases.dump());
        const TurnOutcome t = turnAtTheWall(phases);
        ASSERT_TRUE(t.turned) << "the turn ended by clearing the wall (escapes " << t.escapes << ", rescues "
                              << t.rescues << ")";
        EXPECT_GE(t.turnedDeg, t.askedDeg) << "turned at least as far as the wall asks";
        EXPECT_LT(t.worstTiltDeg, 30.0) << "the body stayed level";
        EXPECT_EQ(t.falls, 0);
    }
}

// The reversed-coxa turn (the paper's: the inner side's coxae reversed at once, femur and
// tibia as in walking) is two switches away, and it does reverse the coxa alone.
TEST(ReflexTurn, TheReversedCoxaTurnIsReachableByItsSwitches) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
    applyParams(spec, {{"learning.turn_whole_leg", false}, {"learning.turn_in_swing", false}});
    EXPECT_FALSE(spec.avoidance.strideChange.wholeLeg);
    EXPECT_FALSE(spec.avoidance.strideChange.inSwing);
    spec.sim.startX = 0.5 * spec.sim.arena.size - 9.0;
    Simulation sim(spec.sim, 5);
    const auto session = makeLearningSession(spec, sim);
    bool sawTurn = false;
    while (sim.time() < 30.0 && !sawTurn) {
        sim.step();
        session->afterStep();
        const int side = session->turningSide();
        if (side != 1 && side != -1)
            continue;
        sawTurn = true;
        for (LegId leg : kAllLegs) {
            const bool inner = (side == 1) == isLeftLeg(leg);
            EXPECT_EQ(sim.controller().strideFactor(leg), inner ? -1.0 : 1.0) << legName(leg) << ": at once";
        }
    }
    ASSERT_TRUE(sawTurn);
    EXPECT_FALSE(sim.controller().strideChange().wholeLeg);
}
