#include "widgets/workbench/timeline_bar.h"

#include <algorithm>

#include <QComboBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QShortcut>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>

namespace hexafly {

namespace {
QToolButton* button(QStyle::StandardPixmap icon, const QString& text, const QString& tip, QWidget* parent) {
    auto* b = new QToolButton(parent);
    b->setIcon(parent->style()->standardIcon(icon));
    b->setText(text);
    b->setToolTip(tip);
    b->setAutoRaise(true);
    return b;
}
}  // namespace

TimelineBar::TimelineBar(QWidget* parent) : QWidget(parent), m_wall(new QElapsedTimer) {
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(4, 2, 4, 2);
    m_title = new QLabel;
    m_title->setToolTip("The recording shown (File ▸ Open recording…)");
    m_play = button(QStyle::SP_MediaPlay, "Play", "Play / pause the replay (Space)", this);
    m_play->setCheckable(true);
    auto* first = button(QStyle::SP_MediaSkipBackward, "First", "First frame (Home)", this);
    auto* prevEvent = button(QStyle::SP_MediaSeekBackward, "Previous event", "Previous event (Page Up)", this);
    auto* prevFrame = button(QStyle::SP_ArrowLeft, "Previous frame", "Previous frame (Left)", this);
    auto* nextFrame = button(QStyle::SP_ArrowRight, "Next frame", "Next frame (Right)", this);
    auto* nextEvent = button(QStyle::SP_MediaSeekForward, "Next event", "Next event (Page Down)", this);
    auto* last = button(QStyle::SP_MediaSkipForward, "Last", "Last frame (End)", this);
    const std::pair<QToolButton*, QKeySequence> keys[] = {{first, Qt::Key_Home},         {prevEvent, Qt::Key_PageUp},
                                                          {prevFrame, Qt::Key_Left},     {nextFrame, Qt::Key_Right},
                                                          {nextEvent, Qt::Key_PageDown}, {last, Qt::Key_End}};
    for (const auto& [b, key] : keys) {  // the keys work wherever the focus is in the window
        auto* shortcut = new QShortcut(key, this);
        shortcut->setContext(Qt::WindowShortcut);
        connect(shortcut, &QShortcut::activated, b, &QToolButton::click);
    }
    m_rates = new QComboBox;
    for (double r : {0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0, 100.0})
        m_rates->addItem(QString("%1×").arg(r), r);
    m_rates->setCurrentIndex(3);
    m_rates->setToolTip("Replay rate (simulated seconds per wall second)");
    m_slider = new QSlider(Qt::Horizontal);
    m_slider->setToolTip("Drag to scrub through the recording");
    m_timeLabel = new QLabel;
    m_timeLabel->setMinimumWidth(150);
    m_eventList = new QComboBox;
    m_eventList->setToolTip("Jump to an event");
    m_eventList->setMinimumWidth(200);
    auto* leave = new QToolButton(this);
    leave->setText("Back to live");
    leave->setToolTip("Leave the replay and return to the live simulation");
    row->addWidget(m_title);
    for (QWidget* w : {static_cast<QWidget*>(first), static_cast<QWidget*>(prevEvent), static_cast<QWidget*>(prevFrame),
                       static_cast<QWidget*>(m_play), static_cast<QWidget*>(nextFrame),
                       static_cast<QWidget*>(nextEvent), static_cast<QWidget*>(last)})
        row->addWidget(w);
    row->addWidget(m_rates);
    row->addWidget(m_slider, 1);
    row->addWidget(m_timeLabel);
    row->addWidget(m_eventList);
    row->addWidget(leave);

    m_timer = new QTimer(this);
    m_timer->setObjectName("playbackTimer");
    m_timer->setInterval(20);
    connect(m_timer, &QTimer::timeout, this, [this] { tick(); });
    connect(m_play, &QToolButton::toggled, this, [this](bool on) { setPlaying(on); });
    connect(first, &QToolButton::clicked, this, [this] { seekFrame(0); });
    connect(last, &QToolButton::clicked, this, [this] { seekFrame(m_times.empty() ? 0 : m_times.size() - 1); });
    connect(prevFrame, &QToolButton::clicked, this, [this] { seekFrame(m_frame == 0 ? 0 : m_frame - 1); });
    connect(nextFrame, &QToolButton::clicked, this, [this] { seekFrame(m_frame + 1); });
    connect(prevEvent, &QToolButton::clicked, this, [this] { jumpEvent(-1); });
    connect(nextEvent, &QToolButton::clicked, this, [this] { jumpEvent(+1); });
    connect(m_rates, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this](int) { m_rate = m_rates->currentData().toDouble(); });
    connect(m_slider, &QSlider::valueChanged, this, [this](int v) {
        if (!m_updating)
            seekFrame(std::size_t(std::max(0, v)));
    });
    connect(m_eventList, QOverload<int>::of(&QComboBox::activated), this, [this](int i) {
        if (i >= 0 && std::size_t(i) < m_events.size())
            seekTime(m_events[std::size_t(i)].t);
    });
    connect(leave, &QToolButton::clicked, this, [this] {
        setPlaying(false);
        if (onLeave)
            onLeave();
    });
}

TimelineBar::~TimelineBar() {
    delete m_wall;
}

void TimelineBar::setTimeline(std::vector<double> frameTimes, std::vector<RecordedEvent> events, const QString& title,
                              std::size_t frame) {
    setPlaying(false);
    m_times = std::move(frameTimes);
    m_events = std::move(events);
    m_title->setText(title);
    {
        const QSignalBlocker block(m_eventList);
        m_eventList->clear();
        for (const RecordedEvent& e : m_events)
            m_eventList->addItem(QString("%1 s  %2").arg(e.t, 0, 'f', 2).arg(QString::fromStdString(e.text)));
    }
    m_updating = true;
    m_slider->setRange(0, m_times.empty() ? 0 : int(m_times.size()) - 1);
    m_updating = false;
    seekFrame(frame);
}

void TimelineBar::seekFrame(std::size_t f) {
    if (m_times.empty())
        return;
    m_frame = std::min(f, m_times.size() - 1);
    m_playTime = m_times[m_frame];
    m_updating = true;
    m_slider->setValue(int(m_frame));
    m_updating = false;
    showTime();
    if (onSeek)
        onSeek(m_frame);
}

void TimelineBar::seekTime(double t) {
    const auto it = std::upper_bound(m_times.begin(), m_times.end(), t + 1e-9);
    seekFrame(it == m_times.begin() ? 0 : std::size_t(it - m_times.begin()) - 1);
}

void TimelineBar::jumpEvent(int direction) {
    const double now = time();
    if (direction > 0) {
        for (const RecordedEvent& e : m_events)
            if (e.t > now + 1e-9) {
                seekTime(e.t);
                return;
            }
    } else {
        for (auto it = m_events.rbegin(); it != m_events.rend(); ++it)
            if (it->t < now - 1e-9) {
                seekTime(it->t);
                return;
            }
    }
}

void TimelineBar::setPlaying(bool on) {
    if (on && !m_times.empty() && m_frame + 1 >= m_times.size())
        seekFrame(0);  // played to the end: Play starts over
    {
        const QSignalBlocker block(m_play);
        m_play->setChecked(on);
    }
    m_play->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    if (on) {
        m_playTime = time();
        m_wall->start();
        m_timer->start();
    } else {
        m_timer->stop();
    }
}

bool TimelineBar::playing() const {
    return m_timer->isActive();
}

void TimelineBar::setRate(double r) {
    m_rate = r;
    const int i = m_rates->findData(r);
    if (i >= 0)
        m_rates->setCurrentIndex(i);
}

void TimelineBar::tick() {
    const double wall = double(m_wall->restart()) * 1e-3;
    m_playTime += wall * m_rate;
    if (m_times.empty() || m_playTime >= m_times.back()) {
        seekFrame(m_times.empty() ? 0 : m_times.size() - 1);
        setPlaying(false);
        return;
    }
    const double keep = m_playTime;
    seekTime(keep);
    m_playTime = keep;  // seekTime snaps to the frame; playing keeps the continuous time
}

void TimelineBar::showTime() {
    const double end = m_times.empty() ? 0.0 : m_times.back();
    m_timeLabel->setText(QString("%1 / %2 s  (frame %3)").arg(time(), 0, 'f', 2).arg(end, 0, 'f', 1).arg(m_frame + 1));
    int current = -1;  // the list shows the last event at or before now
    for (std::size_t k = 0; k < m_events.size() && m_events[k].t <= time() + 1e-9; ++k)
        current = int(k);
    const QSignalBlocker block(m_eventList);
    m_eventList->setCurrentIndex(current);
}

}  // namespace hexafly
