#include "scene/osg_view_widget.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>
#include <osg/Camera>
#include <osgGA/OrbitManipulator>
#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

namespace hexafly {

namespace {
int osgButton(Qt::MouseButton b) {
    switch (b) {
    case Qt::LeftButton: return 1;
    case Qt::MiddleButton: return 2;
    case Qt::RightButton: return 3;
    default: return 0;
    }
}
}  // namespace

OsgViewWidget::OsgViewWidget(QWidget* parent) : QOpenGLWidget(parent) {
    m_viewer = new osgViewer::Viewer;
    m_window = new osgViewer::GraphicsWindowEmbedded(0, 0, width(), height());
    osg::Camera* cam = m_viewer->getCamera();
    cam->setGraphicsContext(m_window.get());
    cam->setClearColor(osg::Vec4(0.93f, 0.94f, 0.96f, 1.0f));
    cam->setViewport(0, 0, width(), height());
    cam->setProjectionMatrixAsPerspective(35.0, 1.5, 0.1, 1000.0);
    m_viewer->setThreadingModel(osgViewer::Viewer::SingleThreaded);
    m_viewer->setKeyEventSetsDone(0);
    m_viewer->setReleaseContextAtEndOfFrameHint(false);
    m_manipulator = new osgGA::OrbitManipulator;
    m_manipulator->setAllowThrow(false);
    m_viewer->setCameraManipulator(m_manipulator.get());
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(320, 240);
}

OsgViewWidget::~OsgViewWidget() {
    makeCurrent();
    m_viewer->setSceneData(nullptr);
    m_viewer = nullptr;
    doneCurrent();
}

void OsgViewWidget::setSceneData(osg::Node* node) {
    m_viewer->setSceneData(node);
    m_manipulator->home(0.0);
}

void OsgViewWidget::setLookAtCentre(double x, double y, double z) {
    m_manipulator->setCenter(osg::Vec3d(x, y, z));
}

void OsgViewWidget::setCameraDistance(double d) {
    m_manipulator->setDistance(d);
}

void OsgViewWidget::setHome(double ex, double ey, double ez, double cx, double cy, double cz) {
    m_manipulator->setHomePosition(osg::Vec3d(ex, ey, ez), osg::Vec3d(cx, cy, cz), osg::Vec3d(0, 0, 1));
    m_manipulator->home(0.0);
}

void OsgViewWidget::initializeGL() {
    m_viewer->realize();
    m_glReady = context() && context()->isValid();
}

void OsgViewWidget::resizeGL(int w, int h) {
    const double dpr = devicePixelRatioF();
    const int pw = int(w * dpr), ph = int(h * dpr);
    m_window->resized(0, 0, pw, ph);
    m_window->getEventQueue()->windowResize(0, 0, pw, ph);
    m_viewer->getCamera()->setViewport(0, 0, pw, ph);
    m_viewer->getCamera()->setProjectionMatrixAsPerspective(35.0, double(pw) / std::max(1, ph), 0.1, 1000.0);
}

void OsgViewWidget::paintGL() {
    if (m_frameCallback)
        m_frameCallback();
    // The default FBO changes on resize and reparenting: tell OSG every frame.
    m_window->setDefaultFboId(defaultFramebufferObject());
    m_viewer->frame();
}

void OsgViewWidget::mousePressEvent(QMouseEvent* e) {
    const double dpr = devicePixelRatioF();
    m_window->getEventQueue()->mouseButtonPress(float(e->x() * dpr), float(e->y() * dpr), osgButton(e->button()));
    update();
}

void OsgViewWidget::mouseReleaseEvent(QMouseEvent* e) {
    const double dpr = devicePixelRatioF();
    m_window->getEventQueue()->mouseButtonRelease(float(e->x() * dpr), float(e->y() * dpr), osgButton(e->button()));
    update();
}

void OsgViewWidget::mouseMoveEvent(QMouseEvent* e) {
    const double dpr = devicePixelRatioF();
    m_window->getEventQueue()->mouseMotion(float(e->x() * dpr), float(e->y() * dpr));
    update();
}

void OsgViewWidget::wheelEvent(QWheelEvent* e) {
    m_window->getEventQueue()->mouseScroll(e->angleDelta().y() > 0 ? osgGA::GUIEventAdapter::SCROLL_UP
                                                                   : osgGA::GUIEventAdapter::SCROLL_DOWN);
    update();
}

}  // namespace hexafly
