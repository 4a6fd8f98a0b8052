// The Python module _hexafly (python/hexafly/ wraps it): the engine and the lab, no Qt. Each
// part registers its own functions and classes.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "lab/registry/experiment_kind.h"

namespace hexafly::python {

/// Exceptions cross as Python's: a bad value (ParamError, std::invalid_argument) as ValueError
/// with the registry's message, a file that cannot be read or written as OSError (a missing
/// one as FileNotFoundError), a folder that holds another run's results as FileExistsError.
void registerErrors(pybind11::module_& m);
/// parameters(), models(), experiments(): the registry as Python data.
void bindRegistry(pybind11::module_& m);
/// run(), study(): the command line's runs and studies, writing the same files.
void bindRuns(pybind11::module_& m);
/// Simulation: the robot stepped from Python.
void bindSimulation(pybind11::module_& m);
/// read_recording(): a recording's channels as numpy arrays.
void bindRecordings(pybind11::module_& m);
/// SpeedControlEnv, SpeedControlVector, MotorMapAgent: the speed-control task and its agent.
void bindEnvs(pybind11::module_& m);

/// An experiment by its name; throws std::invalid_argument naming the known ones.
ExperimentKind experimentKindOf(const std::string& name);

/// Registry values from the JSON text Python's json.dumps wrote: {dotted name: value}.
/// Throws std::invalid_argument when the text is not a JSON object.
std::map<std::string, nlohmann::json> valuesFromJson(const std::string& text);

}  // namespace hexafly::python
