// Scenario files: an experiment described in JSON (robot, arena and obstacles, controller,
// start gait or phases, reference-speed profile, learning schedule, duration, seed), run by
// `hexafly --headless FILE.json`, by studies and opened by the workbench. Every field but the
// header (format, version, name, description, experiment) is a registered parameter, nested
// by its dotted name: {"controller": {"step_period_s": 1.5}}. Format: docs/FORMATS.md.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "lab/registry/experiment_spec.h"

namespace hexafly {

/// A bad scenario file: the message names the file and the field.
struct ScenarioError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Scenario {
    std::string file;
    std::string name;
    std::string description;
    ExperimentKind kind = ExperimentKind::Walk;
    /// The file's parameters by dotted name (files resolved), checked against the registry.
    std::map<std::string, nlohmann::json> values;
    /// The experiment's defaults with the file's values applied.
    ExperimentSpec spec;
};

/// Reads and checks a scenario. Relative paths (robot, map) are resolved against the
/// scenario's folder, then against the resources folder.
Scenario loadScenario(const std::string& file);
/// The same from the file's text; `file` names it in the messages and anchors relative paths.
Scenario parseScenario(const std::string& text, const std::string& file);

/// A scenario file's text (format hexafly-scenario, version 1) for an experiment and its
/// values by dotted name, nested as loadScenario reads them; name and description when given.
/// Throws ParamError for a value the registry refuses (nothing is written by it).
std::string scenarioText(ExperimentKind kind, const std::map<std::string, nlohmann::json>& values,
                         const std::string& name = "", const std::string& description = "");

/// values with `top` laid over them (a gait given on top drops phases given below it).
std::map<std::string, nlohmann::json> overlayParams(std::map<std::string, nlohmann::json> base,
                                                    const std::map<std::string, nlohmann::json>& top);

}  // namespace hexafly
