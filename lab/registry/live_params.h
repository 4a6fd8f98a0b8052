// The parameters a running simulation takes between two steps (the workbench's inspector sends
// them as typed commands); every other parameter applies when the simulation is rebuilt. Said
// once, here: the inspector, its tooltips and the tests read this table.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hexafly {

class Simulation;
class LearningSession;

/// Whether the parameter named so applies live.
bool paramIsLive(const std::string& name);
/// The live parameters' names, in the registry's order.
std::vector<std::string> liveParamNames();
/// Applies a value (checked against the registry first: ParamError naming the parameter) to a
/// running simulation and its session. std::invalid_argument for a parameter that is not live.
void applyLiveParam(const std::string& name, const nlohmann::json& value, Simulation& sim, LearningSession& session);

}  // namespace hexafly
