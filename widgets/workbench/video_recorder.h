// Video of the 3D view at 25 frames per second of wall time: piped to ffmpeg (H.264 MP4) when
// it is installed, otherwise a numbered PNG sequence (encoded and written off the interface
// thread) in the chosen folder.
#pragma once

#include <cstddef>

#include <QString>

class QImage;
class QProcess;
class QTimer;

namespace hexafly {

class BackgroundWriter;
class OsgViewWidget;

class VideoRecorder {
public:
    VideoRecorder(OsgViewWidget* view, BackgroundWriter& writer);
    ~VideoRecorder();
    void start(const QString& dir);
    /// Ends the recording; returns the number of frames taken (PNG frames may still be being
    /// written by the background writer).
    int stop();
    /// Frames left out because the PNG encoding fell behind (more than kMaxPendingFrames waiting).
    int dropped() const { return m_dropped; }
    static constexpr std::size_t kMaxPendingFrames = 8;
    /// Frames asked of the 3D view and not yet drawn, at most.
    static constexpr int kMaxInFlight = 2;
    bool running() const;
    QString folder() const { return m_dir; }

private:
    void frame();
    void take(const QImage& frame);
    OsgViewWidget* m_view;
    BackgroundWriter& m_writer;
    QTimer* m_timer = nullptr;
    QProcess* m_ffmpeg = nullptr;
    QString m_dir;
    int m_frames = 0;
    int m_dropped = 0;
    int m_inFlight = 0;
    int m_session = 0;  // which recording a frame on its way belongs to
};

}  // namespace hexafly
