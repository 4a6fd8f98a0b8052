#include "experiments/scenario.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

namespace hexafly {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

class Reader {
public:
    explicit Reader(std::string file) : m_file(std::move(file)) {}
    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw ScenarioError(m_file + ": " + (field.empty() ? "" : "'" + field + "': ") + what);
    }
    void onlyKeys(const json& j, const std::string& path, const std::set<std::string>& keys) const {
        if (!j.is_object())
            fail(path, "must be an object");
        for (auto it = j.begin(); it != j.end(); ++it)
            if (!keys.count(it.key()))
                fail(path.empty() ? it.key() : path + "." + it.key(), "unknown field");
    }
    double number(const json& j, const std::string& key, const std::string& path, double lo, double hi) const {
        const std::string f = path.empty() ? key : path + "." + key;
        if (!j.at(key).is_number())
            fail(f, "must be a number");
        const double v = j.at(key).get<double>();
        if (!std::isfinite(v) || v < lo || v > hi)
            fail(f, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + j.at(key).dump());
        return v;
    }
    std::string text(const json& j, const std::string& key, const std::string& path) const {
        if (!j.at(key).is_string())
            fail(path.empty() ? key : path + "." + key, "must be a string");
        return j.at(key).get<std::string>();
    }
    bool flag(const json& j, const std::string& key, const std::string& path) const {
        if (!j.at(key).is_boolean())
            fail(path.empty() ? key : path + "." + key, "must be true or false");
        return j.at(key).get<bool>();
    }
    std::string resolve(const std::string& rel, const std::string& field) const {
        if (rel.empty())
            fail(field, "is empty");
        const fs::path p(rel);
        if (p.is_absolute())
            return p.string();
        const fs::path beside = fs::path(m_file).parent_path() / p;
        if (fs::exists(beside))
            return beside.string();
        const fs::path res = fs::path(defaultRobotFile()).parent_path().parent_path() / p;
        if (fs::exists(res))
            return res.string();
        fail(field, "file '" + rel + "' not found beside the scenario nor in the resources folder");
    }
    const std::string& file() const { return m_file; }

private:
    std::string m_file;
};

}  // namespace

Scenario loadScenario(const std::string& file) {
    Reader r(file);
    std::ifstream in(file);
    if (!in)
        throw ScenarioError(file + ": cannot open the scenario file");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::parse_error& e) {
        throw ScenarioError(file + ": not valid JSON (" + std::string(e.what()) + ")");
    }
    try {
        r.onlyKeys(j, "", {"format", "version", "name", "experiment", "robot", "seed", "duration_s", "dt_s", "cycles",
                           "arena", "controller", "reference", "learning", "description"});
        if (j.value("format", "") != "hexafly-scenario")
            r.fail("format", "must be \"hexafly-scenario\"");
        if (j.value("version", 0) != 1)
            r.fail("version", "unsupported version " + j.value("version", json(nullptr)).dump() + " (this build reads 1)");
        Scenario s;
        s.file = file;
        s.name = j.contains("name") ? r.text(j, "name", "") : fs::path(file).stem().string();
        s.experiment = r.text(j, "experiment", "");
        static const std::set<std::string> known{"walk", "gaits", "learn", "track", "generalize"};
        if (!known.count(s.experiment))
            r.fail("experiment", "unknown experiment '" + s.experiment + "' (walk, gaits, learn, track, generalize)");
        const bool learning = s.experiment == "learn" || s.experiment == "track" || s.experiment == "generalize";
        s.sim = learning ? LearnExperimentConfig::learningSimulationConfig() : defaultSimulationConfig();
        if (j.contains("robot"))
            s.sim.robotFile = r.resolve(r.text(j, "robot", ""), "robot");
        if (j.contains("seed"))
            s.seed = std::uint64_t(r.number(j, "seed", "", 0, 9e15));
        if (j.contains("duration_s"))
            s.durationS = r.number(j, "duration_s", "", 1e-3, 1e6);
        if (j.contains("dt_s"))
            s.sim.world.dt = r.number(j, "dt_s", "", 1e-5, 0.02);
        if (j.contains("cycles"))
            s.cycles = int(r.number(j, "cycles", "", 1, 100000));
        if (j.contains("arena")) {
            const json& a = j["arena"];
            r.onlyKeys(a, "arena", {"size_mm", "walls", "wall_height_mm", "obstacles"});
            if (a.contains("walls"))
                s.sim.arena.walls = r.flag(a, "walls", "arena");
            if (a.contains("size_mm"))
                s.sim.arena.size = r.number(a, "size_mm", "arena", 5, 1e4);
            if (a.contains("wall_height_mm"))
                s.sim.arena.wallHeight = r.number(a, "wall_height_mm", "arena", 0.1, 100);
            if (a.contains("obstacles")) {
                if (!a["obstacles"].is_array())
                    r.fail("arena.obstacles", "must be a list");
                for (std::size_t k = 0; k < a["obstacles"].size(); ++k) {
                    const std::string path = "arena.obstacles[" + std::to_string(k) + "]";
                    const json& o = a["obstacles"][k];
                    r.onlyKeys(o, path, {"x_mm", "y_mm", "size_x_mm", "size_y_mm", "height_mm"});
                    Obstacle ob;
                    ob.x = r.number(o, "x_mm", path, -1e4, 1e4);
                    ob.y = r.number(o, "y_mm", path, -1e4, 1e4);
                    ob.sizeX = r.number(o, "size_x_mm", path, 0.01, 1e4);
                    ob.sizeY = r.number(o, "size_y_mm", path, 0.01, 1e4);
                    ob.height = o.contains("height_mm") ? r.number(o, "height_mm", path, 0.01, 100) : 3.0;
                    s.sim.arena.obstacles.push_back(ob);
                }
            }
        }
        if (j.contains("controller")) {
            const json& c = j["controller"];
            r.onlyKeys(c, "controller", {"gait", "phases_deg", "step_period_s", "k"});
            if (c.contains("gait")) {
                const std::string g = r.text(c, "gait", "controller");
                s.gait = parseGait(g);
                if (!s.gait)
                    r.fail("controller.gait", "unknown gait '" + g + "' (G1, G2, G3)");
                s.sim.controller.phases = gaitPhases(*s.gait);
            }
            if (c.contains("phases_deg")) {
                const json& p = c["phases_deg"];
                if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
                    r.fail("controller.phases_deg", "must be two numbers [phi2, phi3] in degrees");
                for (const json& v : p)
                    if (v.get<double>() < 0 || v.get<double>() >= 360)
                        r.fail("controller.phases_deg", "each angle must be in [0, 360)");
                s.sim.controller.phases = {p[0].get<double>(), p[1].get<double>()};
                s.gait.reset();
            }
            if (c.contains("step_period_s"))
                s.sim.controller.stepPeriodS = r.number(c, "step_period_s", "controller", 0.05, 1000);
            if (c.contains("k") && !c["k"].is_null())
                s.sim.controller.k = r.number(c, "k", "controller", 1e-6, 1e4);
        }
        if (j.contains("reference")) {
            const json& ref = j["reference"];
            r.onlyKeys(ref, "reference", {"speeds_bl_s", "starts_s"});
            if (!ref.contains("speeds_bl_s") || !ref["speeds_bl_s"].is_array() || ref["speeds_bl_s"].empty())
                r.fail("reference.speeds_bl_s", "must be a non-empty list of speeds in BL/s");
            s.profile.speedsBlS.clear();
            s.profile.startsS.clear();
            for (const json& v : ref["speeds_bl_s"]) {
                if (!v.is_number() || v.get<double>() <= 0 || v.get<double>() > 5)
                    r.fail("reference.speeds_bl_s", "speeds must be numbers in (0, 5] BL/s");
                s.profile.speedsBlS.push_back(v.get<double>());
            }
            if (ref.contains("starts_s")) {
                const json& st = ref["starts_s"];
                if (!st.is_array() || st.size() != ref["speeds_bl_s"].size())
                    r.fail("reference.starts_s", "needs one start time per speed");
                double prev = -1;
                for (const json& v : st) {
                    if (!v.is_number() || v.get<double>() <= prev)
                        r.fail("reference.starts_s", "start times must be increasing numbers (s), the first 0");
                    prev = v.get<double>();
                    s.profile.startsS.push_back(prev);
                }
                if (s.profile.startsS.front() != 0)
                    r.fail("reference.starts_s", "the first segment must start at 0 s");
            }
        }
        if (j.contains("learning")) {
            const json& l = j["learning"];
            r.onlyKeys(l, "learning", {"mode", "map", "strict", "avoidance", "phase_box"});
            if (l.contains("mode")) {
                const std::string m = r.text(l, "mode", "learning");
                if (m != "on" && m != "frozen")
                    r.fail("learning.mode", "must be \"on\" or \"frozen\"");
                s.frozen = m == "frozen";
            }
            if (l.contains("map"))
                s.mapFile = r.resolve(r.text(l, "map", "learning"), "learning.map");
            if (l.contains("strict"))
                s.strict = r.flag(l, "strict", "learning");
            if (l.contains("avoidance"))
                s.avoidance = r.flag(l, "avoidance", "learning");
            if (l.contains("phase_box")) {
                const json& b = l["phase_box"];
                if (b.is_boolean() && !b.get<bool>()) {
                    s.phaseBox.enabled = false;
                } else if (b.is_object()) {
                    r.onlyKeys(b, "learning.phase_box", {"phi2", "phi3"});
                    auto range = [&](const char* key) {
                        const std::string f = std::string("learning.phase_box.") + key;
                        if (!b.contains(key) || !b[key].is_array() || b[key].size() != 2 || !b[key][0].is_number() ||
                            !b[key][1].is_number())
                            r.fail(f, "must be [lo, hi] in degrees");
                        return PhaseRange{b[key][0].get<double>(), b[key][1].get<double>()};
                    };
                    s.phaseBox.enabled = true;
                    s.phaseBox.phi2 = range("phi2");
                    s.phaseBox.phi3 = range("phi3");
                    try {
                        validatePhaseBox(s.phaseBox);
                    } catch (const std::invalid_argument& e) {
                        r.fail("learning.phase_box", e.what());
                    }
                } else {
                    r.fail("learning.phase_box", "must be false or {\"phi2\": [lo, hi], \"phi3\": [lo, hi]}");
                }
            }
        }
        if (s.experiment == "track" || s.experiment == "generalize")
            s.frozen = true;
        if (s.durationS <= 0)
            s.durationS = s.experiment == "learn" ? 1500 : s.experiment == "walk" ? 60 : 450;
        // Equal-length segments when no start times were given.
        if (s.profile.startsS.empty())
            for (std::size_t k = 0; k < s.profile.speedsBlS.size(); ++k)
                s.profile.startsS.push_back(s.durationS * double(k) / double(s.profile.speedsBlS.size()));
        try {
            validateSimulationConfig(s.sim);
        } catch (const std::invalid_argument& e) {
            r.fail("", e.what());
        }
        return s;
    } catch (const json::exception& e) {
        throw ScenarioError(file + ": " + e.what());
    }
}

LearnExperimentConfig learnConfigOf(const Scenario& s) {
    LearnExperimentConfig c;
    c.experiment = s.experiment == "learn" ? "learn" : s.experiment;
    c.sim = s.sim;
    c.gait = s.gait;
    c.seed = s.seed;
    c.durationS = s.durationS;
    c.profile = s.profile;
    c.frozen = s.frozen;
    c.mapFile = s.mapFile;
    c.map.strictImprovement = s.strict;
    c.avoidance.enabled = s.avoidance;
    c.phaseBox = s.phaseBox;
    return c;
}

}  // namespace hexafly
