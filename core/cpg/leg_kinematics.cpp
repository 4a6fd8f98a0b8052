#include "core/cpg/leg_kinematics.h"

#include <cmath>

#include "core/cnn/rotation.h"

namespace hexafly {

LegGeometry defaultLegGeometry(LegType type) {
    LegGeometry g;
    switch (type) {
    case LegType::Front:
        g.baseX = -0.161, g.baseY = 0.172;
        g.coxaLength = 0.365, g.femurLength = 0.705, g.tibiaLength = 0.518, g.tarsusLength = 0.68;
        break;
    case LegType::Middle:
        g.baseX = -0.557, g.baseY = 0.125;
        g.coxaLength = 0.181, g.femurLength = 0.784, g.tibiaLength = 0.667, g.tarsusLength = 0.72;
        break;
    case LegType::Hind:
        g.baseX = -0.784, g.baseY = 0.087;
        g.coxaLength = 0.199, g.femurLength = 0.836, g.tibiaLength = 0.684, g.tarsusLength = 0.80;
        break;
    }
    return g;
}

Eigen::Vector3d footPosition(const LegGeometry& g, const LegAngles& a, bool leftSide) {
    const double ac = degToRad(kCoxaLinkElevationDeg);
    const double af = degToRad(a.alphaF);
    const double at = af - degToRad(a.kappa);
    const double as = at + degToRad(g.tarsusBendDeg);
    const double reach = g.coxaLength * std::cos(ac) + g.femurLength * std::cos(af) + g.tibiaLength * std::cos(at) +
                         g.tarsusLength * std::cos(as);
    const double height = g.baseHeight + g.coxaLength * std::sin(ac) + g.femurLength * std::sin(af) +
                          g.tibiaLength * std::sin(at) + g.tarsusLength * std::sin(as);
    const double psi = degToRad(a.psi);
    const double side = leftSide ? 1.0 : -1.0;
    return {g.baseX + reach * std::sin(psi), side * (g.baseY + reach * std::cos(psi)), height};
}

}  // namespace hexafly
