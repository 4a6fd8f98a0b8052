// Internal to the command line (cli.cpp): the parsers of the options that define a study:
// --vary, --ladder, and the counts of --seeds and --shard.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cli.h"

namespace hexafly::cli {

/// An integer in [lo, hi] for `option`. Throws UsageError naming it.
std::uint64_t parseCount(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi);
/// --vary NAME=V1,V2,... (list values separated by ';'). Throws UsageError.
Vary parseVary(const std::string& text);
/// One --ladder argument: NAME=V, or the built-in ladder's name (its every change, in order).
/// Throws UsageError.
std::vector<LadderChange> parseLadderChange(const std::string& text);

}  // namespace hexafly::cli
