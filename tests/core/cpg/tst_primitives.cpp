// Tests for core/cpg/primitives.cpp and core/cpg/leg_kinematics.cpp: driven by the real CNN
// signals, the primitives keep the stance foot on the ground and give the design stride
// (SPEC §3.4, §7: height error < 0.02 mm, strides within 3 % of S = 1.8 mm).
#include <cmath>

#include <gtest/gtest.h>

#include "core/cpg/cpg_controller.h"
#include "core/cpg/leg_kinematics.h"
#include "core/cpg/primitive_design.h"

using namespace hexafly;

namespace {
struct LegTrace {
    double maxStanceHeight = 0;  // max |z| during commanded stance, mm
    double minX = 1e9, maxX = -1e9;
    double maxSwingHeight = -1e9;
};

std::array<LegTrace, kLegCount> traceLegs(Gait gait, const PrimitiveDesign& design) {
    ControllerConfig cfg;
    cfg.phases = gaitPhases(gait);
    cfg.primitives = designLegPrimitives(design);
    CpgController c(cfg, 3);
    for (int i = 0; i < 20000; ++i)
        c.tick(0.001);
    std::array<LegTrace, kLegCount> t;
    for (int i = 0; i < 3000; ++i) {
        c.tick(0.001);
        for (LegId leg : kAllLegs) {
            const int j = legIndex(leg);
            const auto foot = footPosition(defaultLegGeometry(legType(leg)), c.output().angles[j], isLeftLeg(leg));
            if (c.output().signals[j].c2 > 0) {  // the AEP-PEP half-cycle the primitives were fitted on
                t[j].maxStanceHeight = std::max(t[j].maxStanceHeight, std::fabs(foot.z()));
                t[j].minX = std::min(t[j].minX, foot.x());
                t[j].maxX = std::max(t[j].maxX, foot.x());
            } else if (!c.output().stance[j]) {
                t[j].maxSwingHeight = std::max(t[j].maxSwingHeight, foot.z());
            }
        }
    }
    return t;
}
}  // namespace

TEST(Primitives, StanceFootStaysOnTheGroundWithTheDesignStride) {
    for (const PrimitiveDesign& design : {PrimitiveDesign{}, specPrimitiveDesign()})
        for (Gait g : {Gait::G1, Gait::G2, Gait::G3}) {
            const auto t = traceLegs(g, design);
            for (LegId leg : kAllLegs) {
                const LegTrace& lt = t[legIndex(leg)];
                EXPECT_LT(lt.maxStanceHeight, 0.02) << gaitName(g) << " " << legName(leg);
                EXPECT_NEAR(lt.maxX - lt.minX, design.stride, 0.03 * design.stride)
                    << gaitName(g) << " " << legName(leg) << " stride";
                EXPECT_GT(lt.maxSwingHeight, 0.25) << gaitName(g) << " " << legName(leg) << " swing clearance";
            }
        }
}

TEST(Primitives, StanceLinesAndExtremePositionsMatchTheSpec) {
    // SPEC §3.4 "verification with the actual CNN signals": lateral stance line d (foot to coxa
    // base) F 0.826-0.915, M 1.262-1.302, H 1.304-1.494 mm; AEP/PEP x near the nominal table.
    ControllerConfig cfg;
    cfg.phases = gaitPhases(Gait::G3);
    cfg.primitives = {specTableLegPrimitive(LegType::Front), specTableLegPrimitive(LegType::Middle),
                      specTableLegPrimitive(LegType::Hind)};
    CpgController c(cfg, 3);
    for (int i = 0; i < 20000; ++i)
        c.tick(0.001);
    const double dLo[3] = {0.826, 1.262, 1.304}, dHi[3] = {0.915, 1.302, 1.494};
    const double aepX[3] = {1.047, 0.343, -0.400}, pepX[3] = {-0.753, -1.457, -2.200};
    std::array<double, kLegCount> lo, hi, aep{}, pep{};
    lo.fill(1e9);
    hi.fill(-1e9);
    std::array<bool, kLegCount> prev = c.output().stance;
    for (int i = 0; i < 3000; ++i) {
        c.tick(0.001);
        for (LegId leg : kAllLegs) {
            const int j = legIndex(leg);
            const LegGeometry g = defaultLegGeometry(legType(leg));
            const auto foot = footPosition(g, c.output().angles[j], isLeftLeg(leg));
            const bool st = c.output().stance[j];
            if (st) {
                lo[j] = std::min(lo[j], std::fabs(foot.y()) - g.baseY);
                hi[j] = std::max(hi[j], std::fabs(foot.y()) - g.baseY);
            }
            if (st && !prev[j])
                aep[j] = foot.x();
            if (!st && prev[j])
                pep[j] = foot.x();
            prev[j] = st;
        }
    }
    for (LegId leg : kAllLegs) {
        const int j = legIndex(leg), t = int(legType(leg));
        EXPECT_NEAR(lo[j], dLo[t], 0.01) << legName(leg);
        EXPECT_NEAR(hi[j], dHi[t], 0.01) << legName(leg);
        EXPECT_NEAR(aep[j], aepX[t], 0.05) << legName(leg) << " AEP";
        EXPECT_NEAR(pep[j], pepX[t], 0.05) << legName(leg) << " PEP";
    }
}

TEST(Primitives, JointConventionAndTurningSign) {
    const LegPrimitive prim = specTableLegPrimitive(LegType::Middle);
    const MotorSignals s{0.5, 0.2, -0.3};
    const LegAngles a = evaluatePrimitive(prim, s);
    const JointCommand j = toJointCommand(a);
    EXPECT_DOUBLE_EQ(j.coxa, a.psi);
    EXPECT_DOUBLE_EQ(j.femur, a.alphaF + 60.0);
    EXPECT_DOUBLE_EQ(j.tibia, -a.kappa);
    const LegAngles flipped = evaluatePrimitive(prim, s, -1.0);
    EXPECT_DOUBLE_EQ(flipped.psi, prim.coxaYaw.offset - prim.coxaYaw.c1 * s.c1);
    EXPECT_DOUBLE_EQ(flipped.alphaF, a.alphaF);
    // Lift acts in swing only.
    const LegAngles swing = evaluatePrimitive(prim, {0, -1, 0});
    const LegAngles stance = evaluatePrimitive(prim, {0, 1, 0});
    EXPECT_DOUBLE_EQ(swing.alphaF - stance.alphaF, 20.0);
    EXPECT_TRUE(commandedStance(prim, {0, 0.1, 0}));
    EXPECT_FALSE(commandedStance(prim, {0, -0.1, 0}));
    // A swing gate keeps the foot down a little into the negative half-wave.
    LegPrimitive gated = prim;
    gated.swingGate = 0.25;
    EXPECT_TRUE(commandedStance(gated, {0, -0.2, 0}));
    EXPECT_DOUBLE_EQ(evaluatePrimitive(gated, {0, -0.2, 0}).alphaF, evaluatePrimitive(gated, {0, 0.2, 0}).alphaF)
        << "middle femur has no yC2 term: with the gate closed, +-yC2 give the same pose";
    EXPECT_DOUBLE_EQ(swingLift(gated, {0, -1, 0}), 1.0);
    EXPECT_DOUBLE_EQ(swingLift(gated, {0, -0.625, 0}), 0.5);
}

TEST(PrimitiveDesign, ReproducesTheSpecTable) {
    // SPEC §3.4 fitted its table for S = 1.8 mm; the fitter, given the same inputs, agrees.
    const PrimitiveDesign spec = specPrimitiveDesign();
    for (LegType t : {LegType::Front, LegType::Middle, LegType::Hind}) {
        const LegPrimitive fit = designLegPrimitive(t, spec), table = specTableLegPrimitive(t);
        for (auto [a, b] : {std::pair{fit.coxaYaw, table.coxaYaw}, std::pair{fit.femurElevation, table.femurElevation},
                            std::pair{fit.kneeFlexion, table.kneeFlexion}}) {
            EXPECT_NEAR(a.offset, b.offset, 0.6) << legTypeName(t);
            EXPECT_NEAR(a.c1, b.c1, 0.6) << legTypeName(t);
            EXPECT_NEAR(a.c2, b.c2, 0.6) << legTypeName(t);
            EXPECT_NEAR(a.d1, b.d1, 0.6) << legTypeName(t);
            EXPECT_DOUBLE_EQ(a.lift, b.lift);
        }
    }
}

TEST(PrimitiveDesign, AnyReachableStrideKeepsTheFootOnTheGround) {
    for (double stride : {0.8, 1.2, 1.5, 1.8}) {
        PrimitiveDesign d;
        d.stride = stride;
        for (LegType t : {LegType::Front, LegType::Middle, LegType::Hind}) {
            PrimitiveFitReport r;
            designLegPrimitive(t, d, &r);
            EXPECT_LT(r.maxHeightErrorMm, 0.02) << legTypeName(t) << " S " << stride;
            EXPECT_NEAR(r.strideMm, stride, 0.03 * stride) << legTypeName(t);
        }
    }
}

TEST(PrimitiveDesign, UnreachableDesignsAreRejected) {
    PrimitiveDesign d;
    d.stride = 6.0;
    EXPECT_THROW(designLegPrimitives(d), std::invalid_argument);
    d = PrimitiveDesign{};
    d.legs[0].stanceLine = 3.0;  // beyond the front leg's reach at 0.55 mm height
    EXPECT_THROW(designLegPrimitives(d), std::invalid_argument);
    d = PrimitiveDesign{};
    d.legs[2].swingGate = 1.0;
    EXPECT_THROW(designLegPrimitives(d), std::invalid_argument);
}

TEST(PrimitiveDesign, InverseKinematicsRoundTrips) {
    const LegGeometry g = defaultLegGeometry(LegType::Middle);
    for (double reach : {0.9, 1.3, 1.7}) {
        const auto a = legPlaneInverseKinematics(g, reach, 12.0);
        ASSERT_TRUE(a);
        const auto foot = footPosition(g, *a, true);
        EXPECT_NEAR(foot.z(), 0.0, 1e-9);
        EXPECT_NEAR(std::hypot(foot.x() - g.baseX, foot.y() - g.baseY), reach, 1e-9);
    }
    EXPECT_FALSE(legPlaneInverseKinematics(g, 5.0, 0.0));
}
