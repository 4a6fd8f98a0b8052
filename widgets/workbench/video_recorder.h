// Video of the 3D view at 25 frames per second of wall time: piped to ffmpeg (H.264 MP4) when
// it is installed, otherwise a numbered PNG sequence (encoded and written off the interface
// thread) in the chosen folder.
#pragma once

#include <QString>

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
    /// Ends the recording; returns the number of frames written.
    int stop();
    bool running() const;
    QString folder() const { return m_dir; }

private:
    void frame();
    OsgViewWidget* m_view;
    BackgroundWriter& m_writer;
    QTimer* m_timer = nullptr;
    QProcess* m_ffmpeg = nullptr;
    QString m_dir;
    int m_frames = 0;
};

}  // namespace hexafly
