#include "widgets/scene/render_thread.h"

#include <algorithm>
#include <future>
#include <memory>

#include <QCoreApplication>
#include <QMetaObject>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QPointer>
#include <QWidget>
#include <QWindow>

#include "widgets/scene/osg_renderer.h"
#include "widgets/scene/view_input.h"

namespace hexafly {

namespace {

// Blending leaves the framebuffer object's alpha below 1 under the soft shadow and the wings;
// the window has no alpha and shows the colours as drawn: so must a grab.
void opaqueAlpha(QOpenGLContext& context) {
    QOpenGLFunctions* gl = context.functions();
    gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    gl->glClearColor(0.f, 0.f, 0.f, 1.f);
    gl->glClear(GL_COLOR_BUFFER_BIT);
    gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

}  // namespace

RenderThread::RenderThread(QWindow& window, OsgRenderer& renderer, FrameLog& log)
    : m_window(window), m_r(renderer), m_log(log) {
    setObjectName("hexafly render");
}

RenderThread::~RenderThread() {
    finish();
}

void RenderThread::requestFrame() {
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_frame = true;
    }
    m_wake.notify_one();
}

void RenderThread::setGeometry(int pw, int ph, bool exposed) {
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_resized = m_resized || pw != m_pw || ph != m_ph;
        m_pw = pw;
        m_ph = ph;
        m_exposed = exposed;
        m_frame = m_frame || exposed;
    }
    m_wake.notify_one();
}

QImage RenderThread::grab() {
    if (!isRunning())
        return {};
    auto frame = std::make_shared<std::promise<QImage>>();
    std::future<QImage> done = frame->get_future();
    grabThen([frame](QImage img) { frame->set_value(std::move(img)); });
    if (done.wait_for(std::chrono::seconds(10)) != std::future_status::ready)
        return {};
    return done.get();
}

void RenderThread::grabThen(std::function<void(QImage)> done) {
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        if (!m_stop && isRunning()) {
            m_grabs.push_back(std::move(done));
            done = nullptr;
        }
    }
    if (done)
        done(QImage());
    else
        m_wake.notify_one();
}

void RenderThread::finish() {
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_one();
    wait();
}

bool RenderThread::waitForWork(Work& w) {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_wake.wait(lock, [this] { return m_stop || m_frame || !m_grabs.empty(); });
    if (m_stop)
        return false;
    w.frame = m_frame && m_exposed;
    w.resized = m_resized;
    w.pw = m_pw;
    w.ph = m_ph;
    w.grabs = std::move(m_grabs);
    m_grabs.clear();
    m_frame = m_resized = false;
    return true;
}

void RenderThread::run() {
    QOpenGLContext context;  // created here: its thread is this one
    context.setFormat(m_window.requestedFormat());
    const bool ok = context.create() && context.makeCurrent(&m_window);
    if (ok)
        m_r.realize();
    m_contextReady = ok;
    if (!ok)
        qWarning("hexafly: the 3D view's render thread got no OpenGL context, the view stays blank "
                 "(HEXAFLY_GL_VIEW=widget draws it on the interface thread)");
    Work w;
    while (waitForWork(w)) {
        if (!ok) {  // nothing to draw with; the posted changes still go (none draws)
            m_ops.runAll(m_r);
            for (auto& g : w.grabs)
                g(QImage());
            continue;
        }
        context.makeCurrent(&m_window);
        if (w.resized)
            m_r.resize(std::max(1, w.pw), std::max(1, w.ph));
        m_ops.runAll(m_r);
        for (auto& g : w.grabs) {
            QOpenGLFramebufferObject fbo(std::max(1, w.pw), std::max(1, w.ph),
                                         QOpenGLFramebufferObject::CombinedDepthStencil);
            fbo.bind();
            m_r.frame(fbo.handle());
            opaqueAlpha(context);
            g(fbo.toImage());
            fbo.release();
        }
        if (w.frame) {
            m_log.mark();
            m_r.frame(context.defaultFramebufferObject());
            context.swapBuffers(&m_window);
        }
    }
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        for (auto& g : m_grabs)
            g(QImage());
        m_grabs.clear();
    }
    if (ok)
        context.makeCurrent(&m_window);
    m_ops.runAll(m_r);  // what was still posted (and the scenes it holds) goes on this thread
    m_r.releaseScene();
    if (ok)
        context.doneCurrent();
}

namespace {

// The native child window the render thread draws on; its events (on the interface thread)
// only tell the thread what to do.
class ThreadWindowSurface final : public QWindow, public ViewSurface {
public:
    ThreadWindowSurface(OsgRenderer& r, FrameLog& log) : m_r(r), m_thread(*this, r, log) {
        setSurfaceType(QSurface::OpenGLSurface);
        setFlag(Qt::WindowDoesNotAcceptFocus);  // keyboard focus, and the shortcuts, stay with the widgets
    }
    ~ThreadWindowSurface() override { m_thread.finish(); }

    void post(Op op) override { m_thread.ops().post(std::move(op)); }
    void postLatest(int slot, Op op) override { m_thread.ops().postLatest(slot, std::move(op)); }
    void requestFrame() override { m_thread.requestFrame(); }
    QImage grabFrame() override { return m_thread.grab(); }
    void grabFrameThen(QObject* context, std::function<void(const QImage&)> done) override {
        m_thread.grabThen([context = QPointer<QObject>(context), done = std::move(done)](QImage img) {
            QMetaObject::invokeMethod(
                QCoreApplication::instance(),
                [context, done, img = std::move(img)] {
                    if (context)
                        done(img);
                },
                Qt::QueuedConnection);
        });
    }
    bool ready() const override { return m_thread.contextReady(); }
    void releaseGl() override {
        if (m_thread.isRunning())
            m_thread.finish();
        else
            m_r.releaseScene();  // never drawn: no GL objects
    }

protected:
    void exposeEvent(QExposeEvent*) override {
        geometryChanged();
        if (isExposed() && !m_started) {
            m_started = true;
            m_thread.start();
        }
    }
    void resizeEvent(QResizeEvent*) override { geometryChanged(); }
    void mousePressEvent(QMouseEvent* e) override { input(mouseOp(e, devicePixelRatio(), MouseKind::Press)); }
    void mouseReleaseEvent(QMouseEvent* e) override { input(mouseOp(e, devicePixelRatio(), MouseKind::Release)); }
    void mouseMoveEvent(QMouseEvent* e) override { input(mouseOp(e, devicePixelRatio(), MouseKind::Move)); }
    void wheelEvent(QWheelEvent* e) override { input(wheelOp(e)); }

private:
    void geometryChanged() {
        const double dpr = devicePixelRatio();
        m_thread.setGeometry(int(width() * dpr), int(height() * dpr), isExposed());
    }
    void input(Op op) {
        m_thread.ops().post(std::move(op));
        m_thread.requestFrame();
    }
    OsgRenderer& m_r;
    RenderThread m_thread;
    bool m_started = false;
};

}  // namespace

SurfaceParts makeThreadSurface(OsgRenderer& renderer, FrameLog& log, QWidget* parent) {
    auto* window = new ThreadWindowSurface(renderer, log);
    QWidget* container = QWidget::createWindowContainer(window, parent);  // takes ownership of the window
    container->setFocusPolicy(Qt::NoFocus);
    return {container, window};
}

}  // namespace hexafly
