// One thread that runs jobs one after another, off the interface thread, and hands each job's
// answer back to the interface thread: the BackgroundWriter's and BackgroundReader's engine.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

#include <QPointer>

class QObject;

namespace hexafly {

class WorkThread {
public:
    /// A job runs on the thread and returns what to run on the interface thread afterwards
    /// (empty: nothing), which runs only while its context still exists.
    using Job = std::function<std::function<void()>()>;
    /// finishQueued: on destruction, run what is queued (files to write) or drop it (reads
    /// nobody waits for any more); the job under way always finishes.
    explicit WorkThread(bool finishQueued);
    ~WorkThread();
    WorkThread(const WorkThread&) = delete;
    WorkThread& operator=(const WorkThread&) = delete;

    void enqueue(QObject* context, Job job);
    /// Jobs queued or under way.
    std::size_t pending();
    /// Blocks until everything queued so far has run (its answers still wait for the
    /// interface thread's event loop).
    void waitIdle();

private:
    void run();
    const bool m_finishQueued;
    std::mutex m_mutex;
    std::condition_variable m_wake, m_idle;
    std::deque<std::pair<QPointer<QObject>, Job>> m_jobs;
    bool m_busy = false, m_stop = false;
    std::thread m_thread;
};

}  // namespace hexafly
