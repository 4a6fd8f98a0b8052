// The registry of an experiment's named parameters: every field of ExperimentSpec a user may
// set, with its dotted name, short command-line name, unit, range, description and the
// experiments it applies to (core/params/param.h). The command-line parser and its help,
// scenario files, studies (--vary), the workbench's controls and the `settings` block of every
// summary.json are all generated from this one table.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "lab/registry/experiment_param.h"

namespace hexafly {

/// Every registered parameter, in the order they are applied (and listed in --help).
const std::vector<ExperimentParam>& experimentParams();
/// By dotted name or short command-line name; nullptr when unknown.
const ExperimentParam* findExperimentParam(const std::string& name);
/// By dotted name; throws std::logic_error when unknown (for the program's own lookups).
const ParamInfo& paramInfo(const std::string& name);
bool paramAppliesTo(const ExperimentParam& p, ExperimentKind k);

/// values with the values of the model they name (`model`) laid under them: a model's value
/// of a parameter that applies to `kind` and is not given. Unchanged without a model.
std::map<std::string, nlohmann::json> withModel(const std::map<std::string, nlohmann::json>& values,
                                                ExperimentKind kind);

/// Checks every value and writes it into spec, in the registry's order (so phases given
/// anywhere override a gait preset), after the values of the model it names (withModel). Keys are dotted names. Throws
/// ParamError naming the field, also for a parameter that does not apply to spec.kind; finally spec.validate().
void applyParams(ExperimentSpec& spec, const std::map<std::string, nlohmann::json>& values);

/// {dotted name: value} of every parameter that applies to spec.kind, in registry order.
nlohmann::ordered_json settingsOf(const ExperimentSpec& spec);

}  // namespace hexafly
