#include "physics/arena_obstacles.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/params/param.h"

namespace hexafly {

using nlohmann::json;

json obstaclesJson(const std::vector<Obstacle>& obs) {
    json a = json::array();
    for (const Obstacle& o : obs)
        a.push_back(
            {{"x_mm", o.x}, {"y_mm", o.y}, {"size_x_mm", o.sizeX}, {"size_y_mm", o.sizeY}, {"height_mm", o.height}});
    return a;
}

std::vector<Obstacle> obstaclesOf(const json& v) {
    if (!v.is_array())
        throw std::invalid_argument("must be a list of {x_mm, y_mm, size_x_mm, size_y_mm, height_mm}");
    std::vector<Obstacle> out;
    for (std::size_t k = 0; k < v.size(); ++k) {
        const json& o = v[k];
        const std::string at = "[" + std::to_string(k) + "]";
        if (!o.is_object())
            throw std::invalid_argument(at + " must be an object");
        for (auto it = o.begin(); it != o.end(); ++it)
            if (it.key() != "x_mm" && it.key() != "y_mm" && it.key() != "size_x_mm" && it.key() != "size_y_mm" &&
                it.key() != "height_mm")
                throw std::invalid_argument(at + "." + it.key() + ": unknown field");
        auto num = [&](const char* key, double lo, double hi, std::optional<double> dflt) {
            if (!o.contains(key)) {
                if (dflt)
                    return *dflt;
                throw std::invalid_argument(at + "." + key + " is missing");
            }
            const json& x = o[key];
            if (!x.is_number() || !std::isfinite(x.get<double>()) || x.get<double>() < lo || x.get<double>() > hi)
                throw std::invalid_argument(at + "." + key + " must be in [" + formatExact(lo) + ", " +
                                            formatExact(hi) + "] mm, got " + jsonText(x));
            return x.get<double>();
        };
        Obstacle ob;
        ob.x = num("x_mm", -1e4, 1e4, std::nullopt);
        ob.y = num("y_mm", -1e4, 1e4, std::nullopt);
        ob.sizeX = num("size_x_mm", 0.01, 1e4, std::nullopt);
        ob.sizeY = num("size_y_mm", 0.01, 1e4, std::nullopt);
        ob.height = num("height_mm", 0.01, 100, 3.0);
        out.push_back(ob);
    }
    return out;
}

}  // namespace hexafly
