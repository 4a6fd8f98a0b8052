#include "widgets/workbench/sim_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <time.h>

#include "lab/runners/blow_up_recovery.h"
#include "lab/runners/learning_experiments.h"
#include "physics/ode_runtime.h"

namespace hexafly {

namespace {
constexpr std::size_t kMaxPendingSamples = 200000;  // ~30 min at 10 ms; beyond that, drop and count
constexpr double kHistoryS = 3600.0;                // the live history's span (~28 MB at 25 Hz), then it restarts
}  // namespace

SimWorker::SimWorker(const SimulationConfig& config, std::uint64_t seed)
    : m_spec(ExperimentSpec::forKind(ExperimentKind::Learn)) {
    m_spec.sim = config;
    m_spec.seed = seed;
    m_resetPending = true;
    m_thread = std::thread([this] { run(); });
}

SimWorker::~SimWorker() {
    m_stop = true;
    m_wake.notify_all();
    if (m_thread.joinable())
        m_thread.join();
}

void SimWorker::setPaused(bool p) {
    m_paused = p;
    m_repace = true;
    m_wake.notify_all();
}

void SimWorker::setRate(double r) {
    m_rate = r;
    m_repace = true;
}

void SimWorker::stepOnce(int n) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stepsRequested += n;
    }
    m_wake.notify_all();
}

void SimWorker::send(WorkerCommand c, Reply done) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_commands.push_back({std::move(c), std::move(done)});
    }
    m_wake.notify_all();
}

void SimWorker::reset(const SimulationConfig& config, std::uint64_t seed) {
    std::vector<Pending> dropped;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_spec.sim = config;
        m_spec.seed = seed;
        m_resetPending = true;
        dropped.swap(m_commands);
        m_error.clear();
    }
    m_wake.notify_all();
    for (const Pending& p : dropped)  // a reset drops what was not applied yet: say so
        reply(p, commandName(p.command) + " was not applied: the simulation was reset first");
}

void SimWorker::reset(const ExperimentSpec& spec, LearningSession::Mode mode) {
    std::vector<Pending> dropped;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_spec = spec;
        m_startMode = mode;
        m_resetPending = true;
        dropped.swap(m_commands);
        m_error.clear();
    }
    m_wake.notify_all();
    for (const Pending& p : dropped)  // a reset drops what was not applied yet: say so
        reply(p, commandName(p.command) + " was not applied: the simulation was reset first");
}

void SimWorker::reply(const Pending& p, const std::string& error) {
    if (!p.done)
        return;
    try {  // a reply must not end the thread it runs on
        p.done({commandName(p.command), error});
    } catch (...) {
    }
}

bool SimWorker::takeSnapshot(SimSnapshot* out, std::uint64_t* seen) const {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_snapshotSeq == *seen)
        return false;
    *out = m_snapshot;
    *seen = m_snapshotSeq;
    return true;
}

void SimWorker::drainSamples(std::vector<SimSample>* out) {
    std::vector<SimSample> taken;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        taken.swap(m_samples);
    }
    out->insert(out->end(), taken.begin(), taken.end());
}

std::string SimWorker::error() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_error;
}

std::uint64_t SimWorker::errorCount() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_errorCount;
}

void SimWorker::setError(const std::string& what) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_error = what;
    ++m_errorCount;
}

// As a headless run does (lab/runners/blow_up_recovery.h): the robot is rebuilt at rest where it
// was after the last healthy step and the simulation goes on; after kMaxRecoveriesInWindow
// blow-ups within kRecoveryWindowS of simulated time it pauses instead.
bool SimWorker::recover(const SimulationBlowUp& e) {
    const double t = m_sim->time();
    while (!m_recoveryTimes.empty() && m_recoveryTimes.front() < t - kRecoveryWindowS)
        m_recoveryTimes.pop_front();
    if (int(m_recoveryTimes.size()) < kMaxRecoveriesInWindow) {
        try {
            m_sim->recoverFromBlowUp();
            m_recoveryTimes.push_back(t);
            for (RunRecorder* r : {m_recorder.get(), m_history.get()})
                if (r)
                    r->note(t, "recovery", e.what());
            setError(std::string("recovered: ") + e.what());
            return true;
        } catch (const std::exception& again) {
            setError(std::string(e.what()) + "; recovery failed: " + again.what());
        }
    } else {
        setError(std::string(e.what()) + " (" + std::to_string(kMaxRecoveriesInWindow) +
                 " recoveries in the last 10 s failed; paused)");
    }
    m_paused = true;
    return false;
}

void SimWorker::drainLearning(std::vector<LearnSample>* out) {
    std::vector<LearnSample> taken;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        taken.swap(m_learning);
    }
    out->insert(out->end(), taken.begin(), taken.end());
}

SimulationConfig SimWorker::config() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_spec.sim;
}

ExperimentSpec SimWorker::spec() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_spec;
}

void SimWorker::rebuild() {
    m_recoveryTimes.clear();
    if (m_recorder)  // a recording is of one simulation: it ends with it
        endRecording([this](const std::string& err) {
            if (!err.empty())
                setError(err);
        });
    ExperimentSpec spec;
    LearningSession::Mode mode;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        spec = m_spec;
        mode = m_startMode;
        m_resetPending = false;
        m_samples.clear();
    }
    try {
        m_session.reset();
        m_sim = std::make_unique<Simulation>(spec.sim, spec.seed);
        // As runLearnExperiment builds it; the mode is the workbench's (off until switched on).
        m_session = makeLearningSession(spec, *m_sim);
        m_session->setMode(mode);
    } catch (const std::exception& e) {
        dropHistory();
        m_session.reset();
        m_sim.reset();
        setError(e.what());
        return;
    }
    startHistory(spec);
    std::lock_guard<std::mutex> lock(m_mutex);
    m_snapshot = m_sim->snapshot();
    ++m_snapshotSeq;
}

namespace {
double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

WorkerLoad SimWorker::load() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_load;
}

// The worker loop, in this order: rebuild if a reset was posted; apply posted commands (a
// step boundary); choose how many steps this batch takes; step, recording one sample per
// step; publish the snapshot and the batch's samples.
void SimWorker::run() {
    ensureOdeForThisThread();
    m_rtfWall = Clock::now();
    while (!m_stop) {
        Posted posted = takePosted();
        if (posted.reset) {
            rebuild();
            m_repace = true;
        }
        if (!applyPosted(posted.commands))
            continue;
        Batch b;
        b.deadline = Clock::now() + std::chrono::milliseconds(20);
        b.steps = plannedSteps(posted.requested, b.deadline);
        stepBatch(b);
        if (!m_paused && m_rate.load() > 0 && b.done < b.steps)
            m_repace = true;  // could not keep up: re-sync instead of spiralling
        publish(b);
        updateRealTimeFactor();
        if (b.done == 0 && !m_paused)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (m_recorder)  // closing the workbench finishes the recording
        endRecording({});
    dropHistory();
}

SimWorker::Posted SimWorker::takePosted() {
    Posted p;
    std::unique_lock<std::mutex> lock(m_mutex);
    if (m_paused && m_stepsRequested == 0 && m_commands.empty() && !m_resetPending)
        m_wake.wait_for(lock, std::chrono::milliseconds(20));
    p.reset = m_resetPending;
    p.commands.swap(m_commands);
    p.requested = m_stepsRequested;
    m_stepsRequested = 0;
    return p;
}

bool SimWorker::applyPosted(const std::vector<Pending>& commands) {
    if (!m_sim) {  // the last spec did not build: nothing to apply a command to
        if (!commands.empty()) {
            const std::string why = "no simulation to apply " + std::to_string(commands.size()) +
                                    " command(s) to: open a scenario or reset";
            setError(why);
            for (const Pending& p : commands)
                reply(p, why);
        }
        return false;
    }
    for (const Pending& p : commands) {
        std::string error;
        try {  // a command that throws is reported; the simulation goes on
            applyCommand(p.command, *m_sim, *m_session);
        } catch (const std::exception& e) {
            error = commandName(p.command) + " failed: " + e.what();
            setError(error);
        }
        reply(p, error);
    }
    if (!commands.empty()) {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_snapshot = m_sim->snapshot();
        ++m_snapshotSeq;
    }
    return true;
}

// Requested single steps when paused (no deadline); else enough to keep simulated time at
// rate x wall time, at most ~20 ms of work; as many as fit in 20 ms at rate 0.
std::int64_t SimWorker::plannedSteps(int requested, Clock::time_point& deadline) {
    const auto now = Clock::now();
    if (m_repace) {
        m_paceWall = now;
        m_paceSim = m_sim->time();
        m_repace = false;
    }
    if (m_paused) {
        deadline = Clock::time_point::max();
        return requested;
    }
    if (m_rate.load() > 0) {
        const double target = m_paceSim + m_rate.load() * std::chrono::duration<double>(now - m_paceWall).count();
        return std::max<std::int64_t>(0, std::int64_t((target - m_sim->time()) / m_sim->dt()));
    }
    return std::numeric_limits<std::int64_t>::max();
}

void SimWorker::stepBatch(Batch& b) {
    b.stepSecondsBefore = m_sim->profile().totalSeconds;
    for (; b.done < b.steps && Clock::now() < b.deadline; ++b.done) {
        bool learnedNow = false;
        try {
            m_sim->step();
            learnedNow = m_session->afterStep();
        } catch (const SimulationBlowUp& e) {
            if (!recover(e))
                break;
            continue;
        } catch (const std::exception& e) {  // nothing a step does may end the program
            m_paused = true;
            setError(std::string("the simulation stopped: ") + e.what());
            break;
        }
        b.contacts += m_sim->contactCount();
        if (learnedNow)
            b.learned.push_back(learnSampleOf(m_session->learner().iterations().back(), m_session->map()));
        b.samples.push_back(sampleOf(*m_sim, *m_session));
        const LearnSample* it = learnedNow ? &b.learned.back() : nullptr;
        if (m_recorder && !recordStep(*m_recorder, *m_sim, b.samples.back(), it, "the recording stopped")) {
            m_recorder.reset();
            m_recordingOn = false;
        }
        if (m_history &&
            !recordStep(*m_history, *m_sim, b.samples.back(), it, "the live history stopped (no scrubbing back)"))
            dropHistory();
        if (m_history && m_sim->time() - m_historyStartS > kHistoryS)
            startHistory(spec());  // bounded: the history restarts after an hour of simulated time
    }
}

void SimWorker::publish(const Batch& b) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_load.cpuSeconds = threadCpuSeconds();
    m_load.steps += b.done;
    m_load.contactSum += b.contacts;
    m_load.stepSeconds += std::max(0.0, m_sim->profile().totalSeconds - b.stepSecondsBefore);  // 0 if rebuilt
    if (b.done == 0)
        return;
    m_snapshot = m_sim->snapshot();
    ++m_snapshotSeq;
    m_learning.insert(m_learning.end(), b.learned.begin(), b.learned.end());
    if (m_samples.size() + b.samples.size() > kMaxPendingSamples)
        m_dropped += std::int64_t(b.samples.size());
    else
        m_samples.insert(m_samples.end(), b.samples.begin(), b.samples.end());
}

void SimWorker::updateRealTimeFactor() {
    const auto now = Clock::now();
    const double wallSpan = std::chrono::duration<double>(now - m_rtfWall).count();
    if (m_paused) {
        m_rtfWall = now;
        m_rtfSim = m_sim->time();
    } else if (wallSpan >= 1.0) {
        m_rtf = (m_sim->time() - m_rtfSim) / wallSpan;
        m_rtfWall = now;
        m_rtfSim = m_sim->time();
    }
}

}  // namespace hexafly
