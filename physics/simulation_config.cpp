// Validation of a SimulationConfig (split from simulation.cpp): every field a scenario or
// the command line can set, checked before anything is built.
#include "physics/simulation_config.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hexafly {

namespace {
template <typename T> std::string str(T v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

void require(bool ok, const std::string& field, const std::string& rule, double got) {
    if (!ok)
        throw std::invalid_argument(field + " must be " + rule + ", got " + str(got));
}
}  // namespace

void validateSimulationConfig(const SimulationConfig& c) {
    if (c.robotFile.empty())
        throw std::invalid_argument("robot file is not set");
    const WorldConfig& w = c.world;
    require(std::isfinite(w.dt) && w.dt > 0 && w.dt <= 0.02, "world.dt", "in (0, 0.02] s", w.dt);
    require(std::isfinite(w.gravity) && w.gravity >= 0, "world.gravity", "a finite value >= 0 mm/s^2", w.gravity);
    require(w.quickIterations >= 1 && w.quickIterations <= 1000, "world.quick_iterations", "in [1, 1000]",
            w.quickIterations);
    require(std::isfinite(w.erp) && w.erp > 0 && w.erp <= 1, "world.erp", "in (0, 1]", w.erp);
    require(std::isfinite(w.cfm) && w.cfm >= 0 && w.cfm < 1, "world.cfm", "in [0, 1)", w.cfm);
    require(std::isfinite(w.contact.stiffness) && w.contact.stiffness > 0, "contact.stiffness", "> 0 mg/s^2",
            w.contact.stiffness);
    require(std::isfinite(w.contact.damping) && w.contact.damping >= 0, "contact.damping", ">= 0 mg/s",
            w.contact.damping);
    require(std::isfinite(w.contact.friction) && w.contact.friction >= 0, "contact.friction", ">= 0",
            w.contact.friction);
    require(w.contact.maxContactsPerPair >= 1 && w.contact.maxContactsPerPair <= 16, "contact.max_contacts",
            "in [1, 16]", w.contact.maxContactsPerPair);
    require(std::isfinite(w.adhesion.force) && w.adhesion.force >= 0, "adhesion.force", ">= 0 nN", w.adhesion.force);
    require(std::isfinite(w.servo.gain) && w.servo.gain > 0, "servo.gain", "> 0 1/s", w.servo.gain);
    require(w.maxLinearSpeed > 0 && w.maxAngularSpeed > 0, "world.max_speed", "> 0",
            std::min(w.maxLinearSpeed, w.maxAngularSpeed));
    const ArenaConfig& a = c.arena;
    require(std::isfinite(a.size) && a.size >= 5 && a.size <= 1e4, "arena.size", "in [5, 10000] mm", a.size);
    require(a.wallHeight > 0 && a.wallThickness > 0, "arena.wall", "> 0 mm", std::min(a.wallHeight, a.wallThickness));
    for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
        const Obstacle& o = a.obstacles[i];
        const std::string f = "arena.obstacles[" + str(i) + "]";
        require(o.sizeX > 0 && o.sizeY > 0 && o.height > 0, f + ".size", "> 0 mm",
                std::min({o.sizeX, o.sizeY, o.height}));
        require(std::fabs(o.x) < a.size / 2 && std::fabs(o.y) < a.size / 2, f + " position", "inside the arena",
                std::max(std::fabs(o.x), std::fabs(o.y)));
    }
    require(c.sensors.rayLength > 0, "sensors.ray_length", "> 0 mm", c.sensors.rayLength);
    require(std::isfinite(c.dropHeight) && c.dropHeight >= 0 && c.dropHeight <= 100, "drop_height", "in [0, 100] mm",
            c.dropHeight);
    require(std::isfinite(c.cpgWarmupS) && c.cpgWarmupS >= 0, "cpg_warmup", ">= 0 s", c.cpgWarmupS);
    require(std::fabs(c.startX) < a.size / 2 && std::fabs(c.startY) < a.size / 2, "start position", "inside the arena",
            std::max(std::fabs(c.startX), std::fabs(c.startY)));
}

}  // namespace hexafly
