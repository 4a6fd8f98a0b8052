// OpenSceneGraph inside a QOpenGLWidget (Debian ships no osgQt): an embedded graphics window
// whose context is Qt's, a single-threaded viewer driven from paintGL, and Qt input events
// forwarded to OSG's event queue (orbit camera: left drag rotates, right/wheel zooms, middle pans).
#pragma once

#include <QOpenGLWidget>
#include <functional>
#include <osg/ref_ptr>

namespace osg {
class Node;
}
namespace osgViewer {
class Viewer;
class GraphicsWindowEmbedded;
}  // namespace osgViewer
namespace osgGA {
class OrbitManipulator;
}

namespace hexafly {

class OsgViewWidget : public QOpenGLWidget {
public:
    explicit OsgViewWidget(QWidget* parent = nullptr);
    ~OsgViewWidget() override;

    void setSceneData(osg::Node* node);
    /// Called at the start of every frame, in the GUI thread, before OSG draws: update the scene here.
    void setFrameCallback(std::function<void()> f) { m_frameCallback = std::move(f); }
    /// Looks at a point from the current direction (camera follow).
    void setLookAtCentre(double x, double y, double z);
    void setCameraDistance(double d);
    /// Home view: eye and centre in world coordinates, z up.
    void setHome(double ex, double ey, double ez, double cx, double cy, double cz);
    bool glReady() const { return m_glReady; }

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;

private:
    osg::ref_ptr<osgViewer::Viewer> m_viewer;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> m_window;
    osg::ref_ptr<osgGA::OrbitManipulator> m_manipulator;
    std::function<void()> m_frameCallback;
    bool m_glReady = false;
};

}  // namespace hexafly
