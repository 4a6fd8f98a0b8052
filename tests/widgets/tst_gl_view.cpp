// Tests for widgets/scene under a real X server with OpenGL (xvfb-run; label "gl"): the
// window's 3D view shows the robot, and the docks are there.
#include <QDockWidget>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QTemporaryDir>
#include <QtTest>

#include "experiments/learning_experiments.h"
#include "scene/osg_view_widget.h"
#include "workbench/main_window.h"

using namespace hexafly;

class TstGlView : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void viewShowsTheRobot() {
        QOpenGLContext probe;
        QOffscreenSurface surface;
        surface.create();
        if (!probe.create() || !probe.makeCurrent(&surface))
            QSKIP("no OpenGL context (run under xvfb-run)");
        probe.doneCurrent();
        MainWindow w(learningSimulationConfig(), 1, true);
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::qWait(1500);
        w.refresh();
        const QImage img = w.view()->grabFramebuffer();
        QVERIFY(!img.isNull());
        // The robot's brown body: pixels clearly red-dominant, unlike the grey floor and sky.
        int robot = 0;
        for (int y = 0; y < img.height(); y += 2)
            for (int x = 0; x < img.width(); x += 2) {
                const QColor c = img.pixelColor(x, y);
                if (c.red() > c.blue() + 40 && c.red() > 80)
                    ++robot;
            }
        QVERIFY2(robot > 200, qPrintable(QString("robot pixels: %1").arg(robot)));
        QCOMPARE(w.findChildren<QDockWidget*>().size(), 10);  // nine plots and controls, and Compare (replay only)
        w.grab().save(QDir::temp().filePath("hexafly-tst-gl-window.png"));
        // Video recording: frames of the 3D view (PNG sequence without ffmpeg).
        QTemporaryDir dir;
        w.startRecording(dir.path());
        QTest::qWait(600);
        const int frames = w.stopRecording();
        QVERIFY2(frames >= 5, qPrintable(QString("frames: %1").arg(frames)));
        const int files = QDir(dir.path()).entryList({"*.png", "*.mp4"}, QDir::Files).size();
        QVERIFY(files >= 1);
    }
};

QTEST_MAIN(TstGlView)
#include "tst_gl_view.moc"
