// Named models: a model is a named set of registry values (experiment_params.h), applied to
// an experiment's defaults before anything a scenario or the command line gives (model <
// scenario < --set). `paper` is the system as the paper prints it (its Motor Map, Eqs.
// 5.9-5.12 with Table 5.2, and its protocol), with hexafly's choices where the paper is
// silent; `hexafly` is the program's defaults (docs/MODEL.md).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lab/registry/experiment_kind.h"

namespace hexafly {

/// One value of a model: the registry parameter it sets and why (the printed sentence it reads).
struct ModelValue {
    std::string param;  ///< dotted registry name
    nlohmann::json value;
    std::string source;  ///< the paper's words, or the choice it stands for
    /// The experiments whose runs it changes (a frozen map's gain changes no learn run).
    std::uint32_t kinds = kAllKinds;
    /// A ladder's change only: "mechanism" (it answers something the robot or the map does,
    /// measured) or "engineering" (a rule that filters or keeps good outcomes, no mechanism).
    std::string role{};
    std::string answers{};  ///< a ladder's change: what it answers, in one sentence
};

/// Where the paper says nothing that fixes a behaviour, what the model does instead.
struct ModelChoice {
    std::string topic;   ///< e.g. "contacts"
    std::string choice;  ///< what runs, and which registry parameters switch it
};

struct Model {
    std::string name;
    std::string description;
    std::vector<ModelValue> values;
    std::vector<ModelChoice> silent;  ///< the paper is silent; hexafly's choice is used
};

/// From `paper` to `hexafly`, one departure at a time, in the order the results measure them
/// (study --ladder paper-to-hexafly): each value is a change, its source the departure's name.
/// Applied in order to the paper model they give the hexafly model's values.
const std::vector<ModelValue>& paperToHexaflyLadder();
/// The built-in ladder's change that sets param to value (nullptr: not one of them).
const ModelValue* findLadderChange(const std::string& param, const nlohmann::json& value);
/// The built-in ladder's name for study --ladder.
inline constexpr const char* kPaperToHexaflyLadder = "paper-to-hexafly";

/// Every model, the default (hexafly) first.
const std::vector<Model>& models();
/// By name; nullptr when unknown.
const Model* findModel(const std::string& name);
/// "hexafly, paper, gait_line".
std::string modelNameList();

}  // namespace hexafly
