#include "core/cpg/primitives.h"

#include <algorithm>

namespace hexafly {

LegPrimitive specTableLegPrimitive(LegType type) {
    LegPrimitive p;
    switch (type) {
    case LegType::Front:  // omega + 2 omega; stance line 0.9 mm
        p.coxaYaw = {10.0, 43.32, 0, 0, 0};
        p.femurElevation = {73.17, -11.10, 0, -11.47, 20.0};
        p.kneeFlexion = {144.86, -15.16, 0, -15.22, 0};
        break;
    case LegType::Middle:  // 2 omega; stance line 1.3 mm
        p.coxaYaw = {0.0, 34.70, 0, 0, 0};
        p.femurElevation = {51.52, 0, 0, -6.80, 20.0};
        p.kneeFlexion = {119.22, 0, 0, -10.66, 0};
        break;
    case LegType::Hind:  // omega only (phase-shifted by the yC2 terms); stance line 1.4 mm
        p.coxaYaw = {-15.0, 30.33, 0, 0, 0};
        p.femurElevation = {41.34, 12.45, 15.96, 0, 20.0};
        p.kneeFlexion = {100.98, 19.31, 25.05, 0, 0};
        break;
    }
    return p;
}

namespace {
double evalTerm(const PrimitiveTerm& t, const MotorSignals& s, double c1Factor, double lift) {
    return t.offset + c1Factor * t.c1 * s.c1 + t.c2 * s.c2 + t.d1 * s.d1 + t.lift * lift;
}
}  // namespace

double swingLift(const LegPrimitive& prim, const MotorSignals& s) {
    const double g = prim.swingGate;
    return std::max(0.0, -s.c2 - g) / (1.0 - g);
}

LegAngles evaluatePrimitive(const LegPrimitive& prim, const MotorSignals& s, double strideFactor, bool wholeLeg) {
    const double lift = swingLift(prim, s);
    const double legFactor = wholeLeg ? strideFactor : 1.0;
    return {evalTerm(prim.coxaYaw, s, strideFactor, lift), evalTerm(prim.femurElevation, s, legFactor, lift),
            evalTerm(prim.kneeFlexion, s, legFactor, lift)};
}

JointCommand toJointCommand(const LegAngles& a) {
    return {a.psi, a.alphaF - kCoxaLinkElevationDeg, -a.kappa};
}

}  // namespace hexafly
