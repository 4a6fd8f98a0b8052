#include "widgets/scene/osg_view_surfaces.h"

#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QWheelEvent>

#include "widgets/scene/osg_renderer.h"
#include "widgets/scene/view_input.h"

namespace hexafly {

namespace {

// Drawn on the interface thread into a texture Qt composes with the rest of the window.
class GlWidgetSurface final : public QOpenGLWidget, public ViewSurface {
public:
    GlWidgetSurface(OsgRenderer& r, FrameLog& log, QWidget* parent) : QOpenGLWidget(parent), m_r(r), m_log(log) {
        setFocusPolicy(Qt::StrongFocus);
        setMouseTracking(true);
    }

    void post(Op op) override { m_ops.post(std::move(op)); }
    void postLatest(int slot, Op op) override { m_ops.postLatest(slot, std::move(op)); }
    void requestFrame() override { update(); }
    bool ready() const override { return isValid(); }
    QImage grabFrame() override { return grabFramebuffer(); }
    void grabFrameThen(QObject*, std::function<void(const QImage&)> done) override { done(grabFramebuffer()); }
    void releaseGl() override {
        makeCurrent();
        m_r.releaseScene();
        doneCurrent();
    }

protected:
    void initializeGL() override { m_r.realize(); }
    void resizeGL(int w, int h) override {
        const double dpr = devicePixelRatioF();
        m_r.resize(int(w * dpr), int(h * dpr));
    }
    void paintGL() override {
        m_ops.runAll(m_r);
        m_log.mark();
        m_r.frame(defaultFramebufferObject());
    }
    void mousePressEvent(QMouseEvent* e) override { input(mouseOp(e, devicePixelRatioF(), MouseKind::Press)); }
    void mouseReleaseEvent(QMouseEvent* e) override { input(mouseOp(e, devicePixelRatioF(), MouseKind::Release)); }
    void mouseMoveEvent(QMouseEvent* e) override { input(mouseOp(e, devicePixelRatioF(), MouseKind::Move)); }
    void wheelEvent(QWheelEvent* e) override { input(wheelOp(e)); }

private:
    void input(Op op) {
        m_ops.post(std::move(op));
        update();
    }
    OsgRenderer& m_r;
    FrameLog& m_log;
    OpQueue m_ops;
};

}  // namespace

SurfaceParts makeWidgetSurface(OsgRenderer& renderer, FrameLog& log, QWidget* parent) {
    auto* widget = new GlWidgetSurface(renderer, log, parent);
    return {widget, widget};
}

}  // namespace hexafly
