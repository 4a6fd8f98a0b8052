#include "core/learning/phase_box.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hexafly {

namespace {
double wrap360(double a) {
    double r = std::fmod(a, 360.0);
    if (r < 0)
        r += 360.0;
    return r >= 360.0 ? 0.0 : r;
}

void checkRange(const PhaseRange& r, const char* name) {
    if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || r.lo < 0 || r.lo >= 360 || r.hi <= r.lo || r.hi >= r.lo + 360) {
        std::ostringstream m;
        m << "phase box: " << name << " range [" << r.lo << ", " << r.hi
          << "] must have 0 <= lo < 360 and lo < hi < lo + 360";
        throw std::invalid_argument(m.str());
    }
}
}  // namespace

bool PhaseRange::contains(double phi) const {
    return wrap360(phi - lo) <= hi - lo + 1e-9;
}

double PhaseRange::confine(double phi) const {
    const double d = wrap360(phi - lo);  // how far past lo, going up
    const double width = hi - lo;
    if (d <= width)
        return wrap360(phi);
    return (d - width <= 360.0 - d) ? wrap360(hi) : wrap360(lo);  // the nearer edge
}

double PhaseRange::reflect(double phi) const {
    const double d = wrap360(phi - lo);
    const double width = hi - lo;
    if (d <= width)
        return wrap360(phi);
    const double pastHi = d - width, pastLo = 360.0 - d;
    if (pastHi <= pastLo)
        return wrap360(hi - std::min(pastHi, width));
    return wrap360(lo + std::min(pastLo, width));
}

PhasePair PhaseBox::reflect(const PhasePair& p) const {
    if (!enabled)
        return p;
    return {phi2.reflect(p.phi2), phi3.reflect(p.phi3)};
}

PhasePair PhaseBox::confine(const PhasePair& p) const {
    if (!enabled)
        return p;
    return {phi2.confine(p.phi2), phi3.confine(p.phi3)};
}

bool PhaseBox::contains(const PhasePair& p) const {
    return !enabled || (phi2.contains(p.phi2) && phi3.contains(p.phi3));
}

void validatePhaseBox(const PhaseBox& box) {
    if (!box.enabled)
        return;
    checkRange(box.phi2, "phi2");
    checkRange(box.phi3, "phi3");
}

}  // namespace hexafly
