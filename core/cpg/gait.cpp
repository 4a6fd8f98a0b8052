#include "core/cpg/gait.h"

#include <cmath>

#include "core/cnn/rotation.h"

namespace hexafly {

PhasePair gaitPhases(Gait gait) {
    switch (gait) {
    case Gait::G1: return {270.0, 180.0};
    case Gait::G2: return {240.0, 120.0};
    case Gait::G3: return {180.0, 0.0};
    }
    return {};
}

const char* gaitName(Gait gait) {
    switch (gait) {
    case Gait::G1: return "G1";
    case Gait::G2: return "G2";
    case Gait::G3: return "G3";
    }
    return "?";
}

std::optional<Gait> parseGait(const std::string& name) {
    for (Gait g : {Gait::G1, Gait::G2, Gait::G3})
        if (name == gaitName(g))
            return g;
    return std::nullopt;
}

double phaseDiffDeg(double to, double from) {
    return std::remainder(to - from, 360.0);
}

double phaseDistanceDeg(const PhasePair& a, const PhasePair& b) {
    return std::hypot(phaseDiffDeg(a.phi2, b.phi2), phaseDiffDeg(a.phi3, b.phi3));
}

PhasePair applyIncrement(const PhasePair& p, const PhaseIncrement& inc) {
    return {wrapDeg360(p.phi2 + inc.dphi2), wrapDeg360(p.phi3 + inc.dphi3)};
}

std::array<double, kLegCount> legLags(const PhasePair& p) {
    return {0.0, 180.0, wrapDeg360(p.phi2), wrapDeg360(p.phi2 - 180.0), wrapDeg360(p.phi3), wrapDeg360(p.phi3 + 180.0)};
}

}  // namespace hexafly
