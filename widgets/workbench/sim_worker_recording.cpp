// SimWorker's recordings (split from sim_worker.cpp): a recording the user starts and stops,
// and the live history behind the timeline (a temporary recording at 25 Hz that lets the user
// scrub back), both written on the worker thread by RunRecorder.
#include <filesystem>
#include <unistd.h>

#include "lab/runners/learning_experiments.h"
#include "widgets/workbench/sim_worker.h"

namespace hexafly {

void SimWorker::startRecording(const std::string& file, double rateHz) {
    m_recordingOn = true;
    send(cmd::Custom{"start recording " + file, [this, file, rateHz](Simulation& sim, LearningSession&) {
                         endRecording({});
                         const ExperimentSpec spec = this->spec();
                         try {
                             m_recorder = std::make_unique<RunRecorder>(
                                 file, sim, nlohmann::json{{"experiment", "workbench"}, {"seed", spec.seed}}, rateHz,
                                 PartFile::Open::Fresh);
                             m_recordingOn = true;
                         } catch (...) {
                             m_recordingOn = false;
                             throw;  // reported as a failed command
                         }
                     }});
}

void SimWorker::stopRecording(std::function<void(const std::string& error)> done) {
    send(cmd::Custom{"stop recording", [this, done](Simulation&, LearningSession&) { endRecording(done); }});
}

void SimWorker::endRecording(const std::function<void(const std::string&)>& done) {
    std::string error;
    if (!m_recorder) {
        error = "nothing is being recorded";
    } else {
        try {
            m_recorder->commit();
        } catch (const std::exception& e) {
            error = std::string("the recording could not be finished: ") + e.what();
        }
    }
    m_recorder.reset();
    m_recordingOn = false;
    if (done)
        done(error);
}

bool SimWorker::recordStep(RunRecorder& r, const Simulation& sim, const SimSample& smp, const LearnSample* learned,
                           const char* failure) {
    try {
        if (learned)
            r.iteration(*learned);
        r.step(sim, smp);
        return true;
    } catch (const std::exception& e) {
        setError(std::string(failure) + ": " + e.what());
        return false;
    }
}

void SimWorker::flushHistory(std::function<void(const std::string& path)> done) {
    send(cmd::Custom{"keep the live history", [this, done](Simulation&, LearningSession&) {
                         std::string path;
                         if (m_history) {
                             m_history->flush();
                             path = m_historyFile;
                         }
                         done(path);
                     }});
}

void SimWorker::startHistory(const ExperimentSpec& spec) {
    dropHistory();
    const auto file = std::filesystem::temp_directory_path() / ("hexafly-history-" + std::to_string(::getpid()) + "-" +
                                                                std::to_string(++m_historySerial) + ".hxrec");
    try {
        m_history = std::make_unique<RunRecorder>(
            file, *m_sim, nlohmann::json{{"experiment", "live"}, {"seed", spec.seed}}, 25.0, PartFile::Open::Fresh);
        m_historyFile = PartFile::partPathFor(file).string();
        m_historyStartS = m_sim->time();
    } catch (const std::exception& e) {
        setError(std::string("no live history (scrubbing back is unavailable): ") + e.what());
    }
}

void SimWorker::dropHistory() {
    m_history.reset();
    if (!m_historyFile.empty()) {
        std::error_code ec;
        std::filesystem::remove(m_historyFile, ec);
        m_historyFile.clear();
    }
}

}  // namespace hexafly
