// Helpers shared by the physics tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "lab/runners/walking_experiments.h"

namespace hexafly::testing {

/// The robot before its pads slipped (the default until 2026-12-17: feet stick below the
/// friction limit, stride 1.5 mm), as registry settings for applyParams, with `more` added:
/// the README's findings about the sticking robot are tested on it.
inline std::map<std::string, nlohmann::json> stickingRobot(std::map<std::string, nlohmann::json> more = {}) {
    more.emplace("physics.friction_slip", 0.0);
    more.emplace("controller.stride_mm", 1.5);
    return more;
}

/// A 9 mm arena with the robot near its centre facing a corner: the head rays see a wall
/// whichever way it turns, so every reflex turn is blocked (with seed 3 the robot is wedged).
inline SimulationConfig wedgingArena(SimulationConfig sc) {
    sc.arena.size = 9.0;
    sc.startX = 0.4;
    sc.startY = 0.3;
    sc.startYawDeg = 45.0;
    return sc;
}

inline std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline nlohmann::json readJsonFile(const std::filesystem::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

/// A file the test owns: removed when it goes out of scope (so a suite run leaves no files in
/// the temp directory). Converts to its path. (A folder the test owns: ScratchDir, tests/scratch_dir.h.)
class TempFile {
public:
    explicit TempFile(std::filesystem::path p) : m_path(std::move(p).string()) {}
    TempFile(TempFile&& o) noexcept : m_path(std::move(o.m_path)) { o.m_path.clear(); }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    TempFile& operator=(TempFile&&) = delete;
    ~TempFile() {
        std::error_code ec;
        if (!m_path.empty())
            std::filesystem::remove(m_path, ec);
    }
    const std::string& path() const { return m_path; }
    operator const std::string&() const { return m_path; }

private:
    std::string m_path;
};

/// Writes the default robot file with one textual replacement into a temp file, removed when
/// the returned TempFile is destroyed (for a temporary: at the end of the full expression).
inline TempFile robotVariant(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = readFile(defaultRobotFile());
    const auto pos = text.find(from);
    if (pos == std::string::npos)
        throw std::runtime_error("robotVariant: '" + from + "' not in the robot file");
    text.replace(pos, from.size(), to);
    TempFile file(std::filesystem::temp_directory_path() /
                  ("hexafly-robot-" + name + "-" + std::to_string(::getpid()) + ".urdf"));
    std::ofstream(file.path()) << text;
    return file;
}

}  // namespace hexafly::testing
