// Tests for widgets/scene under a real X server with OpenGL (xvfb-run; label "gl"): the
// window's 3D view shows the robot on both surfaces (the render thread's native window and
// the QOpenGLWidget), the render thread draws without the interface thread, and the docks
// are there.
#include <QAction>
#include <QDockWidget>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include "lab/runners/learning_experiments.h"
#include "widgets/scene/osg_view_widget.h"
#include "widgets/scene/robot_scene.h"
#include "widgets/workbench/main_window.h"
#include "widgets/workbench/plot_docks.h"
#include "widgets/workbench/video_recorder.h"
#include "widgets/workbench/background_writer.h"

using namespace hexafly;

class TstGlView : public QObject {
    Q_OBJECT
    static bool haveGl() {
        QOpenGLContext probe;
        QOffscreenSurface surface;
        surface.create();
        const bool ok = probe.create() && probe.makeCurrent(&surface);
        if (ok)
            probe.doneCurrent();
        return ok;
    }
    // The robot's brown body: pixels clearly red-dominant, unlike the grey floor and sky.
    static int robotPixels(const QImage& img) {
        int robot = 0;
        for (int y = 0; y < img.height(); y += 2)
            for (int x = 0; x < img.width(); x += 2) {
                const QColor c = img.pixelColor(x, y);
                if (c.red() > c.blue() + 40 && c.red() > 80)
                    ++robot;
            }
        return robot;
    }
    // Shown and walking for 1.5 s, the view's frame holds the robot.
    static bool showsTheRobot(MainWindow& w) {
        if (!QTest::qWaitForWindowExposed(&w))
            return false;
        QTest::qWait(1500);
        w.refresh();
        const QImage img = w.view()->grabFrame();
        const int robot = img.isNull() ? 0 : robotPixels(img);
        if (robot <= 200)
            qWarning("robot pixels: %d", robot);
        return robot > 200;
    }
    static std::unique_ptr<MainWindow> openWindow() {
        auto w = std::make_unique<MainWindow>(learningSimulationConfig(), 1, true);
        w->resize(1280, 800);
        w->show();
        return w;
    }
private Q_SLOTS:
    void viewShowsTheRobot() {
        if (!haveGl())
            QSKIP("no OpenGL context (run under xvfb-run)");
        const auto window = openWindow();
        MainWindow& w = *window;
        QVERIFY(showsTheRobot(w));
        // The controls, the parameters, eight plots, and Compare (replay only).
        QCOMPARE(w.findChildren<QDockWidget*>().size(), 11);
        grabWithView(w, w.view()).save(QDir::temp().filePath("hexafly-tst-gl-window.png"));
        // Video recording: frames of the 3D view (PNG sequence without ffmpeg).
        QTemporaryDir dir;
        w.video().start(dir.path());
        QTest::qWait(600);
        const int frames = w.video().stop();
        w.writer().waitIdle();  // the PNG frames are written off the interface thread
        QVERIFY2(frames >= 5, qPrintable(QString("frames: %1").arg(frames)));
        const int files = QDir(dir.path()).entryList({"*.png", "*.mp4"}, QDir::Files).size();
        QVERIFY(files >= 1);
    }

    // The widget surface (HEXAFLY_GL_VIEW=widget) draws the robot as the render thread's does.
    void theWidgetSurfaceDrawsTheRobotToo() {
        if (!haveGl())
            QSKIP("no OpenGL context (run under xvfb-run)");
        qputenv("HEXAFLY_GL_VIEW", "widget");
        const auto window = openWindow();
        qunsetenv("HEXAFLY_GL_VIEW");
        MainWindow& w = *window;
        QCOMPARE(w.view()->surface(), OsgViewWidget::Surface::Widget);
        QVERIFY(showsTheRobot(w));
    }

    // With the render thread, frames are drawn while the interface thread runs no event loop
    // at all (the widget surface draws only from it).
    void theRenderThreadDrawsWhileTheInterfaceThreadIsBusy() {
        if (!haveGl())
            QSKIP("no OpenGL context (run under xvfb-run)");
        const auto window = openWindow();
        MainWindow& w = *window;
        if (w.view()->surface() != OsgViewWidget::Surface::Thread)
            QSKIP("OpenGL cannot be used from a second thread here");
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::qWait(1000);
        QVERIFY(w.view()->glReady());
        const std::size_t before = w.frameTimesMs().size();
        QElapsedTimer busy;
        busy.start();
        while (busy.elapsed() < 1000) {  // no event is delivered here
            w.view()->requestFrame();
            QThread::msleep(20);
        }
        const std::size_t drawn = w.frameTimesMs().size() - before;
        QVERIFY2(drawn >= 5, qPrintable(QString("frames drawn in 1 s without an event loop: %1").arg(drawn)));
    }

    // Each overlay toggles something drawn: the head rays (green), the support polygon and
    // centre of mass (yellow), the thorax's trail (blue); the fly's look and the plain shapes
    // both draw the robot.
    void overlaysToggle() {
        if (!haveGl())
            QSKIP("no OpenGL context (run under xvfb-run)");
        const auto window = openWindow();
        MainWindow& w = *window;
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::qWait(2500);  // walking: the trail has length
        w.worker().setPaused(true);
        QTest::qWait(200);
        auto count = [&](const std::function<bool(const QColor&)>& is) {
            w.refresh();
            w.view()->requestFrame();
            QTest::qWait(150);
            const QImage img = w.view()->grabFrame();
            int n = 0;
            for (int y = 0; y < img.height(); y += 2)
                for (int x = 0; x < img.width(); x += 2)
                    n += is(img.pixelColor(x, y)) ? 1 : 0;
            return n;
        };
        auto green = [](const QColor& c) { return c.green() > c.red() + 60 && c.green() > c.blue() + 60; };
        auto yellow = [](const QColor& c) { return c.red() > 180 && c.green() > 140 && c.blue() < 60; };
        auto blue = [](const QColor& c) { return c.blue() > c.red() + 80 && c.blue() > c.green() + 40; };
        auto magenta = [](const QColor& c) { return c.red() > 150 && c.blue() > 130 && c.green() < 80; };
        const std::pair<int, std::function<bool(const QColor&)>> cases[] = {
            {0, green}, {2, yellow}, {3, blue}, {4, magenta}};
        for (const auto& [o, colour] : cases) {
            auto* a = w.findChild<QAction*>(QString("overlay%1").arg(o));
            QVERIFY(a);
            QVERIFY(!a->isChecked());
            const int off = count(colour);
            a->setChecked(true);
            const int on = count(colour);  // the toggle reaches the scene before that frame
            QVERIFY(w.scene()->overlay(Overlay(o)));
            QVERIFY2(on > off + 20, qPrintable(QString("overlay %1: %2 pixels off, %3 on").arg(o).arg(off).arg(on)));
            a->setChecked(false);
        }
        auto brown = [](const QColor& c) { return c.red() > c.blue() + 40 && c.red() > 80; };
        const int fly = count(brown);
        QCOMPARE(w.scene()->look(), RobotScene::Look::Fly);
        for (QAction* a : w.findChildren<QAction*>())
            if (a->text() == "Draw the robot as a fly")
                a->setChecked(false);
        QCOMPARE(w.scene()->look(), RobotScene::Look::Shapes);
        const int shapes = count(brown);
        w.view()->grabFrame().save(QDir::temp().filePath("hexafly-tst-gl-shapes.png"));
        QVERIFY2(fly > 200 && shapes > 50, qPrintable(QString("robot pixels: fly %1, shapes %2").arg(fly).arg(shapes)));
    }
};

QTEST_MAIN(TstGlView)
#include "tst_gl_view.moc"
