// Tests for the leg motor-neuron layer in core/cpg/cpg_controller.cpp (SPEC §3.2-3.3, §7):
// one-way locking of the coxa neurons, the impulsive double-frequency cells, and leg
// disconnection leaving the command network untouched.
#include <gtest/gtest.h>

#include <cmath>

#include "cnn/rotation.h"
#include "cpg/cpg_controller.h"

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
    cut.setCoxaGain(LegId::R3, -1);
    for (int i = 0; i < 5000; ++i) {
        ref.tick(kDt);
        cut.tick(kDt);
        ASSERT_EQ(ref.state().head<kCommandStates>(), cut.state().head<kCommandStates>()) << "tick " << i;
    }
    EXPECT_FALSE(cut.legConnected(LegId::L2));
    // Disconnected, the coxa neuron no longer follows its command cell...
    cut.setLegConnected(LegId::L2, true);
    cut.setCoxaGain(LegId::R3, +1);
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
TEST(MotorNeurons, ACoxaGainFactorScalesOnlyThatCoxasSwing) {
    CpgController fwd(ControllerConfig{}, 8), back(ControllerConfig{}, 8), held(ControllerConfig{}, 8);
    back.setCoxaGain(LegId::R1, -1.0);
    held.setCoxaGain(LegId::R1, 0.0);
    EXPECT_EQ(held.coxaGain(LegId::R1), 0.0);
    EXPECT_EQ(back.coxaGain(LegId::R1), -1.0);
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
    EXPECT_THROW(held.setCoxaGain(LegId::R1, 1.5), std::invalid_argument);
    EXPECT_THROW(held.setCoxaGain(LegId::R1, std::nan("")), std::invalid_argument);
    EXPECT_EQ(held.coxaGain(LegId::R1), 0.0) << "a refused factor leaves the last one";
}
