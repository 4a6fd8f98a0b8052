// The experiments hexafly runs, by kind (never compared as strings): their names on the
// command line and in scenario files, and bit masks for "which experiments take a parameter".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hexafly {

enum class ExperimentKind { Cpg, Gaits, Walk, Learn, Track, Generalize, Landscape };

/// Every kind, in --help order.
const std::vector<ExperimentKind>& allExperimentKinds();
const char* experimentName(ExperimentKind k);
std::optional<ExperimentKind> parseExperimentKind(const std::string& name);
/// "cpg, gaits, walk, ..." for messages.
std::string experimentNameList();

/// learn, track, generalize: the Motor Map experiments in the walled arena.
bool isLearningKind(ExperimentKind k);
/// Everything but cpg: the ODE robot walks.
bool isRobotKind(ExperimentKind k);

constexpr std::uint32_t kindBit(ExperimentKind k) {
    return 1u << static_cast<int>(k);
}
constexpr std::uint32_t kAllKinds = (1u << 7) - 1;
constexpr std::uint32_t kLearningKinds =
    kindBit(ExperimentKind::Learn) | kindBit(ExperimentKind::Track) | kindBit(ExperimentKind::Generalize);
constexpr std::uint32_t kRobotKinds = kAllKinds & ~kindBit(ExperimentKind::Cpg);

}  // namespace hexafly
