#include "lab/registry/scenario.h"

#include <filesystem>

#include "core/io/text_file.h"
#include "core/params/param.h"
#include "lab/registry/registry.h"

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
    std::string resolve(const std::string& rel, const std::string& field) const {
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
    // Walks an object: a key path that names a parameter is a value; a prefix of parameters
    // is a nested object; anything else is an unknown field.
    void collect(const json& j, const std::string& prefix, std::map<std::string, json>& out) const {
        for (auto it = j.begin(); it != j.end(); ++it) {
            const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
            if (const ExperimentParam* p = findExperimentParam(name); p && p->info.name == name) {
                json v = it.value();
                if (p->info.isFile && v.is_string() && !v.get<std::string>().empty())
                    v = resolve(v.get<std::string>(), name);
                out[name] = v;
            } else if (isPrefix(name) && it.value().is_object()) {
                collect(it.value(), name, out);
            } else if (name == "learning.strict") {
                fail(name, "renamed: use \"learning\": {\"gate\": \"strict\"} or \"paper\"");
            } else {
                fail(name, isPrefix(name) ? "must be an object" : "unknown field");
            }
        }
    }

private:
    static bool isPrefix(const std::string& name) {
        for (const ExperimentParam& p : experimentParams())
            if (p.info.name.rfind(name + ".", 0) == 0)
                return true;
        return false;
    }
    std::string m_file;
};

json parseJson(const std::string& text, const std::string& file) {
    try {
        return json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
        throw ScenarioError(file + ": not valid JSON (" + std::string(e.what()) + ")");
    }
}

}  // namespace

std::map<std::string, json> overlayParams(std::map<std::string, json> base, const std::map<std::string, json>& top) {
    if (top.count("controller.gait") && !top.count("controller.phases_deg"))
        base.erase("controller.phases_deg");
    for (const auto& [k, v] : top)
        base[k] = v;
    return base;
}

Scenario loadScenario(const std::string& file) {
    const std::string text = readTextFileOr<ScenarioError>(file, "scenario");
    return parseScenario(text, file);
}

Scenario parseScenario(const std::string& text, const std::string& file) {
    Reader r(file);
    json j = parseJson(text, file);
    if (!j.is_object())
        r.fail("", "must be a JSON object");
    Scenario s;
    s.file = file;
    if (j.value("format", json()) != "hexafly-scenario")
        r.fail("format", "must be \"hexafly-scenario\"");
    if (j.value("version", json()) != 1)
        r.fail("version",
               "unsupported version " + jsonText(j.value("version", json(nullptr))) + " (this build reads 1)");
    for (const char* key : {"name", "description", "experiment"})
        if (j.contains(key) && !j[key].is_string())
            r.fail(key, "must be a string");
    s.name = j.value("name", fs::path(file).stem().string());
    s.description = j.value("description", "");
    const auto kind = parseExperimentKind(j.value("experiment", ""));
    if (!kind || *kind == ExperimentKind::Landscape || *kind == ExperimentKind::Cpg)
        r.fail("experiment",
               "must be one of walk, gaits, learn, track, generalize, got " + jsonText(j.value("experiment", json())));
    s.kind = *kind;
    for (const char* key : {"format", "version", "name", "description", "experiment"})
        j.erase(key);
    r.collect(j, "", s.values);
    s.spec = ExperimentSpec::forKind(s.kind);
    try {
        applyParams(s.spec, s.values);
        validateSimulationConfig(s.spec.sim);
    } catch (const ParamError& e) {
        r.fail(e.field, e.what());
    } catch (const std::invalid_argument& e) {
        r.fail("", e.what());
    }
    return s;
}

std::string scenarioText(ExperimentKind kind, const std::map<std::string, json>& values, const std::string& name,
                         const std::string& description) {
    ExperimentSpec check = ExperimentSpec::forKind(kind);
    applyParams(check, values);  // (throws ParamError: a file that would not read back is not made)
    nlohmann::ordered_json j{{"format", "hexafly-scenario"}, {"version", 1}};
    if (!name.empty())
        j["name"] = name;
    if (!description.empty())
        j["description"] = description;
    j["experiment"] = experimentName(kind);
    for (const ExperimentParam& p : experimentParams()) {  // (the registry's order: gaits before phases)
        const auto it = values.find(p.info.name);
        if (it == values.end())
            continue;
        nlohmann::ordered_json* at = &j;
        std::string rest = p.info.name;
        for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
            at = &(*at)[rest.substr(0, dot)];
            rest = rest.substr(dot + 1);
        }
        (*at)[rest] = it->second;
    }
    return j.dump(2) + "\n";
}

}  // namespace hexafly
