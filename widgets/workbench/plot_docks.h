// The workbench's docks: the controls on the left, the stepping diagram along the bottom, the
// speed, CNN, phase-portrait, leg-phase and Motor Map plots on the right, tabbed (the default)
// or every one visible. Draws the live or replayed samples into them.
#pragma once

#include <deque>
#include <utility>
#include <vector>

#include <QString>

#include "physics/recording/plot_samples.h"
#include "widgets/workbench/motor_map_panel.h"

class QDockWidget;
class QMainWindow;
class QMenu;
class QwtPlot;

namespace hexafly {

class ControlPanel;
class CnnPanel;
class SteppingDiagramPlot;
class TimeSeriesPlot;

class PlotDocks {
public:
    /// Creates the docks in window, each with its show/hide toggle in viewMenu.
    PlotDocks(QMainWindow* window, QMenu* viewMenu, ControlPanel* controls);
    /// false: the default (right-hand plots tabbed under the speed); true: every plot visible.
    /// In a shown window the plots repaint at their new places one per event-loop turn.
    void arrange(bool tiled);
    /// True while some plot of the last arrangement has not repainted yet.
    bool repainting() const;
    /// Dock sizes for an arrangement (once the window has its size).
    void size(bool tiled);
    /// Redraws the stepping diagram, speed (over the last two cycles, in the robot's own body
    /// lengths), CNN, portrait and leg-phase plots from the samples.
    void drawSamples(const std::deque<SimSample>& samples, double stepPeriodS, double bodyLengthMm, bool showReference);
    void drawLearned(const std::deque<LearnSample>& learned) { m_map.draw(learned); }
    /// The plots with the base names their exports use.
    std::vector<std::pair<QwtPlot*, QString>> plots() const;

    QDockWidget* controlsDock() const { return m_controls; }
    SteppingDiagramPlot* stepping() const { return m_stepping; }
    TimeSeriesPlot* speed() const { return m_speed; }
    CnnPanel* cnn() const { return m_cnn; }
    TimeSeriesPlot* portrait() const { return m_portrait; }
    TimeSeriesPlot* phases() const { return m_phases; }
    const MotorMapPanel& motorMap() const { return m_map; }

private:
    std::vector<QDockWidget*> plotDocks() const;
    void repaintInTurns(int round, std::size_t next);
    void drawPhases(const std::deque<SimSample>& samples);
    QMainWindow* m_window;
    ControlPanel* m_panel;
    SteppingDiagramPlot* m_stepping;
    TimeSeriesPlot* m_speed;
    CnnPanel* m_cnn;
    TimeSeriesPlot* m_portrait;
    TimeSeriesPlot* m_phases;
    MotorMapPanel m_map;
    QDockWidget *m_controls = nullptr, *m_steppingDock = nullptr, *m_speedDock = nullptr, *m_cnnDock = nullptr,
                *m_mapInDock = nullptr, *m_mapOutDock = nullptr, *m_latticeDock = nullptr, *m_portraitDock = nullptr,
                *m_phasesDock = nullptr;
    int m_repaintRound = 0;  ///< the arrangement whose plots repaint in turns
};

}  // namespace hexafly
