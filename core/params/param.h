// Named parameters (in the spirit of lpzrobots' Configurable): a parameter has a dotted name
// (the scenario file's path, e.g. "controller.step_period_s"), an optional short command-line
// name, a unit, a range, a one-line description, and the experiments it applies to. Values
// cross every boundary as JSON (the scenario's own representation): text from the command
// line is parsed into JSON, checked against the range, and handed to the parameter's setter.
// The command-line parser, --help, scenario validation, the workbench's ranges and the
// `settings` block of every summary.json all read this one description.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hexafly {

/// A value that does not fit its parameter. field: the parameter (or option) it was given for.
struct ParamError : std::invalid_argument {
    ParamError(std::string f, const std::string& what) : std::invalid_argument(what), field(std::move(f)) {}
    std::string field;
};

enum class ParamType {
    Real,     ///< a number in [lo, hi] (ends open when loOpen/hiOpen)
    Integer,  ///< an integer in [lo, hi]
    Bool,     ///< true/false (text: true|false|on|off|1|0)
    Choice,   ///< one of `choices`
    Text,     ///< a non-empty string (file names)
    Reals,    ///< a list of numbers, each in [lo, hi]; `count` fixes its length (0: 1..maxCount)
    Json,     ///< a structured value checked by `check` (e.g. obstacle lists, the phase box)
};

struct ParamInfo {
    std::string name;  ///< dotted name, as in scenario files
    std::string cli;   ///< short command-line name (--cli VALUE); empty: only --set
    std::string unit;  ///< "s", "BL/s", "deg", "" for none
    ParamType type = ParamType::Real;
    double lo = 0, hi = 0;
    bool loOpen = false, hiOpen = false;
    std::vector<std::string> choices;
    std::size_t count = 0;  ///< Reals: exact length (0: any from 1 to maxCount)
    std::size_t maxCount = 100;
    bool nullable = false;  ///< null is a value (meaning given in nullMeaning)
    bool isFile = false;    ///< Text: a file name (scenario files resolve it beside themselves)
    std::string cliOff;     ///< Bool: a flag that sets false (e.g. "no-avoidance"); cli sets true
    std::string nullMeaning;
    std::string description;  ///< one line
    /// Json: parses command-line text (default: the text as JSON) and checks a JSON value.
    std::function<nlohmann::json(const std::string&)> parseText;
    std::function<void(const nlohmann::json&)> check;  ///< throws std::invalid_argument

    /// "[0.3, 10] s", "(0, 5] BL/s", "G1|G2|G3", ...
    std::string rangeText() const;
};

/// Checks a JSON value against a parameter; throws ParamError naming the parameter and its range.
void checkParamValue(const ParamInfo& p, const nlohmann::json& v);
/// Parses command-line text into a checked JSON value (lists: comma-separated).
nlohmann::json parseParamText(const ParamInfo& p, const std::string& text);
/// A value as a user writes it: 1.5, G1, 0.71,0.57,0.71, true, null.
std::string formatParamValue(const nlohmann::json& v);
/// JSON text of a value for messages and files; invalid UTF-8 in its strings (which the
/// JSON writer would refuse with an exception) becomes U+FFFD.
std::string jsonText(const nlohmann::json& v, int indent = -1);
/// Shortest text that reads back as exactly the same double (std::to_chars).
std::string formatExact(double v);

/// A parameter bound to the fields of a specification type Spec: how to read it from a spec
/// and write a checked value into one. `appliesTo` is a bit mask of the spec's kinds.
template <class Spec> struct BoundParam {
    ParamInfo info;
    std::uint32_t appliesTo = ~0u;
    std::function<nlohmann::json(const Spec&)> get;
    std::function<void(Spec&, const nlohmann::json&)> set;
};

}  // namespace hexafly
