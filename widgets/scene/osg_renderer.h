// The OSG half of the 3D view, free of any Qt surface: a single-threaded viewer drawing into
// an embedded graphics window whose context belongs to whoever calls frame() (a QOpenGLWidget
// or a QOpenGLWindow, see osg_view_surfaces.h), with an orbit camera fed by forwarded input.
// Every call that touches GL (realize, frame, releaseScene) needs that context current.
#pragma once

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

class OsgRenderer {
public:
    OsgRenderer();
    ~OsgRenderer();
    OsgRenderer(const OsgRenderer&) = delete;
    OsgRenderer& operator=(const OsgRenderer&) = delete;

    void realize();
    /// The drawable's size in device pixels.
    void resize(int pw, int ph);
    /// Draws one frame into the framebuffer object `fbo` (0: the surface's own).
    void frame(unsigned fbo);
    /// Drops the scene and the viewer's GL objects (context current), before the context goes.
    void releaseScene();

    void setSceneData(osg::Node* node);
    void setLookAtCentre(double x, double y, double z);
    void setCameraDistance(double d);
    void setHome(double ex, double ey, double ez, double cx, double cy, double cz);

    /// Input in device pixels, top-left origin; button 1 left, 2 middle, 3 right.
    void press(float x, float y, int button);
    void release(float x, float y, int button);
    void move(float x, float y);
    void scroll(bool up);

private:
    osg::ref_ptr<osgViewer::Viewer> m_viewer;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> m_window;
    osg::ref_ptr<osgGA::OrbitManipulator> m_manipulator;
};

}  // namespace hexafly
