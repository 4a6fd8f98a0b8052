// The command line's option parsers for what defines a study (--vary, --ladder, the counts of
// --seeds and --shard), the values they produce, and the usage error every parser throws.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/studies/study.h"

namespace hexafly::cli {

/// A usage error: bad option or value. main() prints it and exits with status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// --vary NAME=V1,V2,...: the name as given (a dotted name or a short option name) and its values.
struct Vary {
    std::string name;   ///< as the user wrote it (the study.csv column)
    std::string param;  ///< the dotted name it sets
    std::vector<nlohmann::json> values;
    std::vector<std::string> texts;  ///< the values as written
};

/// An integer in [lo, hi] for `option`. Throws UsageError naming it.
std::uint64_t parseCount(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi);
/// --vary NAME=V1,V2,... (list values separated by ';'). Throws UsageError.
Vary parseVary(const std::string& text);
/// One --ladder argument: NAME=V, or the built-in ladder's name (its every change, in order).
/// Throws UsageError.
std::vector<LadderChange> parseLadderChange(const std::string& text);

}  // namespace hexafly::cli
