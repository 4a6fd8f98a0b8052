#include "widgets/workbench/video_recorder.h"

#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <QTimer>

#include "widgets/plots/figure_export.h"
#include "widgets/scene/osg_view_widget.h"
#include "widgets/workbench/background_writer.h"

namespace hexafly {

VideoRecorder::VideoRecorder(OsgViewWidget* view, BackgroundWriter& writer) : m_view(view), m_writer(writer) {}

VideoRecorder::~VideoRecorder() {
    stop();
    delete m_timer;
}

bool VideoRecorder::running() const {
    return m_timer && m_timer->isActive();
}

void VideoRecorder::start(const QString& dir) {
    if (!m_view)
        return;
    stop();
    m_dir = dir;
    m_frames = 0;
    m_dropped = 0;
    m_inFlight = 0;
    ++m_session;
    const QString ffmpeg = QStandardPaths::findExecutable("ffmpeg");
    if (!ffmpeg.isEmpty()) {
        const QSize sz = m_view->size() * m_view->devicePixelRatioF();
        m_ffmpeg = new QProcess;
        m_ffmpeg->start(ffmpeg, {"-y", "-f", "rawvideo", "-pix_fmt", "rgba", "-s",
                                 QString("%1x%2").arg(sz.width() & ~1).arg(sz.height() & ~1), "-r", "25", "-i", "-",
                                 "-pix_fmt", "yuv420p", "-vcodec", "libx264", m_dir + "/hexafly.mp4"});
    }
    if (!m_timer) {
        m_timer = new QTimer;
        m_timer->setObjectName("videoTimer");
        m_timer->setInterval(40);
        QObject::connect(m_timer, &QTimer::timeout, m_view, [this] { frame(); });
    }
    m_timer->start();
}

int VideoRecorder::stop() {
    if (m_timer)
        m_timer->stop();
    ++m_session;  // frames still on their way are not taken
    if (m_ffmpeg) {
        m_ffmpeg->closeWriteChannel();
        m_ffmpeg->waitForFinished(10000);
        delete m_ffmpeg;
        m_ffmpeg = nullptr;
    }
    return m_frames;
}

// The frame is asked of the view and taken when it comes (from the render thread, the
// interface thread does not wait); one still on its way when the next is due is left out.
void VideoRecorder::frame() {
    const bool toFfmpeg = m_ffmpeg && m_ffmpeg->state() == QProcess::Running;
    if (m_inFlight >= kMaxInFlight ||
        (!toFfmpeg && m_writer.pending() >= kMaxPendingFrames)) {  // falling behind: drop, don't queue
        ++m_dropped;
        return;
    }
    ++m_inFlight;
    m_view->grabFrameThen(m_timer, [this, session = m_session](const QImage& frame) {
        if (session != m_session)
            return;  // from a recording already stopped
        --m_inFlight;
        if (running() && !frame.isNull())
            take(frame);
    });
}

void VideoRecorder::take(const QImage& frame) {
    QImage img = frame.convertToFormat(QImage::Format_RGBA8888);
    if (m_ffmpeg && m_ffmpeg->state() == QProcess::Running) {
        img = img.copy(0, 0, img.width() & ~1, img.height() & ~1);
        m_ffmpeg->write(reinterpret_cast<const char*>(img.constBits()), img.sizeInBytes());
    } else {
        const QString file = QString("%1/frame_%2.png").arg(m_dir).arg(m_frames, 6, 10, QChar('0'));
        m_writer.write(file, [img] { return pngBytes(img); }, nullptr, {});
    }
    ++m_frames;
}

}  // namespace hexafly
