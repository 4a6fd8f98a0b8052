// The "CNN states" dock: time traces of any chosen cells of the controller's two layers (the
// nine command cells, the six coxa motor neurons, the four double-frequency cells), picked in a
// checkable list or by a preset. A leg keeps its colour across layers; the layer sets the line
// style (command solid, coxa dashed, double-frequency dotted).
#pragma once

#include <deque>

#include <QStringList>
#include <QWidget>

#include "widgets/workbench/sim_worker.h"

class QComboBox;
class QListWidget;

namespace hexafly {

class TimeSeriesPlot;

class CnnPanel : public QWidget {
public:
    explicit CnnPanel(QWidget* parent = nullptr);
    TimeSeriesPlot* plot() const { return m_plot; }
    /// Redraws the chosen traces over the buffered samples.
    void setSamples(const std::deque<SimSample>& samples);
    /// Names of every selectable trace ("cmd L1", "cmd B2", "coxa R3", "double L2", ...).
    QStringList traceNames() const;
    QStringList checkedTraces() const;
    void setCheckedTraces(const QStringList& names);
    /// Presets: 0 legs' command cells, 1 backbone cells, 2 coxa motor neurons,
    /// 3 double-frequency cells, 4 L1 across the layers.
    void setPreset(int preset);

private:
    void redraw();
    TimeSeriesPlot* m_plot = nullptr;
    QComboBox* m_preset = nullptr;
    QListWidget* m_list = nullptr;
    const std::deque<SimSample>* m_samples = nullptr;
    bool m_applyingPreset = false;
};

}  // namespace hexafly
