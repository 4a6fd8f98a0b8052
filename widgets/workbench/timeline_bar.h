// The replay timeline: play/pause, rate, a slider over the frames, frame steps, jumps to the
// previous and next event and a list of events to jump to. It keeps the current frame and
// plays by itself (simulated seconds per wall second at the chosen rate); whoever shows
// the frames listens through onSeek.
#pragma once

#include <functional>
#include <vector>

#include <QWidget>

#include "physics/recording/recording_reader.h"

class QComboBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;
class QElapsedTimer;

namespace hexafly {

class TimelineBar : public QWidget {
public:
    explicit TimelineBar(QWidget* parent = nullptr);
    ~TimelineBar() override;

    /// The frames' times (ascending) and the events; starts paused at `frame`.
    void setTimeline(std::vector<double> frameTimes, std::vector<RecordedEvent> events, const QString& title,
                     std::size_t frame = 0);
    std::size_t frame() const { return m_frame; }
    double time() const { return m_times.empty() ? 0.0 : m_times[m_frame]; }
    std::size_t frames() const { return m_times.size(); }
    /// Goes to a frame (clamped) and reports it through onSeek.
    void seekFrame(std::size_t f);
    /// Goes to the last frame at or before t.
    void seekTime(double t);
    /// The next (+1) or previous (-1) event's frame, from the current time.
    void jumpEvent(int direction);
    void setPlaying(bool on);
    bool playing() const;
    /// Simulated seconds per wall second.
    void setRate(double r);
    double rate() const { return m_rate; }

    std::function<void(std::size_t frame)> onSeek;
    std::function<void()> onLeave;  ///< "Back to live"

private:
    void tick();
    void showTime();

    std::vector<double> m_times;
    std::vector<RecordedEvent> m_events;
    std::size_t m_frame = 0;
    double m_rate = 1.0;
    double m_playTime = 0;  ///< continuous time while playing (frames are discrete)
    QToolButton* m_play = nullptr;
    QComboBox* m_rates = nullptr;
    QSlider* m_slider = nullptr;
    QLabel* m_timeLabel = nullptr;
    QLabel* m_title = nullptr;
    QComboBox* m_eventList = nullptr;
    QTimer* m_timer = nullptr;
    QElapsedTimer* m_wall = nullptr;
    bool m_updating = false;
};

}  // namespace hexafly
