// The Motor Map hexafly's default had before the departures that did not pay for themselves
// left it (docs/MODEL.md §2): a tiled map with fixed input weights, signed steps, the strict
// gate, a dead band and a two-window error. Tests whose robot must move as it did when they
// were written (a gait that falls at the walls, a blow-up found on that trajectory) pin it.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace hexafly::testing {

/// The former default's registry values, with `more` laid over them.
inline std::map<std::string, nlohmann::json> formerDefaultMap(std::map<std::string, nlohmann::json> more = {}) {
    std::map<std::string, nlohmann::json> v{{"learning.map_input", "error,phases"}, {"learning.input_update", "never"},
                                            {"learning.steps", "signed_error"},     {"learning.gate", "strict"},
                                            {"learning.tolerance_bl_s", 0.025},     {"learning.confirm_windows", 2}};
    for (auto& [k, x] : more)
        v[k] = x;
    return v;
}

}  // namespace hexafly::testing
