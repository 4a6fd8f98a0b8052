#include "widgets/figures/paper_fig_5_2.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <QColor>
#include <QVector>

#include "core/io/csv.h"
#include "widgets/plots/figure_export.h"
#include "widgets/plots/time_series_plot.h"

namespace hexafly {

namespace {

struct Series {
    std::map<std::string, QVector<double>> col;
};

// The G1 rows of gaits.csv, by column.
Series readG1(const std::filesystem::path& file) {
    const CsvTable table = readCsvTable(file);
    if (table.header.empty())
        throw std::runtime_error(file.string() + ": empty or missing");
    Series s;
    for (const auto& cells : table.rows) {
        if (cells.size() != table.header.size() || cells[0] != "G1")
            continue;
        for (std::size_t k = 1; k < table.header.size(); ++k)
            s.col[table.header[k]].push_back(std::strtod(cells[k].c_str(), nullptr));
    }
    for (const char* need : {"t", "L1.coxa", "L1.femur", "L1.tibia", "L3.foot_x", "L3.foot_z", "L3.contact"})
        if (!s.col.count(need) || s.col[need].isEmpty())
            throw std::runtime_error(file.string() + ": no G1 rows with column " + need);
    return s;
}

}  // namespace

Fig52Numbers writeFig52(const std::filesystem::path& gaitsCsv, const std::filesystem::path& dir) {
    Series s = readG1(gaitsCsv);
    const QVector<double>& t = s.col["t"];
    // The last two cycles (the run's end: settled).
    const double t1 = t.back(), t0 = t1 - 3.0;
    const int first = int(std::lower_bound(t.begin(), t.end(), t0) - t.begin());
    auto tail = [&](const QVector<double>& v) { return v.mid(first); };
    Fig52Numbers n;
    auto range = [&](const char* c, double& lo, double& hi) {
        const QVector<double> v = tail(s.col[c]);
        lo = *std::min_element(v.begin(), v.end());
        hi = *std::max_element(v.begin(), v.end());
    };
    range("L1.coxa", n.coxaMinDeg, n.coxaMaxDeg);
    range("L1.femur", n.femurMinDeg, n.femurMaxDeg);
    range("L1.tibia", n.tibiaMinDeg, n.tibiaMaxDeg);
    {
        TimeSeriesPlot plot("Front leg (L1) joints, G1 (Fig. 5.2)");
        plot.setSeries("coxa", tail(t), tail(s.col["L1.coxa"]), TimeSeriesPlot::paletteColor(0));
        plot.setSeries("femur", tail(t), tail(s.col["L1.femur"]), TimeSeriesPlot::paletteColor(1));
        plot.setSeries("tibia", tail(t), tail(s.col["L1.tibia"]), TimeSeriesPlot::paletteColor(2));
        plot.setAxisTitles("time (s)", "joint angle (deg)");
        exportPlot(&plot, QString::fromStdString((dir / "fig_5_2_front_joints.png").string()));
    }
    // Hind foot loop; AEP at touch-down (contact 0 -> 1), PEP at lift-off (1 -> 0).
    const QVector<double>& c = s.col["L3.contact"];
    const QVector<double>& x = s.col["L3.foot_x"];
    double aep = 0, pep = 0;
    int na = 0, np = 0;
    for (int k = 1; k < c.size(); ++k) {
        if (c[k - 1] < 0.5 && c[k] > 0.5) {
            aep += x[k];
            ++na;
        } else if (c[k - 1] > 0.5 && c[k] < 0.5) {
            pep += x[k - 1];
            ++np;
        }
    }
    n.hindAepMm = na ? aep / na : 0;
    n.hindPepMm = np ? pep / np : 0;
    n.hindSteps = std::min(na, np);
    {
        const QVector<double> z = tail(s.col["L3.foot_z"]);
        const double zLow = *std::min_element(z.begin(), z.end());
        TimeSeriesPlot plot("Hind foot (L3), body frame, G1 (Fig. 5.2)");
        plot.setSeries("foot loop", tail(x), z, QColor(0, 0, 0));
        plot.setSeries("AEP", {n.hindAepMm}, {zLow}, TimeSeriesPlot::paletteColor(3), TimeSeriesPlot::Style::Markers);
        plot.setSeries("PEP", {n.hindPepMm}, {zLow}, TimeSeriesPlot::paletteColor(0), TimeSeriesPlot::Style::Markers);
        plot.setAxisTitles("foot x, forward (mm)", "foot z, up (mm)");
        exportPlot(&plot, QString::fromStdString((dir / "fig_5_2_hind_loop.png").string()));
    }
    return n;
}

}  // namespace hexafly
