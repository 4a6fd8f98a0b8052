// Internal to the parameter registry (lab/registry/registry*.cpp): small builders for its table.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "lab/registry/experiment_param.h"

namespace hexafly::params_detail {

using nlohmann::json;

inline ParamInfo info(std::string name, std::string cli, std::string unit, ParamType type, std::string description) {
    ParamInfo p;
    p.name = std::move(name);
    p.cli = std::move(cli);
    p.unit = std::move(unit);
    p.type = type;
    p.description = std::move(description);
    return p;
}

inline ParamInfo range(ParamInfo p, double lo, double hi, bool loOpen = false, bool hiOpen = false) {
    p.lo = lo;
    p.hi = hi;
    p.loOpen = loOpen;
    p.hiOpen = hiOpen;
    return p;
}

inline ParamInfo choices(ParamInfo p, std::vector<std::string> c) {
    p.choices = std::move(c);
    return p;
}

// A parameter stored in one field of the spec; `field` is a generic lambda returning a
// reference to it (const or not, as the spec is).
template <class T, class F> ExperimentParam plain(ParamInfo p, std::uint32_t mask, F field) {
    return {std::move(p), mask, [field](const ExperimentSpec& s) { return json(field(s)); },
            [field](ExperimentSpec& s, const json& v) { field(s) = v.get<T>(); }};
}

// A choice stored in one enum field of the spec, whose enumerators are in the order of `names`
// (the first name is the enum's value 0, and so on); `field` as for plain().
template <class E, class F>
ExperimentParam enumChoice(ParamInfo p, std::vector<std::string> names, std::uint32_t mask, F field) {
    p.choices = names;
    return {std::move(p), mask,
            [field, names](const ExperimentSpec& s) { return json(names.at(std::size_t(field(s)))); },
            [field, names](ExperimentSpec& s, const json& v) {
                const auto it = std::find(names.begin(), names.end(), v.get<std::string>());
                if (it == names.end())
                    throw std::invalid_argument("not one of the choices");  // validated before: unreachable
                field(s) = E(it - names.begin());
            }};
}

constexpr std::uint32_t kTimed = kindBit(ExperimentKind::Cpg) | kindBit(ExperimentKind::Walk) | kLearningKinds;

/// The physical model's parameters (contacts, adhesion, servos): physics.*.
void addPhysicsParams(std::vector<ExperimentParam>& r);
/// The legs' primitive design (stride, swing gates): controller.*.
void addDesignParams(std::vector<ExperimentParam>& r);
/// The Motor Map experiments' parameters: reference.*, learning.*.
void addLearningParams(std::vector<ExperimentParam>& r);

}  // namespace hexafly::params_detail
