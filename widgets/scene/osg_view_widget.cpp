#include "widgets/scene/osg_view_widget.h"

#include <QOpenGLContext>
#include <QPainter>
#include <QVBoxLayout>
#include <osg/Node>

#include "widgets/scene/osg_renderer.h"
#include "widgets/scene/osg_view_surfaces.h"

namespace hexafly {

OsgViewWidget::Surface OsgViewWidget::defaultSurface() {
    if (qEnvironmentVariable("HEXAFLY_GL_VIEW") == "widget" || !QOpenGLContext::supportsThreadedOpenGL())
        return Surface::Widget;
    return Surface::Thread;
}

OsgViewWidget::OsgViewWidget(QWidget* parent, Surface surface)
    : QWidget(parent), m_renderer(std::make_unique<OsgRenderer>()), m_log(std::make_unique<FrameLog>()),
      m_surfaceKind(surface) {
    const SurfaceParts parts = surface == Surface::Thread ? makeThreadSurface(*m_renderer, *m_log, this)
                                                          : makeWidgetSurface(*m_renderer, *m_log, this);
    m_surface = parts.surface;
    m_surfaceWidget = parts.widget;
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(parts.widget);
    setMinimumSize(320, 240);
}

OsgViewWidget::~OsgViewWidget() {
    m_surface->releaseGl();  // with the context current (the render thread ends here)
    delete m_surfaceWidget;  // before the renderer and the frame log it refers to
}

void OsgViewWidget::setSceneData(osg::Node* node) {
    osg::ref_ptr<osg::Node> held(node);
    m_surface->post([held](OsgRenderer& r) { r.setSceneData(held.get()); });
}

void OsgViewWidget::post(std::function<void()> op) {
    m_surface->post([op = std::move(op)](OsgRenderer&) { op(); });
}

void OsgViewWidget::postLatest(std::function<void()> op) {
    m_surface->postLatest(ViewSurface::kStateSlot, [op = std::move(op)](OsgRenderer&) { op(); });
}

void OsgViewWidget::setLookAtCentre(double x, double y, double z) {
    m_surface->postLatest(ViewSurface::kCameraSlot, [x, y, z](OsgRenderer& r) { r.setLookAtCentre(x, y, z); });
}

void OsgViewWidget::setCameraDistance(double d) {
    m_surface->post([d](OsgRenderer& r) { r.setCameraDistance(d); });
}

void OsgViewWidget::setHome(double ex, double ey, double ez, double cx, double cy, double cz) {
    m_surface->post([=](OsgRenderer& r) { r.setHome(ex, ey, ez, cx, cy, cz); });
}

void OsgViewWidget::requestFrame() {
    m_surface->requestFrame();
}

QImage OsgViewWidget::grabFrame() {
    return m_surface->grabFrame();
}

void OsgViewWidget::grabFrameThen(QObject* context, std::function<void(const QImage&)> done) {
    m_surface->grabFrameThen(context, std::move(done));
}

bool OsgViewWidget::glReady() const {
    return m_surface->ready();
}

std::vector<double> OsgViewWidget::frameTimesMs() const {
    return m_log->times();
}

std::uint64_t OsgViewWidget::framesDrawn() const {
    return m_log->count();
}

QImage grabWithView(QWidget& window, OsgViewWidget* view) {
    QImage shot = window.grab().toImage();
    if (!view || !view->isVisible() || view->surface() != OsgViewWidget::Surface::Thread)
        return shot;  // a QOpenGLWidget is in grab() already
    const QImage frame = view->grabFrame();
    if (frame.isNull())
        return shot;
    QPainter p(&shot);
    p.drawImage(QRect(view->mapTo(&window, QPoint(0, 0)), view->size()), frame);
    return shot;
}

}  // namespace hexafly
