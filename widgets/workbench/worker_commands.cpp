#include "widgets/workbench/worker_commands.h"

#include "widgets/workbench/overloaded.h"

namespace hexafly {

std::string commandName(const WorkerCommand& c) {
    return std::visit(
        Overloaded{[](const cmd::SetPhases&) -> std::string { return "set the phases"; },
                   [](const cmd::SetLegLag&) -> std::string { return "set a leg's lag"; },
                   [](const cmd::SetStepPeriod&) -> std::string { return "set the stepping period"; },
                   [](const cmd::SetCouplingGain&) -> std::string { return "set the coupling gain"; },
                   [](const cmd::SetLearning&) -> std::string { return "set the Motor Map's mode"; },
                   [](const cmd::LoadMotorMap&) -> std::string { return "load a Motor Map"; },
                   [](const cmd::SaveMotorMap& s) -> std::string { return "save the Motor Map to " + s.file; },
                   [](const cmd::Custom& custom) { return custom.name; }},
        c);
}

void applyCommand(const WorkerCommand& c, Simulation& sim, LearningSession& session) {
    std::visit(Overloaded{[&](const cmd::SetPhases& p) { sim.controller().setPhases(p.phases); },
                          [&](const cmd::SetLegLag& l) { sim.controller().setLegLag(l.leg, l.degrees); },
                          [&](const cmd::SetStepPeriod& p) { session.setStepPeriod(p.seconds); },
                          [&](const cmd::SetCouplingGain& k) { sim.controller().setCouplingGain(k.k); },
                          [&](const cmd::SetLearning& l) {
                              ReferenceProfile p = l.reference;
                              if (l.startsNow)
                                  for (std::size_t k = 1; k < p.startsS.size(); ++k)
                                      p.startsS[k] += sim.time();
                              session.setReference(p);
                              session.setMode(l.mode);
                          },
                          [&](const cmd::LoadMotorMap& m) { session.setMap(m.map); },
                          [&](const cmd::SaveMotorMap& s) { session.map().save(s.file); },
                          [&](const cmd::Custom& f) {
                              if (f.run)
                                  f.run(sim, session);
                          }},
               c);
}

}  // namespace hexafly
