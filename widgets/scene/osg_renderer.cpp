#include "widgets/scene/osg_renderer.h"

#include <algorithm>

#include <osg/Camera>
#include <osgGA/OrbitManipulator>
#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

namespace hexafly {

OsgRenderer::OsgRenderer() {
    m_viewer = new osgViewer::Viewer;
    m_window = new osgViewer::GraphicsWindowEmbedded(0, 0, 320, 240);
    osg::Camera* cam = m_viewer->getCamera();
    cam->setGraphicsContext(m_window.get());
    cam->setClearColor(osg::Vec4(0.93f, 0.94f, 0.96f, 1.0f));
    cam->setViewport(0, 0, 320, 240);
    cam->setProjectionMatrixAsPerspective(35.0, 320.0 / 240.0, 0.1, 1000.0);
    m_viewer->setThreadingModel(osgViewer::Viewer::SingleThreaded);
    m_viewer->setKeyEventSetsDone(0);
    m_viewer->setReleaseContextAtEndOfFrameHint(false);
    m_manipulator = new osgGA::OrbitManipulator;
    m_manipulator->setAllowThrow(false);
    m_viewer->setCameraManipulator(m_manipulator.get());
}

OsgRenderer::~OsgRenderer() = default;

void OsgRenderer::realize() {
    m_viewer->realize();
}

void OsgRenderer::resize(int pw, int ph) {
    m_window->resized(0, 0, pw, ph);
    m_window->getEventQueue()->windowResize(0, 0, pw, ph);
    m_viewer->getCamera()->setViewport(0, 0, pw, ph);
    m_viewer->getCamera()->setProjectionMatrixAsPerspective(35.0, double(pw) / std::max(1, ph), 0.1, 1000.0);
}

void OsgRenderer::frame(unsigned fbo) {
    if (!m_viewer)
        return;
    // The default FBO changes on resize and reparenting, and a grab draws into its own: every frame.
    m_window->setDefaultFboId(fbo);
    m_viewer->frame();
}

void OsgRenderer::releaseScene() {
    if (!m_viewer)
        return;
    m_viewer->setSceneData(nullptr);
    m_viewer = nullptr;
}

void OsgRenderer::setSceneData(osg::Node* node) {
    if (!m_viewer)
        return;
    m_viewer->setSceneData(node);
    m_manipulator->home(0.0);
}

void OsgRenderer::setLookAtCentre(double x, double y, double z) {
    m_manipulator->setCenter(osg::Vec3d(x, y, z));
}

void OsgRenderer::setCameraDistance(double d) {
    m_manipulator->setDistance(d);
}

void OsgRenderer::setHome(double ex, double ey, double ez, double cx, double cy, double cz) {
    m_manipulator->setHomePosition(osg::Vec3d(ex, ey, ez), osg::Vec3d(cx, cy, cz), osg::Vec3d(0, 0, 1));
    m_manipulator->home(0.0);
}

void OsgRenderer::press(float x, float y, int button) {
    m_window->getEventQueue()->mouseButtonPress(x, y, button);
}

void OsgRenderer::release(float x, float y, int button) {
    m_window->getEventQueue()->mouseButtonRelease(x, y, button);
}

void OsgRenderer::move(float x, float y) {
    m_window->getEventQueue()->mouseMotion(x, y);
}

void OsgRenderer::scroll(bool up) {
    m_window->getEventQueue()->mouseScroll(up ? osgGA::GUIEventAdapter::SCROLL_UP
                                              : osgGA::GUIEventAdapter::SCROLL_DOWN);
}

}  // namespace hexafly
