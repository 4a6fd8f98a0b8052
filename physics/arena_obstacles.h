// The arena's obstacles as JSON: the registry's arena.obstacles, scenario files and the
// recordings' headers hold them in this one form.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "physics/world_config.h"

namespace hexafly {

/// The arena's obstacles as arena.obstacles holds them ({x_mm, y_mm, size_x_mm, size_y_mm,
/// height_mm} each), and back (std::invalid_argument naming the entry and field).
nlohmann::json obstaclesJson(const std::vector<Obstacle>& obs);
std::vector<Obstacle> obstaclesOf(const nlohmann::json& v);

}  // namespace hexafly
