// Reads files on its own thread, one after another, so that parsing a large one (a 1500-s
// learn run's recording: about half a second) never holds up the interface: the interface
// thread hands over how to read it and hears back, on its own thread, with what was read or
// why nothing was.
#pragma once

#include <exception>
#include <functional>
#include <memory>

#include <QString>

#include "widgets/workbench/work_thread.h"

class QObject;

namespace hexafly {

class BackgroundReader {
public:
    /// On destruction, finishes the read under way and drops what is queued.
    BackgroundReader() : m_thread(false) {}

    /// work runs on the reader's thread; done(value, error) runs on the interface thread,
    /// unless context is gone by then: value is what work returned, or null with error saying
    /// why (the exception's message).
    template <class T>
    void read(std::function<T()> work, QObject* context,
              std::function<void(std::shared_ptr<T> value, const QString& error)> done) {
        m_thread.enqueue(context, [work = std::move(work), done = std::move(done)]() -> std::function<void()> {
            std::shared_ptr<T> value;
            QString error;
            try {
                value = std::make_shared<T>(work());
            } catch (const std::exception& e) {
                error = QString::fromStdString(e.what());
            } catch (...) {
                error = "the file could not be read";
            }
            return [done, value, error] { done(value, error); };
        });
    }
    /// Reads queued or under way.
    std::size_t pending() { return m_thread.pending(); }
    /// Blocks until everything queued so far is read (tests); the answers still wait for the
    /// interface thread's event loop.
    void waitIdle() { m_thread.waitIdle(); }

private:
    WorkThread m_thread;
};

}  // namespace hexafly
