// The workbench's 3D view: OpenSceneGraph (Debian ships no osgQt) drawn by an OsgRenderer on
// one of two Qt surfaces (osg_view_surfaces.h): by default a native child window drawn by a
// render thread, so the interface thread does no OpenGL; HEXAFLY_GL_VIEW=widget draws into a
// QOpenGLWidget on the interface thread instead. Orbit camera: left drag rotates, right drag
// or wheel zooms, middle drag pans.
//
// The scene graph belongs to the thread that draws: build a scene anywhere, but once it is
// shown, change it only through post() / postLatest().
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <QImage>
#include <QWidget>

namespace osg {
class Node;
}

namespace hexafly {

class FrameLog;
class OsgRenderer;
class ViewSurface;

class OsgViewWidget : public QWidget {
public:
    enum class Surface { Thread, Widget };
    /// Thread, unless the environment says HEXAFLY_GL_VIEW=widget or OpenGL cannot be used
    /// from a second thread here.
    static Surface defaultSurface();

    explicit OsgViewWidget(QWidget* parent = nullptr, Surface surface = defaultSurface());
    ~OsgViewWidget() override;

    /// Shows a scene (its nodes are the drawing thread's from here on) and homes the camera.
    void setSceneData(osg::Node* node);
    /// Runs `op` before the next frame, on the thread that draws, in posting order.
    void post(std::function<void()> op);
    /// The same for the scene's state: only the latest one still waiting runs.
    void postLatest(std::function<void()> op);
    /// Looks at a point from the current direction (camera follow).
    void setLookAtCentre(double x, double y, double z);
    void setCameraDistance(double d);
    /// Home view: eye and centre in world coordinates, z up.
    void setHome(double ex, double ey, double ez, double cx, double cy, double cz);

    /// Schedules a frame.
    void requestFrame();
    /// Draws a frame now and returns it, in device pixels (null before the view was first
    /// shown); waits for the render thread's frame.
    QImage grabFrame();
    /// The same without waiting for the render thread: `done` gets the frame on the interface
    /// thread later, unless `context` has gone by then.
    void grabFrameThen(QObject* context, std::function<void(const QImage&)> done);
    bool glReady() const;
    Surface surface() const { return m_surfaceKind; }
    /// When each frame was drawn, ms since the view was made (the first FrameLog::kCapacity).
    std::vector<double> frameTimesMs() const;
    /// Frames drawn since the view was made.
    std::uint64_t framesDrawn() const;

private:
    std::unique_ptr<OsgRenderer> m_renderer;
    std::unique_ptr<FrameLog> m_log;
    ViewSurface* m_surface = nullptr;  // the surface widget itself, or (Thread) the window it contains
    QWidget* m_surfaceWidget = nullptr;
    Surface m_surfaceKind;
};

/// The window as a user sees it: QWidget::grab() with the 3D view's frame drawn where the view
/// is (grab() alone leaves a native child window blank).
QImage grabWithView(QWidget& window, OsgViewWidget* view);

}  // namespace hexafly
