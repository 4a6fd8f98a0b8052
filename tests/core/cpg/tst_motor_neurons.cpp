// Tests for the leg motor-neuron layer in core/cpg/cpg_controller.cpp (SPEC §3.2-3.3, §7):
// one-way locking of the coxa neurons, the impulsive double-frequency cells, and leg
// disconnection leaving the command network untouched, and the stride factors of the reflex's turn.
#include <cmath>

#include <gtest/gtest.h>

#include "core/cnn/rotation.h"
#include "core/cpg/cpg_controller.h"
#include "core/cpg/leg_kinematics.h"

using namespace hexafly;

namespace {
constexpr double kDt = 0.001;
void run(CpgController& c, double seconds) {
    for (int i = 0; i < int(std::lround(seconds / kDt)); ++i)
        c.tick(kDt);
}
double geometricDeg(const Vec2& x) {
    return radToDeg(std::atan2(x.y(), x.x()));
}
}  // namespace

TEST(MotorNeurons, CoxaNeuronLocksToItsCommandCell) {
    CpgController c(ControllerConfig{}, 11);
    run(c, 20);
    for (LegId leg : kAllLegs)
        EXPECT_LT((c.coxaNeuronState(leg) - c.commandState(commandCellOfLeg(leg))).norm(), 1e-4) << legName(leg);
}

TEST(MotorNeurons, DoubleFrequencyCellsLockImpulsively) {
    CpgController c(ControllerConfig{}, 12);
    run(c, 20);
    double worstAngle = 0;
    std::array<std::int64_t, kLegCount> counts{};
    for (LegId leg : kAllLegs)
        counts[legIndex(leg)] = c.impulseCount(leg);
    for (int i = 0; i < 3000; ++i) {  // two stepping cycles
        c.tick(kDt);
        for (LegId leg : kAllLegs) {
            if (!c.hasDoubleCell(leg))
                continue;
            const double diff = geometricDeg(c.doubleCellState(leg)) - 2.0 * geometricDeg(c.coxaNeuronState(leg));
            worstAngle = std::max(worstAngle, std::fabs(wrapDeg180(diff)));
            if (c.impulseCount(leg) != counts[legIndex(leg)]) {
                EXPECT_LT(c.lastImpulseJump(leg), 1e-3) << legName(leg) << " steady-state reset jump";
            }
        }
    }
    EXPECT_LT(worstAngle, 8.0);
    for (LegId leg : kAllLegs)  // two impulses per cycle (touch-down and lift-off) for 2 cycles
        EXPECT_EQ(c.impulseCount(leg) - counts[legIndex(leg)], c.hasDoubleCell(leg) ? 4 : 0) << legName(leg);
    for (LegId leg : {LegId::L3, LegId::R3})
        EXPECT_EQ(c.doubleCellState(leg).norm(), 0.0) << "hind legs have no double-frequency cell";
}

TEST(MotorNeurons, FirstImpulsesCorrectLargeErrors) {
    // From a random start the D cell is far from 2 theta_C: the first jumps are large.
    CpgController c(ControllerConfig{}, 13);
    double maxJump = 0;
    for (int i = 0; i < 1500; ++i) {
        c.tick(kDt);
        maxJump = std::max(maxJump, c.lastImpulseJump(LegId::L1));
    }
    EXPECT_GT(maxJump, 0.05);
}

TEST(MotorNeurons, WithoutImpulsesTheDoubleCellDrifts) {
    ControllerConfig cfg;
    cfg.impulseGain = 0.0;
    CpgController c(cfg, 12);
    run(c, 20);
    double worst = 0;
    for (int i = 0; i < 1500; ++i) {
        c.tick(kDt);
        const double diff =
            geometricDeg(c.doubleCellState(LegId::L2)) - 2.0 * geometricDeg(c.coxaNeuronState(LegId::L2));
        worst = std::max(worst, std::fabs(wrapDeg180(diff)));
    }
    EXPECT_GT(worst, 8.0) << "a free double cell keeps its random phase: the impulses are what lock it";
}

TEST(MotorNeurons, DisconnectingALegLeavesTheCommandNetUntouched) {
    CpgController ref(ControllerConfig{}, 21), cut(ControllerConfig{}, 21);
    run(ref, 5);
    run(cut, 5);
    cut.setLegConnected(LegId::L2, false);
    cut.setStrideFactor(LegId::R3, -1);
    for (int i = 0; i < 5000; ++i) {
        ref.tick(kDt);
        cut.tick(kDt);
        ASSERT_EQ(ref.state().head<kCommandStates>(), cut.state().head<kCommandStates>()) << "tick " << i;
    }
    EXPECT_FALSE(cut.legConnected(LegId::L2));
    // Disconnected, the coxa neuron no longer follows its command cell...
    cut.setLegConnected(LegId::L2, true);
    cut.setStrideFactor(LegId::R3, +1);
    // ...reconnected, it re-locks, and the command net is still identical.
    for (int i = 0; i < 10000; ++i) {
        ref.tick(kDt);
        cut.tick(kDt);
    }
    EXPECT_EQ(ref.state().head<kCommandStates>(), cut.state().head<kCommandStates>());
    EXPECT_LT((cut.coxaNeuronState(LegId::L2) - cut.commandState(commandCellOfLeg(LegId::L2))).norm(), 1e-4);
}

TEST(MotorNeurons, DisconnectedNeuronRunsFreeAndRelocks) {
    // Shift R2's command cell by 90 deg while its coxa neuron is disconnected: the neuron keeps
    // its old phase (it is not pulled), then re-locks once reconnected.
    CpgController c(ControllerConfig{}, 22);
    run(c, 10);
    c.setLegConnected(LegId::R2, false);
    c.setLegLag(LegId::R2, c.network().edgePhase(edgeOfLeg(LegId::R2)) + 90.0);
    run(c, 5);
    const auto gap = [&]() {
        return (c.coxaNeuronState(LegId::R2) - c.commandState(commandCellOfLeg(LegId::R2))).norm();
    };
    EXPECT_GT(gap(), 0.5);  // ~ 2 r sin(45 deg) for a 90 deg phase gap on a cycle of radius ~1
    c.setLegConnected(LegId::R2, true);
    run(c, 10);
    EXPECT_LT(gap(), 1e-4);
}

// The avoidance reflex's inner-side factor (learning.turn_inner_gain): the coxa command is
// linear in it, so 0 is halfway between walking (+1) and turning on the spot (-1), tick by
// tick; the other legs and the network do not notice; outside [-1, 1] is refused.
TEST(MotorNeurons, AStrideFactorScalesOnlyThatCoxasSwing) {
    CpgController fwd(ControllerConfig{}, 8), back(ControllerConfig{}, 8), held(ControllerConfig{}, 8);
    back.setStrideFactor(LegId::R1, -1.0);
    held.setStrideFactor(LegId::R1, 0.0);
    EXPECT_EQ(held.strideFactor(LegId::R1), 0.0);
    EXPECT_EQ(back.strideFactor(LegId::R1), -1.0);
    double swing = 0;
    for (int i = 0; i < 3000; ++i) {
        fwd.tick(kDt);
        back.tick(kDt);
        held.tick(kDt);
        const double f = fwd.output().angles[legIndex(LegId::R1)].psi,
                     b = back.output().angles[legIndex(LegId::R1)].psi;
        ASSERT_NEAR(held.output().angles[legIndex(LegId::R1)].psi, 0.5 * (f + b), 1e-9) << "tick " << i;
        ASSERT_EQ(held.output().angles[legIndex(LegId::L1)].psi, fwd.output().angles[legIndex(LegId::L1)].psi);
        swing = std::max(swing, std::fabs(f - b));
    }
    EXPECT_GT(swing, 5.0) << "the factor changed something";
    EXPECT_EQ(held.state(), fwd.state()) << "the network and the motor neurons run on unchanged";
    EXPECT_THROW(held.setStrideFactor(LegId::R1, 1.5), std::invalid_argument);
    EXPECT_THROW(held.setStrideFactor(LegId::R1, std::nan("")), std::invalid_argument);
    EXPECT_EQ(held.strideFactor(LegId::R1), 0.0) << "a refused factor leaves the last one";
}

namespace {
/// Sideways sweep (max - min of the foot's lateral position, mm) of one leg's commanded stance
/// over a cycle, its foot placed by the leg-plane kinematics the primitives were fitted on.
double stanceSidewaysSweepMm(CpgController& c, LegId leg) {
    const LegGeometry g = defaultLegGeometry(legType(leg));
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < int(1.5 / kDt); ++i) {
        c.tick(kDt);
        if (!c.output().stance[legIndex(leg)] ||
            swingLift(c.config().primitives[int(legType(leg))], c.output().signals[legIndex(leg)]) > 0)
            continue;
        const double y = footPosition(g, c.output().angles[legIndex(leg)], true).y();
        lo = std::min(lo, y);
        hi = std::max(hi, y);
    }
    return hi - lo;
}
}  // namespace

// learning.turn_whole_leg: reversing the coxa alone drags a front or hind stance foot sideways
// (its femur and knee still reach for the foot's forward position when it is behind); with
// the whole leg reversed the foot retraces its straight stance line. The middle legs, centred
// on psi = 0, have no c1 terms in the femur and knee, so either way is the same for them.
TEST(MotorNeurons, AWholeLegReversalKeepsTheFootOnItsStanceLine) {
    for (LegId leg : {LegId::L1, LegId::L3, LegId::L2}) {
        CpgController walk(ControllerConfig{}, 4), coxa(ControllerConfig{}, 4), whole(ControllerConfig{}, 4);
        whole.setStrideChange({true, false});
        for (CpgController* c : {&walk, &coxa, &whole})
            run(*c, 10);
        coxa.setStrideFactor(leg, -1.0);
        whole.setStrideFactor(leg, -1.0);
        const double walking = stanceSidewaysSweepMm(walk, leg), coxaAlone = stanceSidewaysSweepMm(coxa, leg),
                     wholeLeg = stanceSidewaysSweepMm(whole, leg);
        EXPECT_NEAR(wholeLeg, walking, 0.02) << legName(leg) << ": the reversed foot retraces the walking one's line";
        if (leg == LegId::L2)
            EXPECT_NEAR(coxaAlone, walking, 0.02) << "the middle leg's femur and knee have no c1 terms";
        else
            EXPECT_GT(coxaAlone, walking + 0.5) << legName(leg) << ": the coxa alone sweeps the foot sideways";
    }
}

// learning.turn_in_swing: a new factor waits for the leg's swing and is reached by its
// touchdown; no leg's factor moves while its foot is commanded down, and a stance leg's coxa
// command moves no more in a tick than walking moves it.
TEST(MotorNeurons, AStrideFactorChangesOnlyInSwingAndArrivesByTouchdown) {
    CpgController c(ControllerConfig{}, 6), ref(ControllerConfig{}, 6);
    c.setStrideChange({true, true});
    run(c, 10);
    run(ref, 10);
    for (LegId leg : kAllLegs)
        c.setStrideFactor(leg, -1.0);
    EXPECT_EQ(c.strideTarget(LegId::R2), -1.0);
    std::array<int, kLegCount> swings{};  // swings begun after the factor was set
    std::array<bool, kLegCount> wasSwinging{};
    for (LegId leg : kAllLegs)
        wasSwinging[legIndex(leg)] =
            swingLift(c.config().primitives[int(legType(leg))], c.output().signals[legIndex(leg)]) > 0;
    std::array<bool, kLegCount> begunAfter{};
    double worstStep = 0, walkingStep = 0;
    for (int i = 0; i < int(3.0 / kDt); ++i) {
        std::array<double, kLegCount> before{}, factor{}, psiRef{};
        for (LegId leg : kAllLegs) {
            before[legIndex(leg)] = c.output().angles[legIndex(leg)].psi;
            factor[legIndex(leg)] = c.strideFactor(leg);
            psiRef[legIndex(leg)] = ref.output().angles[legIndex(leg)].psi;
        }
        c.tick(kDt);
        ref.tick(kDt);
        for (LegId leg : kAllLegs) {
            const int j = legIndex(leg);
            const bool swinging = swingLift(c.config().primitives[int(legType(leg))], c.output().signals[j]) > 0;
            if (!swinging) {
                ASSERT_EQ(c.strideFactor(leg), factor[j]) << legName(leg) << " changed its factor in stance";
                worstStep = std::max(worstStep, std::fabs(c.output().angles[j].psi - before[j]));
                walkingStep = std::max(walkingStep, std::fabs(ref.output().angles[j].psi - psiRef[j]));
            }
            if (!wasSwinging[j] && swinging)
                begunAfter[j] = true;
            if (wasSwinging[j] && !swinging && begunAfter[j] && ++swings[j] == 1) {
                EXPECT_EQ(c.strideFactor(leg), -1.0) << legName(leg) << " reached the new factor by touchdown";
            }
            wasSwinging[j] = swinging;
        }
    }
    for (LegId leg : kAllLegs)
        EXPECT_GE(swings[legIndex(leg)], 1) << legName(leg) << " swung";
    EXPECT_LE(worstStep, 1.05 * walkingStep) << "no stance coxa jumps";
}
