#include "widgets/workbench/map_prelearner.h"

#include <filesystem>

#include "core/io/output_dir.h"
#include "lab/runners/prelearning.h"

namespace hexafly {

namespace {
struct Cancelled {};  // thrown out of the learning's progress callback

// The learning's stages (its rounds and checks, with learning.prelearn_rounds > 1) as the
// window shows them; throws Cancelled once the learning has been superseded.
class StageProgress : public ProgressSink {
public:
    StageProgress(MapPreLearner& owner, std::uint64_t generation) : m_owner(owner), m_generation(generation) {}
    void begin(const std::string& label, double total, const std::string&) override {
        m_owner.setStage(QString::fromStdString(label), total);
        update(0.0, 0.0);
    }
    void update(double fraction, double) override {
        if (!m_owner.setFraction(m_generation, fraction))
            throw Cancelled{};
    }
    void end() override {}

private:
    MapPreLearner& m_owner;
    std::uint64_t m_generation;
};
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
    const std::string folder = m_dir.filePath(QString("map-%1").arg(generation)).toStdString();
    setStage(QString(experimentName(frozen.kind)) + ": learning a map first", frozen.preLearnDurationS);
    m_fraction = 0.0;
    m_forFrozenTest = frozen.frozen;
    m_running = true;
    m_thread.enqueue(m_context, [this, frozen, folder, generation, done]() -> std::function<void()> {
        if (generation != m_generation)
            return {};  // superseded before it began
        QString mapFile, error;
        try {
            OutputDir out;
            out.prepare(folder);
            StageProgress progress(*this, generation);
            // Only the map is wanted: no recording (it changes nothing that is learned: the test
            // compares with a headless run that records); checkpoints stay, for rollbacks.
            const PreLearning pre = learnMapFirst(frozen, out, progress, false, false);
            if (pre.blewUp)
                error =
                    QString("the simulation blew up at t = %1 s while the map was learned").arg(pre.blewUp->simTimeS);
            else
                mapFile = QString::fromStdString(pre.mapFile);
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

void MapPreLearner::setStage(const QString& label, double durationS) {
    const std::lock_guard<std::mutex> lock(m_stageMutex);
    m_stage = label;
    m_durationS = durationS;
}

QString MapPreLearner::stage() const {
    const std::lock_guard<std::mutex> lock(m_stageMutex);
    return m_stage;
}

bool MapPreLearner::setFraction(std::uint64_t generation, double fraction) {
    if (generation != m_generation)
        return false;
    m_fraction = fraction;
    return true;
}

}  // namespace hexafly
