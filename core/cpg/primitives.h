// Primitive functions (docs/MODEL.md §4): motor-neuron outputs -> coxa/femur/tibia commands.
// Every primitive has the form  angle = offset + c1*yC1 + c2*yC2 + d1*yD1 + lift*[-yC2]+
// where yC1 ~ cos(theta), yC2 ~ sin(theta) come from the leg's coxa motor neuron,
// yD1 ~ cos(2 theta) from its double-frequency cell (front and middle legs), all normalised
// by the cycle's output amplitude, and [u]+ = max(0, u) gates the lift to swing.
// Stance is commanded while the coxa neuron retracts: yC2 > 0 (theta in (0, pi)).
#pragma once

#include <array>

#include "core/cpg/legs.h"

namespace hexafly {

struct PrimitiveTerm {
    double offset = 0;  ///< deg
    double c1 = 0;      ///< deg per unit of yC1
    double c2 = 0;      ///< deg per unit of yC2
    double d1 = 0;      ///< deg per unit of yD1 (double frequency)
    double lift = 0;    ///< deg, swing-gated: lift * max(0, -yC2)
};

/// One leg type's three primitives, in the leg-plane angles of docs/MODEL.md §4.
struct LegPrimitive {
    PrimitiveTerm coxaYaw;         ///< psi, deg; > 0 puts the foot anterior (both sides)
    PrimitiveTerm femurElevation;  ///< alpha_f, deg, positive up
    PrimitiveTerm kneeFlexion;     ///< kappa, deg
    /// Swing gate g in [0, 1): the lift acts as lift * max(0, -yC2 - g) / (1 - g), so the foot
    /// stays down while yC2 > -g, i.e. for asin(g) of phase on each side of the AEP-PEP stance.
    /// g = 0 is the paper's (docs/MODEL.md §4) [-yC2]+ (duty factor 0.5); g > 0 overlaps the stances of
    /// successive tripods near AEP and PEP, where the coxa barely moves.
    double swingGate = 0.0;
};

/// The fitted table as printed in the paper (docs/MODEL.md §4) (stride S = 1.8 mm, coxa height 0.55 mm, no swing
/// gate). The controller's defaults are fitted by primitive_design.h instead.
LegPrimitive specTableLegPrimitive(LegType type);

/// Normalised motor-neuron signals feeding the primitives.
struct MotorSignals {
    double c1 = 0;  ///< yC1 ~ cos(theta)
    double c2 = 0;  ///< yC2 ~ sin(theta)
    double d1 = 0;  ///< yD1 ~ cos(2 theta); 0 for legs without a double-frequency cell
};

/// Leg-plane angles (the kinematic model of docs/MODEL.md §4), degrees.
struct LegAngles {
    double psi = 0;     ///< coxa yaw
    double alphaF = 0;  ///< femur elevation
    double kappa = 0;   ///< knee flexion
};

/// The swing gate: 0 in stance, rising to 1 at mid-swing.
double swingLift(const LegPrimitive& prim, const MotorSignals& s);

/// Joint commands in degrees: coxa = psi, femur = alpha_f - alpha_c (coxa link elevation,
/// -60 deg), tibia = -kappa. Sides share one convention; a robot mirrors them itself.
struct JointCommand {
    double coxa = 0;
    double femur = 0;
    double tibia = 0;
};

constexpr double kCoxaLinkElevationDeg = -60.0;

/// strideFactor multiplies the coxa's c1 term: +1 normally, -1 reverses the stride (the
/// avoidance reflex's turn, learning.turn_inner_gain), in between a shorter stride. With
/// wholeLeg it multiplies the femur's and knee's c1 terms too: their c1 terms are what keeps
/// the foot on its straight stance line as the coxa swings, so with them a reversed stride
/// (cos(pi - th) = -cos(th)) retraces the same line backwards exactly and a shorter one stays
/// close to it; without them (the coxa alone: the reversed-coxa turn) a reversed front
/// or hind foot sweeps sideways by 0.7-1.2 mm in stance, against 0.06-0.15 mm walking.
LegAngles evaluatePrimitive(const LegPrimitive& prim, const MotorSignals& s, double strideFactor = 1.0,
                            bool wholeLeg = false);

/// How a stride factor reaches a leg (CpgController::setStrideFactor).
struct StrideChange {
    bool wholeLeg = false;  ///< the femur and knee follow the coxa (evaluatePrimitive); false: the coxa alone
    bool inSwing = false;   ///< the factor moves only while the leg swings; false: at once, stance legs too
};
JointCommand toJointCommand(const LegAngles& a);
/// Commanded stance: the swing gate is closed (yC2 > -g; yC2 > 0 for g = 0, docs/MODEL.md §4).
inline bool commandedStance(const LegPrimitive& prim, const MotorSignals& s) {
    return s.c2 > -prim.swingGate;
}

}  // namespace hexafly
