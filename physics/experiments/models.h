// Named models: a model is a named set of registry values (experiment_params.h), applied to
// an experiment's defaults before anything a scenario or the command line gives (model <
// scenario < --set). `paper` is the system as the paper prints it (its Motor Map, Eqs.
// 5.9-5.12 with Table 5.2, and its protocol), with hexafly's choices where the paper is
// silent; `hexafly` is the program's defaults (docs/MODEL.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hexafly {

/// One value of a model: the registry parameter it sets and why (the printed sentence it reads).
struct ModelValue {
    std::string param;  ///< dotted registry name
    nlohmann::json value;
    std::string source;  ///< the paper's words, or the choice it stands for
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

/// Every model, the default (hexafly) first.
const std::vector<Model>& models();
/// By name; nullptr when unknown.
const Model* findModel(const std::string& name);
/// "hexafly, paper".
std::string modelNameList();

}  // namespace hexafly
