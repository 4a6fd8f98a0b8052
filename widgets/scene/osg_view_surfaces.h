// The Qt surfaces the 3D view can draw on (internal to osg_view_widget.cpp):
// - Thread: a native child window (a QWindow in a window container) drawn by a render
//   thread of its own (scene/render_thread.h), so the interface thread does no OpenGL at all:
//   on a software renderer (Mesa's llvmpipe) a frame costs it 25-100 ms otherwise;
// - Widget: a QOpenGLWidget drawn on the interface thread, a texture Qt composes with the
//   whole window through OpenGL on every repaint (HEXAFLY_GL_VIEW=widget).
// Whichever it is, everything that touches the scene graph or the camera is an operation
// posted to the surface, run before the next frame on the thread that draws.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

#include <QElapsedTimer>
#include <QImage>

class QObject;
class QWidget;

namespace hexafly {

class OsgRenderer;

/// When each frame was drawn (ms since the view was made; the first kCapacity frames) and how
/// many were drawn in all: filled by whichever thread draws.
class FrameLog {
public:
    static constexpr std::size_t kCapacity = 100000;
    FrameLog() { m_clock.start(); }
    void mark() {
        const std::lock_guard<std::mutex> lock(m_mutex);
        ++m_count;
        if (m_ms.size() < kCapacity)
            m_ms.push_back(double(m_clock.nsecsElapsed()) * 1e-6);
    }
    std::vector<double> times() const {
        const std::lock_guard<std::mutex> lock(m_mutex);
        return m_ms;
    }
    std::uint64_t count() const {
        const std::lock_guard<std::mutex> lock(m_mutex);
        return m_count;
    }

private:
    mutable std::mutex m_mutex;
    QElapsedTimer m_clock;
    std::vector<double> m_ms;
    std::uint64_t m_count = 0;
};

class ViewSurface {
public:
    using Op = std::function<void(OsgRenderer&)>;
    virtual ~ViewSurface() = default;
    /// Runs before the next frame, in posting order.
    virtual void post(Op op) = 0;
    /// Runs before the next frame, after the posted operations; replaces the one still
    /// waiting in the same slot (kStateSlot: the scene's state, kCameraSlot: camera follow).
    virtual void postLatest(int slot, Op op) = 0;
    static constexpr int kStateSlot = 0, kCameraSlot = 1, kSlots = 2;
    /// Schedules a frame.
    virtual void requestFrame() = 0;
    /// Draws a frame now and returns it (a null image before the surface was first shown).
    virtual QImage grabFrame() = 0;
    /// Hands a frame to `done` on the interface thread, unless `context` is gone by then;
    /// the interface thread does not wait for it (the widget surface draws it at once).
    virtual void grabFrameThen(QObject* context, std::function<void(const QImage&)> done) = 0;
    virtual bool ready() const = 0;
    /// Releases the renderer's GL objects with the surface's context current (the render
    /// thread, if any, ends here).
    virtual void releaseGl() = 0;
};

struct SurfaceParts {
    QWidget* widget = nullptr;  ///< what goes into the layout (owned by its Qt parent)
    ViewSurface* surface = nullptr;
};

SurfaceParts makeThreadSurface(OsgRenderer& renderer, FrameLog& log, QWidget* parent);
SurfaceParts makeWidgetSurface(OsgRenderer& renderer, FrameLog& log, QWidget* parent);

/// The posted operations and the latest one, drained by the thread that draws.
class OpQueue {
public:
    void post(ViewSurface::Op op) {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_ops.push_back(std::move(op));
    }
    void postLatest(int slot, ViewSurface::Op op) {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_latest.at(std::size_t(slot)) = std::move(op);
    }
    void runAll(OsgRenderer& r) {
        std::vector<ViewSurface::Op> ops;
        std::array<ViewSurface::Op, ViewSurface::kSlots> latest;
        {
            const std::lock_guard<std::mutex> lock(m_mutex);
            ops.swap(m_ops);
            latest.swap(m_latest);
        }
        for (auto& op : ops)
            op(r);
        for (auto& op : latest)
            if (op)
                op(r);
    }

private:
    std::mutex m_mutex;
    std::vector<ViewSurface::Op> m_ops;
    std::array<ViewSurface::Op, ViewSurface::kSlots> m_latest;
};

}  // namespace hexafly
