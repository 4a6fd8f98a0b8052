// The Motor Map some tests' trajectories were found with (a gait that falls at the walls): a
// tiled map with fixed input weights, signed steps, the strict gate, a dead band and a
// two-window error (hexafly's default when they were written). Pinned, so that a change of the
// default does not take their falls away.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace hexafly::testing {

/// That map's registry values, with `more` laid over them.
inline std::map<std::string, nlohmann::json> fallingGaitMap(std::map<std::string, nlohmann::json> more = {}) {
    std::map<std::string, nlohmann::json> v{{"learning.map_input", "error,phases"}, {"learning.input_update", "never"},
                                            {"learning.steps", "signed_error"},     {"learning.gate", "strict"},
                                            {"learning.tolerance_bl_s", 0.025},     {"learning.confirm_windows", 2}};
    for (auto& [k, x] : more)
        v[k] = x;
    return v;
}

}  // namespace hexafly::testing
