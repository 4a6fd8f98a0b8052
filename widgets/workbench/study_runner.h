// A study started from the workbench (Simulation ▸ Run study…), run as `hexafly --headless
// study` runs it (lab/studies/study.h: the same definition, folder, files and resume), on a
// thread of its own so that the window stays responsive. Progress and the end are delivered on
// the interface thread; cancelling stops the runs where they are and leaves the folder for
// `hexafly --headless --resume DIR`.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include <QPointer>

#include "lab/studies/study.h"

class QObject;

namespace hexafly {

class FolderLock;

class StudyRunner {
public:
    struct Status {
        int done = 0, total = 0;
        double elapsedS = 0;
        /// Seconds left at the pace so far (negative before the first run ends).
        double remainingS() const { return done > 0 ? elapsedS * double(total - done) / double(done) : -1.0; }
    };
    /// Replies run on context's thread while context lives.
    explicit StudyRunner(QObject* context);
    ~StudyRunner();  ///< cancels a study under way and waits for it to stop
    StudyRunner(const StudyRunner&) = delete;
    StudyRunner& operator=(const StudyRunner&) = delete;

    /// Claims dir as the command line claims its --out (lab/result_folder.h: a folder holding
    /// results is refused with ResultFolderError) and starts the study. Throws std::logic_error
    /// while one is under way.
    void start(const StudyDefinition& def, const std::filesystem::path& dir, int threads);
    void cancel();
    bool running() const { return m_running.load(); }
    const std::filesystem::path& folder() const { return m_folder; }

    std::function<void(const Status&)> onProgress;
    /// error empty: finished (study.csv written); cancelled: stopped by cancel(), resumable.
    std::function<void(const std::string& error, bool cancelled)> onFinished;

private:
    void post(std::function<void()> f);

    QPointer<QObject> m_context;
    std::thread m_thread;
    std::atomic<bool> m_cancel{false};
    std::atomic<bool> m_running{false};
    std::filesystem::path m_folder;
};

}  // namespace hexafly
