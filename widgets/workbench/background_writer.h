// Writes files on its own thread, one after another, so that encoding (PNG, CSV) and disk
// writes never hold up the interface: the interface thread hands over how to make a file's
// bytes and hears back, on its own thread, when the file is in place or why it is not.
#pragma once

#include <functional>

#include <QByteArray>
#include <QString>

#include "widgets/workbench/work_thread.h"

class QObject;

namespace hexafly {

class BackgroundWriter {
public:
    /// On destruction, finishes what is queued, then stops.
    BackgroundWriter() : m_thread(true) {}

    /// bytes runs on the writer's thread; what it returns goes to file atomically (a failure
    /// keeps the previous file). done(error) runs on context's thread (error empty: written),
    /// unless context is gone by then.
    void write(const QString& file, std::function<QByteArray()> bytes, QObject* context,
               std::function<void(const QString& error)> done);
    /// Files queued or being written.
    std::size_t pending() { return m_thread.pending(); }
    /// Blocks until everything queued so far is written (closing, tests).
    void waitIdle() { m_thread.waitIdle(); }

private:
    WorkThread m_thread;
};

}  // namespace hexafly
