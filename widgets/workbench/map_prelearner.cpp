#include "workbench/map_prelearner.h"

#include <filesystem>

#include "experiments/learning_experiments.h"
#include "experiments/run_experiment.h"
#include "io/output_dir.h"

namespace hexafly {

namespace {
struct Cancelled {};  // thrown out of the learning's progress callback
}  // namespace

MapPreLearner::MapPreLearner(QObject* context) : m_context(context) {}

MapPreLearner::~MapPreLearner() {
    cancel();
}

void MapPreLearner::cancel() {
    ++m_generation;
    m_running = false;
}

void MapPreLearner::start(const ExperimentSpec& frozen,
                          std::function<void(const QString& mapFile, const QString& error)> done) {
    const std::uint64_t generation = ++m_generation;
    ExperimentSpec spec = preLearningSpec(frozen);
    spec.recordHz = 0;  // only the map is wanted: no recording (it changes nothing that is learned: the
                        // test compares with a headless run that records); checkpoints stay, for rollbacks
    const std::string folder = m_dir.filePath(QString("map-%1").arg(generation)).toStdString();
    m_fraction = 0.0;
    m_durationS = spec.durationS;
    m_forFrozenTest = frozen.frozen;
    m_running = true;
    m_thread.enqueue(m_context, [this, spec, folder, generation, done]() -> std::function<void()> {
        if (generation != m_generation)
            return {};  // superseded before it began
        QString mapFile, error;
        try {
            OutputDir out;
            out.prepare(folder);
            const LearnResult r = runLearnExperiment(spec, out, [this, generation](double f, double) {
                if (generation != m_generation)
                    throw Cancelled{};
                m_fraction = f;
            });
            if (r.run.blewUp)
                error = QString("the simulation blew up at t = %1 s while the map was learned").arg(r.run.simTimeS);
            else
                mapFile = QString::fromStdString(r.mapFile);
        } catch (const Cancelled&) {
            std::error_code ec;
            std::filesystem::remove_all(folder, ec);  // what it wrote so far
            return {};
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        return [this, generation, done, mapFile, error] {  // on the interface thread
            if (generation != m_generation)
                return;
            m_running = false;
            done(mapFile, error);
        };
    });
}

}  // namespace hexafly
