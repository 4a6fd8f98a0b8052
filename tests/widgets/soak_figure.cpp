// A soak's CSV as two figures (README, "Reliability"): resident memory and the run's rate per
// minute of wall time, drawn with the workbench's plot classes (no display needed):
//   build/tests/hexafly_soak_figure SOAK.csv OUT_PREFIX ["TITLE"]
// writes OUT_PREFIX_memory.png and OUT_PREFIX_rate.png. SOAK.csv is the workbench soak's
// (hexafly_gui_soak soak: rss_mb, steps_per_s, frames_per_s) or scripts/soak.sh's (rss_kb,
// sim_s: the rate is then simulated seconds per wall second). The memory figure marks the
// first minute's value and the limit, 5 MB above it.
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include <QApplication>
#include <QFile>
#include <QStringList>

#include "core/io/csv.h"
#include "widgets/plots/figure_export.h"
#include "widgets/plots/time_series_plot.h"

using namespace hexafly;

namespace {
using Columns = std::map<QString, QVector<double>>;

Columns readCsv(const QString& file) {
    const std::string name = file.toStdString();
    if (!QFile::exists(file))
        throw std::runtime_error(name + ": cannot be opened");
    const CsvTable t = readCsvTable(name);
    Columns c;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const std::string line = name + ":" + std::to_string(r + 2) + ": ";
        if (t.rows[r].size() != t.header.size())
            throw std::runtime_error(line + std::to_string(t.rows[r].size()) + " cells, the header has " +
                                     std::to_string(t.header.size()));
        for (std::size_t k = 0; k < t.header.size(); ++k) {
            bool ok = false;
            const double v = QString::fromStdString(t.rows[r][k]).toDouble(&ok);
            if (!ok)
                throw std::runtime_error(line + "'" + t.header[k] + "' is not a number");
            c[QString::fromStdString(t.header[k])].push_back(v);
        }
    }
    if (!c.count("wall_s") || c["wall_s"].size() < 2)
        throw std::runtime_error(name + ": needs a wall_s column and two samples or more");
    return c;
}

void memoryFigure(Columns& c, const QString& title, const QString& file) {
    QVector<double> mb = c.count("rss_mb") ? c["rss_mb"] : c["rss_kb"];
    if (mb.isEmpty())
        throw std::runtime_error("the soak CSV has neither rss_mb nor rss_kb");
    if (!c.count("rss_mb"))
        for (double& v : mb)
            v /= 1024.0;
    QVector<double> minutes;
    for (double s : c["wall_s"])
        minutes.push_back(s / 60.0);
    const double first = mb[0];
    double top = first;
    for (double v : mb)
        top = std::max(top, v);
    TimeSeriesPlot plot(title + QString("\nresident memory %1 MB at minute 1, %2 MB at the end, at most %3 MB")
                                    .arg(first, 0, 'f', 1)
                                    .arg(mb.back(), 0, 'f', 1)
                                    .arg(top, 0, 'f', 1));
    plot.setLegendVisible(false);
    plot.setSeries("resident memory", minutes, mb, TimeSeriesPlot::paletteColor(0),
                   TimeSeriesPlot::Style::LineAndMarkers);
    plot.addHorizontalLine(first, "first minute", QColor(90, 90, 90));
    plot.addHorizontalLine(first + 5.0, "limit: +5 MB", QColor(200, 40, 40));
    plot.setAxisScale(QwtPlot::yLeft, std::floor(first - 5.0), std::ceil(std::max(top, first + 5.0) + 3.0));
    plot.setAxisTitles("wall time (min)", "resident memory (MB)");
    exportPlot(&plot, file, QSizeF(200, 100));
}

void rateFigure(Columns& c, const QString& title, const QString& file) {
    QVector<double> minutes, rate, fps;
    const QVector<double>& wall = c["wall_s"];
    const bool steps = c.count("steps_per_s") > 0;
    for (int k = 0; k < wall.size(); ++k) {
        if (steps) {
            minutes.push_back(wall[k] / 60.0);
            rate.push_back(c["steps_per_s"][k]);
        } else if (k > 0 && c.count("sim_s") && wall[k] > wall[k - 1]) {
            minutes.push_back(wall[k] / 60.0);
            rate.push_back((c["sim_s"][k] - c["sim_s"][k - 1]) / (wall[k] - wall[k - 1]));
        }
    }
    if (rate.isEmpty())
        throw std::runtime_error("the soak CSV has neither steps_per_s nor sim_s");
    TimeSeriesPlot plot(title + (steps ? "\nsimulated steps and 3D view frames per wall second" : "\nsimulation rate"));
    plot.setSeries(steps ? "steps/s" : "sim s/s", minutes, rate, TimeSeriesPlot::paletteColor(0),
                   TimeSeriesPlot::Style::LineAndMarkers);
    if (c.count("frames_per_s")) {
        // On the same axis, x 100 (about a hundred steps per frame). Soaks before 2026-12-21
        // counted frames in a log that stops at 100 000: the minutes after it (0 frames) and
        // the one it filled in are left out.
        const QVector<double>& f = c["frames_per_s"];
        QVector<double> at;
        for (int k = 0; k < wall.size(); ++k)
            if (f[k] > 0 && !(k + 1 < f.size() && f[k + 1] == 0)) {
                at.push_back(wall[k] / 60.0);
                fps.push_back(100.0 * c["frames_per_s"][k]);
            }
        if (!fps.isEmpty())
            plot.setSeries("frames/s x 100", at, fps, TimeSeriesPlot::paletteColor(1), TimeSeriesPlot::Style::Line);
    }
    double top = 0;
    for (double v : rate + fps)
        top = std::max(top, v);
    plot.setAxisScale(QwtPlot::yLeft, 0, top * 1.15);
    plot.setAxisTitles("wall time (min)", "per wall second");
    exportPlot(&plot, file, QSizeF(200, 100));
}
}  // namespace

int main(int argc, char** argv) {
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))  // it draws into files: no display needed
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    if (argc < 3 || argc > 4) {
        std::fprintf(stderr, "usage: hexafly_soak_figure SOAK.csv OUT_PREFIX [TITLE]\n");
        return 2;
    }
    const QString title = argc == 4 ? QString::fromLocal8Bit(argv[3]) : QString("Soak");
    try {
        Columns c = readCsv(QString::fromLocal8Bit(argv[1]));
        memoryFigure(c, title, QString::fromLocal8Bit(argv[2]) + "_memory.png");
        rateFigure(c, title, QString::fromLocal8Bit(argv[2]) + "_rate.png");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hexafly_soak_figure: %s\n", e.what());
        return 2;
    }
    return 0;
}
