#include "widgets/workbench/workbench_controller.h"

#include <QCoreApplication>
#include <QMetaObject>

#include "lab/registry/registry.h"
#include "widgets/workbench/overloaded.h"

namespace hexafly {

namespace {
// The two boxes the obstacles check box puts in a walled arena.
void setObstacles(ArenaConfig& arena, bool on) {
    arena.obstacles.clear();
    if (on && arena.walls) {
        arena.obstacles.push_back({12.0, 4.0, 4.0, 8.0, 3.0});
        arena.obstacles.push_back({-10.0, -15.0, 6.0, 6.0, 3.0});
    }
}
}  // namespace

WorkbenchController::WorkbenchController(SimWorker& worker, std::uint64_t seed, QObject* context)
    : m_worker(worker), m_seed(seed), m_context(context) {}

bool WorkbenchController::handle(const ControlIntent& i, PhasePair currentPhases) {
    return std::visit(Overloaded{[&](const intent::Phases& p) {
                                     m_worker.send(cmd::SetPhases{p.phases});
                                     return false;
                                 },
                                 [&](const intent::LegLag& l) {
                                     m_worker.send(cmd::SetLegLag{l.leg, double(l.degrees)});
                                     return false;
                                 },
                                 [&](const intent::StepPeriod& p) {
                                     m_worker.send(cmd::SetStepPeriod{p.seconds});
                                     return false;
                                 },
                                 [&](const intent::CouplingGain& k) {
                                     m_worker.send(cmd::SetCouplingGain{k.k});
                                     return false;
                                 },
                                 [&](const intent::Learning& l) {
                                     m_learning = l;
                                     sendLearning();
                                     return false;
                                 },
                                 [&](const intent::Obstacles& o) {
                                     SimulationConfig c = m_worker.config();
                                     setObstacles(c.arena, o.on);
                                     c.controller.phases = currentPhases;
                                     m_worker.reset(c, m_seed);
                                     sendLearning();
                                     return true;
                                 },
                                 [&](const intent::Model& m) {
                                     applyModel(m.name, currentPhases);
                                     return true;
                                 }},
                      i);
}

void WorkbenchController::applyModel(const std::string& model, PhasePair phases) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
    applyParams(spec, {{"model", model}});
    const SimulationConfig current = m_worker.config();
    spec.sim.arena = current.arena;
    spec.sim.controller.phases = phases;
    spec.sim.controller.stepPeriodS = current.controller.stepPeriodS;
    spec.seed = m_seed;
    m_worker.reset(spec, m_learning.mode);
    sendLearning();
}

SimulationConfig WorkbenchController::reset(PhasePair phases, double stepPeriodS) {
    SimulationConfig c = m_worker.config();
    c.controller.phases = phases;
    c.controller.stepPeriodS = stepPeriodS;
    m_worker.reset(c, m_seed);
    sendLearning();  // the rebuilt session starts off: the chosen mode and reference again
    return c;
}

WorkbenchController::Opened WorkbenchController::readScenario(const QString& file) {
    Opened o{loadScenario(file.toStdString()), LearningSession::Mode::Off};
    if (isLearningKind(o.scenario.kind))
        o.mode = o.scenario.spec.frozen ? LearningSession::Mode::Frozen : LearningSession::Mode::On;
    return o;
}

void WorkbenchController::applyScenario(const Opened& o, const intent::Learning& shown) {
    rebuild(o.scenario.spec, shown, o.mode);
}

void WorkbenchController::applySpec(const ExperimentSpec& spec, const intent::Learning& shown) {
    rebuild(spec, shown, shown.mode);
}

void WorkbenchController::rebuild(const ExperimentSpec& spec, const intent::Learning& shown,
                                  LearningSession::Mode mode) {
    m_seed = spec.seed;
    m_learning = shown;
    m_scenarioProfile = spec.referenceProfile();
    m_worker.reset(spec, mode);  // the spec's own reference profile, not the panel's
}

void WorkbenchController::loadMap(const QString& file) {
    m_worker.send(cmd::LoadMotorMap{MotorMap::load(file.toStdString())});
}

void WorkbenchController::saveMap(const QString& file, std::function<void(const QString&)> done) {
    QPointer<QObject> context = m_context;
    m_worker.send(cmd::SaveMotorMap{file.toStdString()}, [context, done](const CommandReply& r) {  // worker thread
        QMetaObject::invokeMethod(
            qApp,
            [context, done, error = QString::fromStdString(r.error)] {
                if (context && done)
                    done(error);
            },
            Qt::QueuedConnection);
    });
}

ReferenceProfile WorkbenchController::referenceOf(const intent::Learning& l) const {
    switch (l.profile) {
    case ProfilePreset::Track: {  // the track experiment's profile (Fig. 5.8), 150 s a segment
        ReferenceProfile p{{}, ExperimentSpec::forKind(ExperimentKind::Track).profile.speedsBlS};
        for (std::size_t k = 0; k < p.speedsBlS.size(); ++k)
            p.startsS.push_back(150.0 * double(k));
        return p;
    }
    case ProfilePreset::TestTrajectory:  // Fig. 5.10's test
        return {{0.0, 150.0}, {0.89, 0.46}};
    case ProfilePreset::Scenario: return m_scenarioProfile;
    case ProfilePreset::Constant: break;
    }
    return ReferenceProfile::constant(l.targetBlS);
}

void WorkbenchController::sendLearning() {
    m_worker.send(cmd::SetLearning{m_learning.mode, referenceOf(m_learning), true});
}

}  // namespace hexafly
