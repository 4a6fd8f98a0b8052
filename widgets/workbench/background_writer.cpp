#include "workbench/background_writer.h"

#include <QCoreApplication>
#include <QMetaObject>

#include "plots/figure_export.h"

namespace hexafly {

BackgroundWriter::BackgroundWriter() : m_thread([this] { run(); }) {}

BackgroundWriter::~BackgroundWriter() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    m_thread.join();
}

void BackgroundWriter::write(const QString& file, std::function<QByteArray()> bytes, QObject* context,
                             std::function<void(const QString&)> done) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_jobs.push_back({file, std::move(bytes), context, std::move(done)});
    }
    m_wake.notify_all();
}

std::size_t BackgroundWriter::pending() {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_jobs.size() + (m_busy ? 1 : 0);
}

void BackgroundWriter::waitIdle() {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_idle.wait(lock, [this] { return m_jobs.empty() && !m_busy; });
}

void BackgroundWriter::run() {
    for (;;) {
        Job job;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait(lock, [this] { return m_stop || !m_jobs.empty(); });
            if (m_jobs.empty())
                return;  // stopping, nothing left
            job = std::move(m_jobs.front());
            m_jobs.pop_front();
            m_busy = true;
        }
        QString error;
        try {
            writeFileAtomically(job.file, job.bytes());
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        } catch (...) {
            error = job.file + ": the file could not be made";
        }
        if (job.done)  // delivered through the application object: context may be going away
            QMetaObject::invokeMethod(
                QCoreApplication::instance(),
                [context = job.context, done = std::move(job.done), error] {
                    if (context)
                        done(error);
                },
                Qt::QueuedConnection);
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_busy = false;
        }
        m_idle.notify_all();
    }
}

}  // namespace hexafly
