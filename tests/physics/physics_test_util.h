// Helpers shared by the physics tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "experiments/walking_experiments.h"

namespace hexafly::testing {

inline std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Writes the default robot file with one textual replacement into a temp file; returns its path.
inline std::string robotVariant(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = readFile(defaultRobotFile());
    const auto pos = text.find(from);
    if (pos == std::string::npos)
        throw std::runtime_error("robotVariant: '" + from + "' not in the robot file");
    text.replace(pos, from.size(), to);
    const auto path =
        std::filesystem::temp_directory_path() / ("hexafly-robot-" + name + "-" + std::to_string(::getpid()) + ".urdf");
    std::ofstream(path) << text;
    return path.string();
}

}  // namespace hexafly::testing
