#include "widgets/workbench/work_thread.h"

#include <QCoreApplication>
#include <QMetaObject>

namespace hexafly {

WorkThread::WorkThread(bool finishQueued) : m_finishQueued(finishQueued), m_thread([this] { run(); }) {}

WorkThread::~WorkThread() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
        if (!m_finishQueued)
            m_jobs.clear();
    }
    m_wake.notify_all();
    m_thread.join();
}

void WorkThread::enqueue(QObject* context, Job job) {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_jobs.emplace_back(QPointer<QObject>(context), std::move(job));
    }
    m_wake.notify_all();
}

std::size_t WorkThread::pending() {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_jobs.size() + (m_busy ? 1 : 0);
}

void WorkThread::waitIdle() {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_idle.wait(lock, [this] { return m_jobs.empty() && !m_busy; });
}

void WorkThread::run() {
    for (;;) {
        std::pair<QPointer<QObject>, Job> job;
        {
            std::unique_lock<std::mutex> lock(m_mutex);
            m_wake.wait(lock, [this] { return m_stop || !m_jobs.empty(); });
            if (m_jobs.empty())
                return;  // stopping, nothing left
            job = std::move(m_jobs.front());
            m_jobs.pop_front();
            m_busy = true;
        }
        std::function<void()> answer = job.second();  // (jobs catch what their work throws)
        if (answer)  // delivered through the application object: the context may be going away
            QMetaObject::invokeMethod(
                QCoreApplication::instance(),
                [context = job.first, answer = std::move(answer)] {
                    if (context)
                        answer();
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
