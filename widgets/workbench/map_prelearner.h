// A test scenario without a Motor Map (resources/scenarios/track_paper.json) is run headless
// after learning one first (learnMapFirst: the same seed, robot, gate, box and rounds). The workbench does the same:
// the map is learned on a thread of its own, the window says how far it has got, and the test then runs with that map,
// not a fresh one.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>

#include <QString>
#include <QTemporaryDir>

#include "lab/registry/experiment_spec.h"
#include "widgets/workbench/work_thread.h"

class QObject;

namespace hexafly {

class MapPreLearner {
public:
    /// Answers go to context's thread while it exists.
    explicit MapPreLearner(QObject* context);
    /// Stops the learning under way (within a fraction of a second) and waits for it.
    ~MapPreLearner();
    MapPreLearner(const MapPreLearner&) = delete;
    MapPreLearner& operator=(const MapPreLearner&) = delete;

    /// Learns the map that frozen's headless run would learn; cancels a learning under way.
    /// done(mapFile, error) runs on the interface thread unless cancelled meanwhile: the map's
    /// file (kept until this object goes), or empty with error saying why.
    void start(const ExperimentSpec& frozen, std::function<void(const QString& mapFile, const QString& error)> done);
    /// Drops the learning under way (its answer is never delivered).
    void cancel();
    bool running() const { return m_running.load(); }
    /// Whether the test the map is learned for acts with frozen weights (learning.mode frozen),
    /// or goes on learning (on).
    bool forFrozenTest() const { return m_forFrozenTest.load(); }
    /// Of the learning under way: the fraction done, and its length (s of simulated time).
    double fraction() const { return m_fraction.load(); }
    double durationS() const { return m_durationS.load(); }
    /// The stage under way ("track: learning a map first (round 2)", "track: checking the
    /// map (round 2)"; empty before the first begins).
    QString stage() const;

    // For the learning's progress (on its thread).
    void setStage(const QString& label, double durationS);
    /// false: the learning of `generation` has been superseded.
    bool setFraction(std::uint64_t generation, double fraction);

private:
    QObject* m_context;
    QTemporaryDir m_dir;  ///< the learned maps (and their runs' files)
    std::atomic<std::uint64_t> m_generation{0};
    std::atomic<bool> m_running{false}, m_forFrozenTest{true};
    std::atomic<double> m_fraction{0.0}, m_durationS{0.0};
    mutable std::mutex m_stageMutex;
    QString m_stage;
    WorkThread m_thread{false};  ///< last: joined before the members its job uses go
};

}  // namespace hexafly
