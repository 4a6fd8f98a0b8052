// Turns what the user asks for (the control panel's intents, reset, a scenario, a Motor Map
// file) into the simulation thread's typed commands and rebuilds. It holds the workbench's
// seed and the Motor Map settings a rebuilt session must get back; it draws nothing.
#pragma once

#include <functional>
#include <string>

#include <QPointer>
#include <QString>

#include "lab/registry/scenario.h"
#include "widgets/workbench/control_panel.h"
#include "widgets/workbench/sim_worker.h"

class QObject;

namespace hexafly {

class WorkbenchController {
public:
    /// Replies to the interface are delivered on context's thread while context lives.
    WorkbenchController(SimWorker& worker, std::uint64_t seed, QObject* context);

    /// A change from the control panel. Returns true when the simulation was rebuilt (the
    /// obstacles changed): the window then clears its buffers and rebuilds its scene.
    bool handle(const ControlIntent& i, PhasePair currentPhases);
    /// Rebuilds the simulation with the current configuration, these phases and this period;
    /// the Motor Map's mode and reference are applied again. Returns the configuration.
    SimulationConfig reset(PhasePair phases, double stepPeriodS);
    /// Reads a scenario (throws ScenarioError, RobotFileError, ... naming the file); nothing
    /// changes yet.
    struct Opened {
        Scenario scenario;
        LearningSession::Mode mode;
    };
    static Opened readScenario(const QString& file);
    /// Rebuilds the simulation and its session from the scenario's spec, as the headless run
    /// builds it; later resets re-apply `shown` (the Motor Map settings as the panel shows them).
    void applyScenario(const Opened& o, const intent::Learning& shown);
    /// Rebuilds the simulation and its session from a learn spec (the parameter inspector's),
    /// in the mode the panel shows, with the spec's own seed and reference profile.
    void applySpec(const ExperimentSpec& spec, const intent::Learning& shown);
    /// Reads a Motor Map (throws MotorMapError naming the file) and gives it to the session.
    void loadMap(const QString& file);
    /// The worker writes the session's map between two steps; done(error) then runs on the
    /// interface thread (error empty: saved). The interface never waits.
    void saveMap(const QString& file, std::function<void(const QString& error)> done);

    /// The reference profile of a preset (segment starts from 0: the command offsets them).
    ReferenceProfile referenceOf(const intent::Learning& l) const;
    std::uint64_t seed() const { return m_seed; }

private:
    void sendLearning();
    /// Rebuilds from spec in mode; later resets re-apply `shown`, the spec's profile is kept.
    void rebuild(const ExperimentSpec& spec, const intent::Learning& shown, LearningSession::Mode mode);
    /// Rebuilds the simulation and session from learn's defaults with a named model, keeping
    /// the arena, these phases, the period and the seed.
    void applyModel(const std::string& model, PhasePair phases);
    SimWorker& m_worker;
    std::uint64_t m_seed;
    QPointer<QObject> m_context;
    intent::Learning m_learning{LearningSession::Mode::Off, kPaperReferenceBlS, ProfilePreset::Constant};
    ReferenceProfile m_scenarioProfile = ReferenceProfile::constant(kPaperReferenceBlS);  ///< the last scenario's
};

}  // namespace hexafly
