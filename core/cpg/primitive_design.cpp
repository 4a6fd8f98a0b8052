#include "core/cpg/primitive_design.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "core/cnn/rotation.h"

namespace hexafly {

std::optional<LegAngles> legPlaneInverseKinematics(const LegGeometry& g, double reach, double psiDeg) {
    const double ac = degToRad(kCoxaLinkElevationDeg);
    // Femur joint (coxa tip) in the leg plane: (r, z) with z up from the ground.
    const double fr = g.coxaLength * std::cos(ac), fz = g.baseHeight + g.coxaLength * std::sin(ac);
    const double vr = reach - fr, vz = -fz;
    const double dist = std::hypot(vr, vz);
    // Tibia and tarsus form one rigid link: length l2, its tip direction beta above the tibia.
    const double bend = degToRad(g.tarsusBendDeg);
    const double tx = g.tibiaLength + g.tarsusLength * std::cos(bend), tz = g.tarsusLength * std::sin(bend);
    const double l1 = g.femurLength, l2 = std::hypot(tx, tz), beta = std::atan2(tz, tx);
    if (dist >= l1 + l2 || dist <= std::fabs(l1 - l2))
        return std::nullopt;
    const double atFemur = std::acos(std::clamp((l1 * l1 + dist * dist - l2 * l2) / (2 * l1 * dist), -1.0, 1.0));
    const double af = std::atan2(vz, vr) + atFemur;  // knee up
    const double kr = vr - l1 * std::cos(af), kz = vz - l1 * std::sin(af);
    const double at = std::atan2(kz, kr) - beta;
    return LegAngles{psiDeg, radToDeg(af), radToDeg(af - at)};
}

LegPrimitive designLegPrimitive(LegType type, const PrimitiveDesign& d, PrimitiveFitReport* report) {
    const LegDesign& ld = d.legs[int(type)];
    const LegGeometry& g = d.geometry[int(type)];
    const std::string name = legTypeName(type);
    if (!(d.stride > 0) || !(ld.stanceLine > 0))
        throw std::invalid_argument("primitive design: stride and stance line must be > 0 mm");
    if (!(ld.swingGate >= 0 && ld.swingGate < 1))
        throw std::invalid_argument("primitive design: swing gate must be in [0, 1)");
    // Coxa amplitude A: d (tan(psi0 + A) - tan(psi0 - A)) = stride, by bisection.
    const double psi0 = degToRad(ld.coxaOffsetDeg);
    auto strideOf = [&](double a) { return ld.stanceLine * (std::tan(psi0 + a) - std::tan(psi0 - a)); };
    double lo = 0, hi = degToRad(85.0) - std::fabs(psi0);
    if (hi <= 0 || strideOf(hi) < d.stride)
        throw std::invalid_argument("primitive design: stride " + std::to_string(d.stride) +
                                    " mm is out of reach for the " + name + " leg");
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (strideOf(mid) < d.stride ? lo : hi) = mid;
    }
    const double amp = 0.5 * (lo + hi);

    // Sample the stance, solve the IK, fit the femur and knee terms.
    const int n = 181;
    const bool hind = type == LegType::Hind;
    Eigen::MatrixXd basis(n, 3);
    Eigen::VectorXd af(n), kappa(n);
    for (int i = 0; i < n; ++i) {
        const double th = kPi * i / (n - 1);
        const double psi = psi0 + amp * std::cos(th);
        const auto ik = legPlaneInverseKinematics(g, ld.stanceLine / std::cos(psi), radToDeg(psi));
        if (!ik)
            throw std::invalid_argument("primitive design: the " + name +
                                        " leg cannot reach its stance line at psi = " + std::to_string(radToDeg(psi)) +
                                        " deg");
        basis(i, 0) = 1.0;
        basis(i, 1) = std::cos(th);
        basis(i, 2) = hind ? std::sin(th) : std::cos(2 * th);
        af(i) = ik->alphaF;
        kappa(i) = ik->kappa;
    }
    const Eigen::Vector3d cf = basis.colPivHouseholderQr().solve(af);
    const Eigen::Vector3d ck = basis.colPivHouseholderQr().solve(kappa);

    LegPrimitive p;
    p.coxaYaw = {ld.coxaOffsetDeg, radToDeg(amp), 0, 0, 0};
    p.femurElevation = {cf(0), cf(1), hind ? cf(2) : 0.0, hind ? 0.0 : cf(2), d.liftDeg};
    p.kneeFlexion = {ck(0), ck(1), hind ? ck(2) : 0.0, hind ? 0.0 : ck(2), 0.0};
    p.swingGate = ld.swingGate;
    if (report) {
        report->maxHeightErrorMm = 0;
        double xmin = 1e9, xmax = -1e9;
        for (int i = 0; i < n; ++i) {
            const double th = kPi * i / (n - 1);
            const MotorSignals s{std::cos(th), std::sin(th), hind ? 0.0 : std::cos(2 * th)};
            const Eigen::Vector3d foot = footPosition(g, evaluatePrimitive(p, s), true);
            report->maxHeightErrorMm = std::max(report->maxHeightErrorMm, std::fabs(foot.z()));
            xmin = std::min(xmin, foot.x());
            xmax = std::max(xmax, foot.x());
        }
        report->strideMm = xmax - xmin;
    }
    return p;
}

PrimitiveDesign specPrimitiveDesign() {
    PrimitiveDesign d;
    d.stride = 1.8;
    d.legs = {{{0.9, 10.0, 0.0}, {1.3, 0.0, 0.0}, {1.4, -15.0, 0.0}}};
    return d;
}

std::array<LegPrimitive, 3> designLegPrimitives(const PrimitiveDesign& d) {
    return {designLegPrimitive(LegType::Front, d), designLegPrimitive(LegType::Middle, d),
            designLegPrimitive(LegType::Hind, d)};
}

}  // namespace hexafly
