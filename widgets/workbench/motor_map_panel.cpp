#include "widgets/workbench/motor_map_panel.h"

#include <cmath>

#include "widgets/plots/motor_map_plot.h"
#include "widgets/plots/plot_style.h"
#include "widgets/plots/time_series_plot.h"

namespace hexafly {

namespace {
const char* const kLatticeTip = "one disc per neuron: colour its input weight (blue slower, red faster than the "
                                "reference), arrow its output weights (Δφ2 right, Δφ3 up), ring the last winner";
}  // namespace

MotorMapPanel::MotorMapPanel()
    : m_in(new TimeSeriesPlot("Input weights (BL/s)")), m_out(new TimeSeriesPlot("Output weights, Δφ2")),
      m_lattice(new MotorMapPlot("Lattice")) {
    m_in->setAxisTitles("time (s)", "w_in");
    m_out->setAxisTitles("time (s)", "Δφ2 (deg)");
    for (TimeSeriesPlot* p : {m_in, m_out}) {
        p->setMinimumSize(200, 120);
        p->setLegendVisible(false);  // one line per neuron; the lattice shows which is which
    }
    m_lattice->setToolTip(kLatticeTip);
    m_lattice->setMinimumSize(200, 120);
}

void MotorMapPanel::draw(const std::deque<LearnSample>& learned) {
    if (learned.empty())
        return;
    const int neurons = int(learned.back().wIn.size());
    QVector<double> t;
    std::vector<QVector<double>> win(neurons), wout(neurons);
    for (const LearnSample& l : learned) {
        t.push_back(l.it.tS);
        for (int n = 0; n < neurons && n < int(l.wIn.size()); ++n) {
            win[n].push_back(l.wIn[n]);
            wout[n].push_back(l.wOut2[n]);
        }
    }
    for (int n = 0; n < neurons; ++n) {
        m_in->setSeries(QString("w_in %1").arg(n + 1), t, win[n], TimeSeriesPlot::paletteColor(n));
        m_out->setSeries(QString("w_out %1").arg(n + 1), t, wout[n], TimeSeriesPlot::paletteColor(n));
    }
    const LearnSample& last = learned.back();
    const bool tiles = last.tileRows > 0;
    setPlotTitle(m_lattice, QString(tiles ? "Tiles (iteration %1, winner %2)" : "Lattice (iteration %1, winner %2)")
                                .arg(last.it.index)
                                .arg(last.winner + 1));
    if (tiles != m_tiles) {
        m_lattice->setToolTip(tiles ? "one disc per tile of the phase torus (φ2 to the right, φ3 up), labelled with "
                                      "its centre; arrow its output weights (Δφ2 right, Δφ3 up); ring the last winner"
                                    : kLatticeTip);
        m_tiles = tiles;
    }
    // A tiled map's input weights stay where its tiles are: their error part is 0 throughout.
    setPlotTitle(m_in, tiles ? "Input weights (fixed)" : "Input weights (BL/s)");
    m_in->replot();
    m_out->replot();
    if (tiles) {
        m_lattice->setMap(last.tileRows, last.tileCols, last.wIn, last.wOut2, last.wOut3, last.winner, true);
    } else {
        const int side = int(std::lround(std::sqrt(double(neurons))));
        m_lattice->setMap(side, side, last.wIn, last.wOut2, last.wOut3, last.winner);
    }
    m_lattice->replot();
}

}  // namespace hexafly
