#include "core/cpg/legs.h"

namespace hexafly {

const char* legName(LegId leg) {
    static const char* names[kLegCount] = {"L1", "R1", "L2", "R2", "L3", "R3"};
    return names[legIndex(leg)];
}

const char* legTypeName(LegType type) {
    switch (type) {
    case LegType::Front: return "front";
    case LegType::Middle: return "middle";
    case LegType::Hind: return "hind";
    }
    return "?";
}

std::optional<LegId> parseLegName(const std::string& name) {
    for (LegId leg : kAllLegs)
        if (name == legName(leg))
            return leg;
    return std::nullopt;
}

}  // namespace hexafly
