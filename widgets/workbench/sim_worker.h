// The simulation in a worker thread: it owns ODE; the GUI posts commands, which are applied at
// step boundaries, and reads snapshots and per-step samples at its own rate. Pacing follows
// MuJoCo's simulate: simulated time tracks wall time times the rate, in batches that never
// hold a lock while stepping. A slow GUI never stalls the simulation and vice versa.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "lab/registry/experiment_spec.h"
#include "physics/learning_session.h"
#include "physics/recording/plot_samples.h"
#include "physics/recording/run_recorder.h"
#include "physics/simulation.h"
#include "widgets/workbench/worker_commands.h"

namespace hexafly {

/// What the simulation thread has done so far (since the worker started; a reset does not
/// clear it): how to tell a simulation that got dearer per step from a thread that got less
/// of the machine.
struct WorkerLoad {
    double cpuSeconds = 0;        ///< CPU time of the worker thread
    double stepSeconds = 0;       ///< wall time inside Simulation::step()
    std::int64_t steps = 0;       ///< physics steps done
    std::int64_t contactSum = 0;  ///< contact joints, summed over those steps
};

class SimWorker {
public:
    SimWorker(const SimulationConfig& config, std::uint64_t seed);
    ~SimWorker();
    SimWorker(const SimWorker&) = delete;
    SimWorker& operator=(const SimWorker&) = delete;

    void setPaused(bool p);
    bool paused() const { return m_paused; }
    /// Simulated seconds per wall second; 0 runs as fast as possible.
    void setRate(double r);
    double rate() const { return m_rate; }
    /// While paused: advance exactly n steps.
    void stepOnce(int n = 1);
    using Reply = std::function<void(const CommandReply&)>;
    /// Applies c at the next step boundary (worker thread). A command that throws is reported
    /// through error() as "NAME failed: why" and the simulation goes on; done, if given, runs
    /// on the worker thread with how the command ended (for a command a reset drops before it
    /// was applied, on the thread that called reset()).
    void send(WorkerCommand c, Reply done = {});
    /// Rebuilds the simulation (at the next boundary) with a new configuration and seed; the
    /// learning settings stay.
    void reset(const SimulationConfig& config, std::uint64_t seed);
    /// Rebuilds the simulation and its learning session from an experiment spec (robot, world,
    /// seed, Motor Map parameters or file, reference profile, reflex, phase box), in `mode`.
    void reset(const ExperimentSpec& spec, LearningSession::Mode mode);

    /// Records the run from the next step into file (docs/FORMATS.md "Recordings"), a frame
    /// every 1/rateHz simulated seconds, until stopRecording() or a reset ends it. A recording
    /// that cannot be written is reported through error() and stops.
    void startRecording(const std::string& file, double rateHz);
    /// Ends the recording in progress; done(error) runs on the worker thread once the file is
    /// in place (error empty) or has failed. Nothing recording: done("nothing is being recorded").
    void stopRecording(std::function<void(const std::string& error)> done);
    /// The live run's own history (the simulation since its reset, at most the last hour of
    /// simulated time: it then starts again; 25 frames per simulated second, in a temporary
    /// file removed when the worker ends): done(path) runs on the
    /// worker thread once everything stepped so far is readable there (path empty: no history).
    void flushHistory(std::function<void(const std::string& path)> done);
    /// True from startRecording() until the recording ends.
    bool recording() const { return m_recordingOn.load(); }

    /// Copies the newest snapshot if it is newer than *seen (each reader keeps its own
    /// counter, so several readers never steal snapshots from each other); updates *seen.
    bool takeSnapshot(SimSnapshot* out, std::uint64_t* seen) const;
    /// Moves the samples produced since the last call into out (appends).
    void drainSamples(std::vector<SimSample>* out);
    /// Moves the learning iterations completed since the last call into out (appends).
    void drainLearning(std::vector<LearnSample>* out);
    /// Measured simulated/wall time ratio over the last second of running.
    double realTimeFactor() const { return m_rtf.load(); }
    /// Set when the simulation blew up (it then pauses) or a posted command threw (the
    /// simulation goes on); empty otherwise.
    std::string error() const;
    /// How many errors have been reported so far (a new one: the count changed).
    std::uint64_t errorCount() const;
    SimulationConfig config() const;
    /// The spec the simulation and its session were (or will be) built from.
    ExperimentSpec spec() const;
    std::int64_t droppedSamples() const { return m_dropped.load(); }
    WorkerLoad load() const;

private:
    using Clock = std::chrono::steady_clock;
    struct Pending {
        WorkerCommand command;
        Reply done;
    };
    /// What the GUI thread posted since the last batch.
    struct Posted {
        bool reset = false;
        std::vector<Pending> commands;
        int requested = 0;  ///< single steps asked for while paused
    };
    /// One batch of steps and what it produced, before it is published.
    struct Batch {
        std::int64_t steps = 0, done = 0, contacts = 0;
        Clock::time_point deadline;
        double stepSecondsBefore = 0;
        std::vector<SimSample> samples;
        std::vector<LearnSample> learned;
    };
    void run();
    Posted takePosted();                                   ///< waits up to 20 ms when idle and paused
    bool applyPosted(const std::vector<Pending>& posted);  ///< false: there is no simulation
    std::int64_t plannedSteps(int requested, Clock::time_point& deadline);
    void stepBatch(Batch& b);
    void publish(const Batch& b);
    void updateRealTimeFactor();
    void rebuild();
    void setError(const std::string& what);
    void endRecording(const std::function<void(const std::string&)>& done);  ///< worker thread
    bool recover(const SimulationBlowUp& e);                                 ///< false: the simulation paused

    mutable std::mutex m_mutex;  ///< guards everything below that the GUI thread touches
    std::condition_variable m_wake;
    std::vector<Pending> m_commands;
    static void reply(const Pending& p, const std::string& error);  ///< runs p.done, if any; never throws
    std::vector<LearnSample> m_learning;
    bool m_resetPending = false;
    ExperimentSpec m_spec;  ///< sim and seed, and the learning session's settings
    LearningSession::Mode m_startMode = LearningSession::Mode::Off;
    SimSnapshot m_snapshot;
    std::uint64_t m_snapshotSeq = 0;  ///< publications so far
    std::vector<SimSample> m_samples;
    std::string m_error;
    std::uint64_t m_errorCount = 0;
    std::deque<double> m_recoveryTimes;  ///< worker thread only: simulated times of recent recoveries
    int m_stepsRequested = 0;
    WorkerLoad m_load;

    std::atomic<bool> m_stop{false};
    std::atomic<bool> m_paused{true};
    std::atomic<double> m_rate{1.0};
    std::atomic<double> m_rtf{0.0};
    std::atomic<bool> m_repace{true};
    Clock::time_point m_paceWall, m_rtfWall;  ///< worker thread only: pacing and real-time factor
    double m_paceSim = 0, m_rtfSim = 0;
    std::atomic<std::int64_t> m_dropped{0};
    std::unique_ptr<Simulation> m_sim;           ///< worker thread only
    std::unique_ptr<LearningSession> m_session;  ///< worker thread only; rebuilt with the simulation
    std::unique_ptr<RunRecorder> m_recorder;     ///< worker thread only: the recording in progress
    std::unique_ptr<RunRecorder> m_history;      ///< worker thread only: the live history
    std::string m_historyFile;                   ///< its part file
    int m_historySerial = 0;
    double m_historyStartS = 0;
    void startHistory(const ExperimentSpec& spec);
    /// One step (and an iteration) into a recorder; false: it failed, reported as failure: why.
    bool recordStep(RunRecorder& r, const Simulation& sim, const SimSample& smp, const LearnSample* learned,
                    const char* failure);
    void dropHistory();
    std::atomic<bool> m_recordingOn{false};
    std::thread m_thread;
};

}  // namespace hexafly
