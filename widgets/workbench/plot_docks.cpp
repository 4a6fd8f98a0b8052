#include "widgets/workbench/plot_docks.h"

#include <cmath>

#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QTimer>

#include "physics/body_measures.h"
#include "widgets/plots/motor_map_plot.h"
#include "widgets/plots/plot_data.h"
#include "widgets/plots/stepping_diagram_plot.h"
#include "widgets/plots/time_series_plot.h"
#include "widgets/workbench/cnn_panel.h"
#include "widgets/workbench/control_panel.h"

namespace hexafly {

namespace {
TimeSeriesPlot* timePlot(const QString& title, const QString& xTitle, const QString& yTitle) {
    auto* p = new TimeSeriesPlot(title);
    p->setAxisTitles(xTitle, yTitle);
    p->setMinimumSize(200, 120);
    return p;
}
}  // namespace

PlotDocks::PlotDocks(QMainWindow* window, QMenu* viewMenu, ControlPanel* controls)
    : m_window(window), m_panel(controls),
      m_stepping(new SteppingDiagramPlot("Stepping diagram (contact black, CPG stance grey)")),
      m_speed(timePlot("Speed (BL/s, over the last 2 cycles)", "time (s)", "BL/s")), m_cnn(new CnnPanel),
      m_portrait(timePlot("L1 command cell (x1, x2)", "x1", "x2")),
      m_phases(timePlot("Lags behind L1", "time (s)", "lag (deg)")) {
    window->setDockNestingEnabled(true);
    auto dock = [&](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, window);
        d->setObjectName(name);
        d->setWidget(w);
        window->addDockWidget(area, d);
        viewMenu->addAction(d->toggleViewAction());
        return d;
    };
    m_controls = dock("Controls", "controlsDock", controls, Qt::LeftDockWidgetArea);
    m_stepping->setMinimumSize(300, 190);  // six readable rows
    m_steppingDock = dock("Stepping diagram", "steppingDock", m_stepping, Qt::BottomDockWidgetArea);
    m_speed->setAxisScale(QwtPlot::yLeft, 0.0, 1.2);
    m_speedDock = dock("Speed", "speedDock", m_speed, Qt::RightDockWidgetArea);
    m_cnnDock = dock("CNN", "cnnDock", m_cnn, Qt::RightDockWidgetArea);
    m_mapInDock = dock("w_in", "mapInDock", m_map.inputWeights(), Qt::RightDockWidgetArea);
    m_mapOutDock = dock("w_out", "mapOutDock", m_map.outputWeights(), Qt::RightDockWidgetArea);
    m_latticeDock = dock("Lattice", "latticeDock", m_map.lattice(), Qt::RightDockWidgetArea);
    m_portrait->setLegendVisible(false);
    m_portraitDock = dock("Portrait", "portraitDock", m_portrait, Qt::RightDockWidgetArea);
    m_phases->setAxisScale(QwtPlot::yLeft, 0, 360, 90);
    m_phasesDock = dock("Phases", "phasesDock", m_phases, Qt::RightDockWidgetArea);
    for (const auto& [plot, name] : plots()) {
        plot->canvas()->setObjectName(name + "Canvas");  // names a slow paint in the GUI monkey's log
        if (plot != m_cnn->plot())                       // the CNN panel adds its own
            addExportMenu(plot, name);
    }
    arrange(false);
}

std::vector<QDockWidget*> PlotDocks::plotDocks() const {
    return {m_steppingDock, m_speedDock,   m_cnnDock,      m_mapInDock,
            m_mapOutDock,   m_latticeDock, m_portraitDock, m_phasesDock};
}

std::vector<std::pair<QwtPlot*, QString>> PlotDocks::plots() const {
    return {{m_stepping, "stepping"},
            {m_speed, "speed"},
            {m_cnn->plot(), "cnn"},
            {m_portrait, "portrait"},
            {m_phases, "leg_phases"},
            {m_map.inputWeights(), "motor_map_in"},
            {m_map.outputWeights(), "motor_map_out"},
            {m_map.lattice(), "motor_map_lattice"}};
}

void PlotDocks::arrange(bool tiled) {
    QMainWindow* w = m_window;
    // Nothing is painted in between: the docks leave and rejoin in one relayout, not eight.
    w->setUpdatesEnabled(false);
    for (QDockWidget* d : plotDocks()) {
        w->removeDockWidget(d);  // out of any tab group
        d->setFloating(false);
    }
    w->addDockWidget(Qt::BottomDockWidgetArea, m_steppingDock);
    if (!tiled) {
        // One column on the right: speed above, the other plots tabbed below; the stepping
        // diagram along the bottom.
        w->addDockWidget(Qt::RightDockWidgetArea, m_speedDock);
        w->addDockWidget(Qt::RightDockWidgetArea, m_cnnDock);
        const std::vector<QDockWidget*> tabs = {m_cnnDock,     m_mapInDock,    m_mapOutDock,
                                                m_latticeDock, m_portraitDock, m_phasesDock};
        for (std::size_t i = 1; i < tabs.size(); ++i)
            w->tabifyDockWidget(tabs[i - 1], tabs[i]);
    } else {
        // Every plot visible at once: stepping and speed along the bottom; two columns on the
        // right (CNN, portrait, leg phases; the Motor Map's three views).
        w->splitDockWidget(m_steppingDock, m_speedDock, Qt::Horizontal);
        w->addDockWidget(Qt::RightDockWidgetArea, m_cnnDock);
        w->splitDockWidget(m_cnnDock, m_mapInDock, Qt::Horizontal);
        w->splitDockWidget(m_cnnDock, m_portraitDock, Qt::Vertical);
        w->splitDockWidget(m_portraitDock, m_phasesDock, Qt::Vertical);
        w->splitDockWidget(m_mapInDock, m_mapOutDock, Qt::Vertical);
        w->splitDockWidget(m_mapOutDock, m_latticeDock, Qt::Vertical);
    }
    for (QDockWidget* d : plotDocks())
        d->show();
    m_cnnDock->raise();
    if (!w->isVisible()) {
        w->setUpdatesEnabled(true);
        return;
    }
    size(tiled);
    // The window repaints its new layout with the plots left out; they follow one per
    // event-loop turn (all eight redrawn at their new sizes in one turn held the interface
    // thread ~110 ms, docs/DEVELOPMENT.md "Soak").
    for (QDockWidget* d : plotDocks())
        d->widget()->setUpdatesEnabled(false);
    w->setUpdatesEnabled(true);
    repaintInTurns(++m_repaintRound, 0);
}

void PlotDocks::repaintInTurns(int round, std::size_t next) {
    if (round != m_repaintRound)
        return;  // a newer arrangement has its own round
    const std::vector<QDockWidget*> docks = plotDocks();
    if (next >= docks.size())
        return;
    QWidget* plot = docks[next]->widget();
    plot->setUpdatesEnabled(true);
    if (plot->isVisible())
        plot->repaint();  // in this turn, so that the next plot's turn is its own
    QTimer::singleShot(0, m_window, [this, round, next] { repaintInTurns(round, next + 1); });
}

bool PlotDocks::repainting() const {
    for (QDockWidget* d : plotDocks())
        if (!d->widget()->updatesEnabled())
            return true;
    return false;
}

void PlotDocks::size(bool tiled) {
    // The controls at their natural width (no horizontal scrolling), unless every plot is tiled
    // in a window too narrow for both: then a fifth of it, at least 300 px.
    const int natural = m_panel->naturalWidth();
    const int tiledWidth = std::min(natural, std::max(300, m_window->width() / 5));
    m_window->resizeDocks({m_controls}, {tiled ? tiledWidth : natural}, Qt::Horizontal);
    m_window->resizeDocks({m_steppingDock}, {tiled ? 220 : 200}, Qt::Vertical);
    if (!tiled) {
        m_window->resizeDocks({m_speedDock, m_cnnDock}, {200, 320}, Qt::Vertical);
    } else {
        m_window->resizeDocks({m_cnnDock, m_mapInDock}, {320, 300}, Qt::Horizontal);
        m_window->resizeDocks({m_steppingDock, m_speedDock}, {760, 500}, Qt::Horizontal);
    }
}

void PlotDocks::drawSamples(const std::deque<SimSample>& samples, double stepPeriodS, double bodyLengthMm,
                            bool showReference) {
    if (samples.empty())
        return;
    const double dt = samples.size() > 1 ? samples[1].t - samples[0].t : 0.01;
    // Stepping diagram: the last 10 s.
    const std::size_t keep = std::min<std::size_t>(samples.size(), std::size_t(10.0 / dt));
    std::vector<std::array<bool, 6>> contact, cmd;
    for (std::size_t k = samples.size() - keep; k < samples.size(); ++k) {
        contact.push_back(samples[k].contact);
        cmd.push_back(samples[k].stanceCommanded);
    }
    m_stepping->setContacts(samples[samples.size() - keep].t, dt, contact, &cmd);
    m_stepping->replot();
    // The speed over the preceding two cycles, in the robot's own body lengths (physics/body_measures.h).
    QVector<double> t, v, ref;
    WindowedSpeed speed(2 * stepPeriodS, bodyLengthMm);
    for (const SimSample& s : samples) {
        const double now = speed.add(s.t, s.x, s.y);
        if (!std::isfinite(now))  // not enough history yet: no point (Qwt draws NaN badly)
            continue;
        t.push_back(s.t);
        ref.push_back(s.vRef);
        v.push_back(now);
    }
    if (showReference)
        m_speed->setSeries("reference", t, ref, QColor(200, 0, 0), TimeSeriesPlot::Style::Line, Qt::DashLine);
    m_speed->setSeries("speed", t, v, QColor(0, 0, 0));
    m_speed->replot();
    m_cnn->setSamples(samples);
    drawPhases(samples);
}

// The phase portrait (last 3 s) and each leg's lag behind L1 from the command cells' angles.
void PlotDocks::drawPhases(const std::deque<SimSample>& samples) {
    QVector<double> px, py, tl;
    std::array<QVector<double>, 5> lags;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const SimSample& smp = samples[k];
        if (smp.t >= samples.back().t - 3.0) {
            px.push_back(smp.cellX1[3]);
            py.push_back(smp.cellX2[3]);
        }
        if (k % 5 != 0)
            continue;
        tl.push_back(smp.t);
        const double l1Angle = std::atan2(smp.cellX2[3], smp.cellX1[3]);
        for (int j = 1; j < 6; ++j) {
            const double lag = (l1Angle - std::atan2(smp.cellX2[3 + j], smp.cellX1[3 + j])) * 180.0 / M_PI;
            lags[j - 1].push_back(std::fmod(lag + 720.0, 360.0));
        }
    }
    m_portrait->setSeries("L1", px, py, TimeSeriesPlot::paletteColor(0));
    m_portrait->replot();
    for (int j = 1; j < 6; ++j)
        m_phases->setSeries(legName(kAllLegs[j]), tl, lags[j - 1], TimeSeriesPlot::paletteColor(j),
                            TimeSeriesPlot::Style::Markers);
    m_phases->replot();
}

}  // namespace hexafly
