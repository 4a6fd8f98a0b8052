// Leg naming: the six legs, their types and sides, in the order used everywhere
// (summaries, CSV columns, snapshots): L1, R1, L2, R2, L3, R3 (front to back).
#pragma once

#include <array>
#include <optional>
#include <string>

namespace hexafly {

constexpr int kLegCount = 6;

enum class LegId : int { L1 = 0, R1, L2, R2, L3, R3 };
enum class LegType : int { Front = 0, Middle, Hind };

inline constexpr std::array<LegId, kLegCount> kAllLegs{LegId::L1, LegId::R1, LegId::L2,
                                                       LegId::R2, LegId::L3, LegId::R3};

inline int legIndex(LegId leg) {
    return static_cast<int>(leg);
}
inline LegType legType(LegId leg) {
    return static_cast<LegType>(legIndex(leg) / 2);
}
inline bool isLeftLeg(LegId leg) {
    return legIndex(leg) % 2 == 0;
}
const char* legName(LegId leg);
const char* legTypeName(LegType type);
std::optional<LegId> parseLegName(const std::string& name);

}  // namespace hexafly
