#include "widgets/figures/learn_figures.h"

#include <cmath>
#include <utility>

#include <QDir>

#include "widgets/plots/figure_export.h"
#include "widgets/plots/landscape_plot.h"
#include "widgets/plots/stepping_diagram_plot.h"
#include "widgets/plots/time_series_plot.h"

namespace hexafly {

namespace {
// The figures of one learning run, written as <experiment>_<suffix>.png into one folder.
struct LearnFigureWriter {
    LearnFigureWriter(const LearnHistory& history, const ExperimentSpec& spec, QDir folder, QString runName)
        : h(history), cfg(spec), dir(std::move(folder)), name(std::move(runName)) {}

    const LearnHistory& h;
    const ExperimentSpec& cfg;
    QDir dir;
    QString name;
    QVector<double> t;  ///< the iterations' times
    int neurons = 0;
    bool legend = true;  ///< small lattices name every line; larger ones say how many in the title
    QString many;
    std::vector<std::string> files;

    void write(QwtPlot& plot, const QString& suffix) {
        const QString f = dir.filePath(name + "_" + suffix + ".png");
        exportPlot(&plot, f);
        files.push_back(f.toStdString());
    }

    QVector<double> column(const std::vector<std::vector<double>>& rows, int n) const {
        QVector<double> w;
        for (const auto& row : rows)
            w.push_back(row[n]);
        return w;
    }

    void inputWeights() {
        if (cfg.map.tilesTheTorus() && cfg.map.inputFixed) {
            // A tiled map's input weights are its tiles' fixed centres (their error part 0): what
            // Fig. 5.4 shows for the paper's map is here where the robot walked, tile by tile.
            TimeSeriesPlot plot("Motor Map: the winning tile per iteration\n(input weights fixed: the lattice tiles "
                                "the phase torus)");
            plot.setLegendVisible(false);
            QVector<double> winner;
            for (const LearnIteration& it : h.iterations)
                winner.push_back(it.winner + 1);
            plot.setSeries("winning tile", t, winner, TimeSeriesPlot::paletteColor(0), TimeSeriesPlot::Style::Markers);
            plot.setAxisScale(QwtPlot::yLeft, 0.5, cfg.map.rows * cfg.map.cols + 0.5, 1);
            // Tile 1 is centred at (phi2, phi3) = (180 / cols, 180 / rows) deg; phi2 runs first.
            plot.setAxisTitles("time (s)", QString("tile (1 at %1°, %2°)")
                                               .arg(180.0 / cfg.map.cols, 0, 'f', 0)
                                               .arg(180.0 / cfg.map.rows, 0, 'f', 0));
            write(plot, "weights_in");
            return;
        }
        TimeSeriesPlot plot("Motor Map input weights (Fig. 5.4)" + many);
        plot.setLegendVisible(legend);
        for (int n = 0; n < neurons; ++n)
            plot.setSeries(QString("w_in %1").arg(n + 1), t, column(h.wIn, n), TimeSeriesPlot::paletteColor(n));
        plot.setAxisTitles("time (s)", "input weight (speed error, BL/s)");
        write(plot, "weights_in");
    }

    void outputWeights() {
        for (int c = 0; c < 2; ++c) {
            TimeSeriesPlot plot(
                QString("Motor Map output weights: increment of %1 (Fig. 5.5)").arg(c == 0 ? "phi2" : "phi3") + many);
            plot.setLegendVisible(legend);
            for (int n = 0; n < neurons; ++n)
                plot.setSeries(QString("w_out %1").arg(n + 1), t, column(c == 0 ? h.wOut2 : h.wOut3, n),
                               TimeSeriesPlot::paletteColor(n));
            plot.setAxisTitles("time (s)", "output weight (deg)");
            write(plot, c == 0 ? "weights_out_phi2" : "weights_out_phi3");
        }
    }

    void phasesAndSpeed() {
        QVector<double> v, ref, p2, p3;
        for (std::size_t k = 0; k < h.iterations.size(); ++k) {
            v.push_back(h.iterations[k].speedBlS);
            ref.push_back(h.iterations[k].refBlS);
            p2.push_back(h.phi2[k]);
            p3.push_back(h.phi3[k]);
        }
        {
            TimeSeriesPlot plot(cfg.control == SpeedControl::MotorMap ? "Phases imposed by the Motor Map"
                                                                      : "Phases set by the gait line's controller");
            plot.setSeries("phi2 (L1-L2)", t, p2, TimeSeriesPlot::paletteColor(0),
                           TimeSeriesPlot::Style::LineAndMarkers);
            plot.setSeries("phi3 (L1-L3)", t, p3, TimeSeriesPlot::paletteColor(3),
                           TimeSeriesPlot::Style::LineAndMarkers);
            plot.setAxisScale(QwtPlot::yLeft, 0, 360, 60);
            plot.setAxisTitles("time (s)", "phase (deg)");
            write(plot, "phases");
        }
        const char* title = cfg.control == SpeedControl::GaitLine ? "Speed and reference, gait line's controller"
                            : cfg.frozen                          ? "Speed and reference, frozen map (Fig. 5.8)"
                            : cfg.kind == ExperimentKind::Learn   ? "Speed and target (Fig. 5.6)"
                                                                  : "Speed and reference, map still learning";
        TimeSeriesPlot plot(title);
        plot.setSeries("reference", t, ref, QColor(200, 0, 0), TimeSeriesPlot::Style::Steps, Qt::DashLine);
        if (cfg.profile.speedsBlS.size() == 1)
            plot.addBand(cfg.profile.speedsBlS[0] - 0.05, cfg.profile.speedsBlS[0] + 0.05, QColor(255, 200, 200, 120));
        plot.setSeries("measured speed", t, v, QColor(0, 0, 0), TimeSeriesPlot::Style::LineAndMarkers);
        plot.setAxisTitles("time (s)", "speed (BL/s)");
        write(plot, "speed");
    }
};
}  // namespace

std::vector<std::string> writeLearnFigures(const LearnResult& r, const ExperimentSpec& cfg, const std::string& dir) {
    LearnFigureWriter w(r.history, cfg, QDir(QString::fromStdString(dir)), QString(experimentName(cfg.kind)));
    for (const LearnIteration& it : r.history.iterations)
        w.t.push_back(it.tS);
    w.neurons = r.history.wIn.empty() ? 0 : int(r.history.wIn.front().size());
    // A lattice larger than the paper's (learning.lattice_rows/cols) has more lines than a
    // legend can name or the palette can tell apart: the count goes into the title instead.
    w.legend = w.neurons <= 12;
    w.many = w.legend ? QString() : QString("\n%1 neurons, one line each").arg(w.neurons);
    if (cfg.control == SpeedControl::MotorMap) {  // (the gait line's baseline learns no map)
        w.inputWeights();
        w.outputWeights();
    }
    w.phasesAndSpeed();
    const LearnHistory& h = r.history;
    if (!h.steppingContact.empty()) {
        SteppingDiagramPlot plot("Stepping diagram, last seconds (Fig. 5.7): contact black, CPG stance grey");
        plot.setContacts(h.steppingT0, h.steppingDt, h.steppingContact, &h.steppingCommanded);
        w.write(plot, "stepping");
    }
    return w.files;
}

void writeLandscapeFigure(const LandscapeResult& r, double stepDeg, const QString& title, const std::string& file,
                          const std::vector<double>& trajectoryPhi2, const std::vector<double>& trajectoryPhi3,
                          const PhaseBox& box) {
    if (r.points.size() != std::size_t(r.n) * std::size_t(r.n))
        throw std::invalid_argument("landscape figure: " + std::to_string(r.points.size()) + " points, the grid has " +
                                    std::to_string(r.n * r.n));
    LandscapePlot plot(title);
    QVector<double> v;
    for (const LandscapePoint& p : r.points)
        v.push_back(p.upright ? p.speedBlS : std::nan(""));
    plot.setGrid(r.n, stepDeg, v);
    if (!trajectoryPhi2.empty() && trajectoryPhi2.size() == trajectoryPhi3.size())
        plot.setTrajectory(QVector<double>(trajectoryPhi2.begin(), trajectoryPhi2.end()),
                           QVector<double>(trajectoryPhi3.begin(), trajectoryPhi3.end()));
    for (Gait g : {Gait::G1, Gait::G2, Gait::G3})
        plot.addMarker(gaitPhases(g).phi2, gaitPhases(g).phi3, gaitName(g));
    if (box.enabled && box.phi2.hi <= 360 && box.phi3.hi <= 360)
        plot.addBox(box.phi2.lo, box.phi2.hi, box.phi3.lo, box.phi3.hi, "phase box");
    exportPlot(&plot, QString::fromStdString(file), QSizeF(160, 130));
}

}  // namespace hexafly
