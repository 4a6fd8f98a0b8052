// Runs side by side: each run's speed, phases and winning neuron per learning iteration (a
// run without learning: its speed and phases every second), each in its own colour with a
// legend; a study folder as each condition's median and interquartile band of speed over its
// seeds; a line at the replay's current time in every plot.
#pragma once

#include <filesystem>
#include <vector>

#include <QWidget>

#include "physics/recording/recording_reader.h"

class QwtPlotMarker;

namespace hexafly {

class TimeSeriesPlot;

class ComparePanel : public QWidget {
public:
    explicit ComparePanel(QWidget* parent = nullptr);

    /// Adds a run; returns the label its curves carry (its title, made unique).
    QString addRecording(const Recording& r);
    /// Adds a study folder's conditions as bands, from each finished run's NAME.csv; returns
    /// how many conditions were drawn. Throws StudyResumeError when dir holds no study.
    int addStudy(const std::filesystem::path& dir);
    void clear();
    /// Moves the time line of every plot.
    void setTime(double t);
    /// Runs and study conditions shown.
    int entries() const { return int(m_labels.size()); }

    TimeSeriesPlot* speedPlot() const { return m_speed; }
    TimeSeriesPlot* phasePlot() const { return m_phases; }
    TimeSeriesPlot* winnerPlot() const { return m_winner; }

protected:
    void resizeEvent(QResizeEvent* e) override;  // the legends' rows follow the width

private:
    void fitLegends();  // each plot tall enough for its canvas and its whole legend
    QString uniqueLabel(const QString& title);
    void replotAll();

    TimeSeriesPlot *m_speed = nullptr, *m_phases = nullptr, *m_winner = nullptr;
    std::vector<QwtPlotMarker*> m_timeLines;
    QStringList m_labels;
    bool m_referenceDrawn = false;
};

}  // namespace hexafly
