// The 3D view's render thread (internal to the scene module): it owns the OpenGL context,
// makes it current on the view's native window and draws there, so the interface thread
// never waits for OpenGL. What the interface thread wants drawn reaches it as operations
// (OpQueue); a frame is drawn when asked for, the requests in between coalesce; a grab is a
// frame drawn into a framebuffer object of its own and handed back.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <vector>

#include <QThread>

#include "widgets/scene/osg_view_surfaces.h"

class QWindow;

namespace hexafly {

class RenderThread final : public QThread {
public:
    RenderThread(QWindow& window, OsgRenderer& renderer, FrameLog& log);
    ~RenderThread() override;

    OpQueue& ops() { return m_ops; }
    void requestFrame();
    /// The drawable's size in device pixels and whether the window is on screen (from the
    /// window's events, on the interface thread).
    void setGeometry(int pw, int ph, bool exposed);
    /// Blocks until the render thread has drawn a frame into its own buffer (null image if
    /// it could not: no context, or nothing within 10 s).
    QImage grab();
    /// The same without waiting: `done` gets the frame on the render thread (a null image
    /// if none could be drawn, or the thread ends first).
    void grabThen(std::function<void(QImage)> done);
    /// Ends the thread after releasing the renderer's GL objects.
    void finish();
    bool contextReady() const { return m_contextReady.load(); }

protected:
    void run() override;

private:
    struct Work {
        bool frame = false;
        bool resized = false;
        int pw = 0, ph = 0;
        std::vector<std::function<void(QImage)>> grabs;
    };
    bool waitForWork(Work& w);

    QWindow& m_window;
    OsgRenderer& m_r;
    FrameLog& m_log;
    OpQueue m_ops;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_frame = false, m_stop = false, m_resized = false, m_exposed = false;
    int m_pw = 0, m_ph = 0;
    std::vector<std::function<void(QImage)>> m_grabs;
    std::atomic<bool> m_contextReady{false};
};

}  // namespace hexafly
