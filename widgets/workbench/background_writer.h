// Writes files on its own thread, one after another, so that encoding (PNG, CSV) and disk
// writes never hold up the interface: the interface thread hands over how to make a file's
// bytes and hears back, on its own thread, when the file is in place or why it is not.
#pragma once

#include <QByteArray>
#include <QPointer>
#include <QString>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

class QObject;

namespace hexafly {

class BackgroundWriter {
public:
    BackgroundWriter();
    /// Finishes what is queued, then stops.
    ~BackgroundWriter();
    BackgroundWriter(const BackgroundWriter&) = delete;
    BackgroundWriter& operator=(const BackgroundWriter&) = delete;

    /// bytes runs on the writer's thread; what it returns goes to file atomically (a failure
    /// keeps the previous file). done(error) runs on context's thread (error empty: written),
    /// unless context is gone by then.
    void write(const QString& file, std::function<QByteArray()> bytes, QObject* context,
               std::function<void(const QString& error)> done);
    /// Files queued or being written.
    std::size_t pending();
    /// Blocks until everything queued so far is written (closing, tests).
    void waitIdle();

private:
    struct Job {
        QString file;
        std::function<QByteArray()> bytes;
        QPointer<QObject> context;
        std::function<void(const QString&)> done;
    };
    void run();
    std::mutex m_mutex;
    std::condition_variable m_wake, m_idle;
    std::deque<Job> m_jobs;
    bool m_busy = false, m_stop = false;
    std::thread m_thread;
};

}  // namespace hexafly
