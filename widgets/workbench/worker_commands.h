// What the workbench asks of its simulation thread, as typed commands (SimWorker::send): each
// says what it changes and is applied between two steps; one that throws is reported with its
// name (the status bar and a dialog) and the simulation goes on. The interface's controls send
// only these; Custom carries anything else by name (tests, the worker's own bookkeeping).
#pragma once

#include <functional>
#include <string>
#include <variant>

#include "physics/learning_session.h"

namespace hexafly {

namespace cmd {
struct SetPhases {
    PhasePair phases;  ///< degrees, the (φ2, φ3) pair of Table 5.1
};
struct SetLegLag {
    LegId leg;
    double degrees;  ///< the leg's lag behind L1
};
struct SetStepPeriod {
    double seconds;
};
struct SetCouplingGain {
    double k;
};
/// The Motor Map's mode and reference speed profile. startsNow: the profile's segment starts
/// count from the simulated time the command is applied at (a profile starts when chosen).
struct SetLearning {
    LearningSession::Mode mode = LearningSession::Mode::Off;
    ReferenceProfile reference;
    bool startsNow = true;
};
/// Replaces the session's Motor Map (its weights and parameters).
struct LoadMotorMap {
    MotorMap map;
};
/// Writes the session's Motor Map to file (atomically), between two steps.
struct SaveMotorMap {
    std::string file;
};
struct Custom {
    std::string name;
    std::function<void(Simulation&, LearningSession&)> run;
};
}  // namespace cmd

using WorkerCommand = std::variant<cmd::SetPhases, cmd::SetLegLag, cmd::SetStepPeriod, cmd::SetCouplingGain,
                                   cmd::SetLearning, cmd::LoadMotorMap, cmd::SaveMotorMap, cmd::Custom>;

/// What a command is called in messages ("set the phases", a Custom's own name).
std::string commandName(const WorkerCommand& c);
/// Applies c to the simulation and its learning session (the worker thread). Throws what they
/// throw (std::invalid_argument for a value out of range, MotorMapError for a failed save, ...).
void applyCommand(const WorkerCommand& c, Simulation& sim, LearningSession& session);

/// How a command ended, as the worker reports it: error empty when it was applied.
struct CommandReply {
    std::string command;
    std::string error;
};

}  // namespace hexafly
