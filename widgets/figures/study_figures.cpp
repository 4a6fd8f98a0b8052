#include "widgets/figures/study_figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <qwt_plot_intervalcurve.h>
#include <qwt_series_data.h>

#include <QColor>
#include <QPen>

#include "core/cpg/gait.h"
#include "core/io/csv.h"
#include "lab/studies/study_curves.h"
#include "lab/studies/study_stats.h"
#include "widgets/plots/box_plot.h"
#include "widgets/plots/figure_export.h"
#include "widgets/plots/landscape_plot.h"
#include "widgets/plots/time_series_plot.h"

namespace hexafly {

namespace fs = std::filesystem;

namespace {

using Table = CsvTable;

double number(const std::string& s) {
    return s.empty() ? std::nan("") : std::strtod(s.c_str(), nullptr);
}

std::string conditionLabel(const StudyDefinition& def, std::size_t c) {
    const fs::path run = def.runFolder(c * def.seeds.size());
    return run.parent_path().filename().string();
}

// Every seed's speed per iteration, and the median / IQR of the seeds' 30-s bin means.
std::string learningCurve(const StudyDefinition& def, std::size_t c, const fs::path& dir) {
    const LearningCurves lc = learningCurves(def, c, dir);
    TimeSeriesPlot plot(QString("Learning curves, %1 (%2 seeds)\nmedian and interquartile band")
                            .arg(QString::fromStdString(conditionLabel(def, c)))
                            .arg(def.seeds.size()));
    auto q = [](const std::vector<double>& v) { return QVector<double>(v.begin(), v.end()); };
    for (const SeedCurve& s : lc.seeds)
        plot.setSeries(QString("seed %1").arg(s.seed), q(s.t), q(s.speed), QColor(150, 150, 150, 110));
    QVector<QwtIntervalSample> band;
    for (std::size_t k = 0; k < lc.t.size(); ++k)
        band.push_back(QwtIntervalSample(lc.t[k], lc.q25[k], lc.q75[k]));
    auto* iqr = new QwtPlotIntervalCurve("interquartile band");
    iqr->setSamples(band);
    iqr->setPen(QPen(Qt::NoPen));
    iqr->setBrush(QColor(31, 119, 180, 90));
    iqr->attach(&plot);
    plot.setSeries("median (30-s bins)", q(lc.t), q(lc.median), QColor(31, 119, 180), TimeSeriesPlot::Style::Line);
    if (!lc.seeds.empty() && !lc.seeds.front().t.empty() && std::isfinite(lc.seeds.front().reference.front()))
        plot.setSeries("reference", q(lc.seeds.front().t), q(lc.seeds.front().reference), QColor(200, 0, 0),
                       TimeSeriesPlot::Style::Steps, Qt::DashLine);
    plot.setLegendVisible(false);
    plot.setAxisTitles("time (s)", "speed (BL/s)");
    const fs::path file = dir / "figures" / ("curve_" + conditionLabel(def, c) + ".png");
    exportPlot(&plot, QString::fromStdString(file.string()));
    return file.string();
}

std::string boxPlot(const StudyDefinition& def, const Table& t, int col, const fs::path& dir) {
    const std::string name = t.header[col];
    QStringList labels;
    QVector<QVector<double>> groups(int(def.conditionCount()));
    for (std::size_t c = 0; c < def.conditionCount(); ++c)
        labels << QString::fromStdString(conditionLabel(def, c));
    const std::size_t nf = def.factors.size();
    for (const auto& row : t.rows) {
        std::size_t cond = 0;
        for (std::size_t i = 0; i < nf; ++i) {
            const auto& texts = def.factors[i].texts;
            cond = cond * texts.size() + std::size_t(std::find(texts.begin(), texts.end(), row[i]) - texts.begin());
        }
        if (cond < def.conditionCount() && col < int(row.size()))
            groups[int(cond)].push_back(number(row[col]));
    }
    BoxPlot plot(QString("%1 (%2 seeds per box)").arg(QString::fromStdString(name)).arg(def.seeds.size()));
    plot.setGroups(labels, groups);
    plot.setAxisTitle(QString::fromStdString(name));
    const fs::path file = dir / "figures" / ("box_" + name + ".png");
    exportPlot(&plot, QString::fromStdString(file.string()), QSizeF(std::max(130.0, 35.0 * labels.size()), 95));
    return file.string();
}

// A landscape study's condition: the mean speed over the seeds (grey: fell in some seed) and
// the per-point standard deviation, from landscape_<condition>.csv.
std::vector<std::string> landscapeFigures(const StudyDefinition& def, std::size_t c, const fs::path& dir) {
    const std::string label = conditionLabel(def, c);
    const Table t = readCsvTable(dir / ("landscape_" + label + ".csv"));
    const int cs = t.column("seeds"), cu = t.column("upright_seeds"), cm = t.column("speed_mean_bl_s"),
              cd = t.column("speed_sd_bl_s");
    const int n = int(std::lround(std::sqrt(double(t.rows.size()))));
    if (cs < 0 || cu < 0 || cm < 0 || cd < 0 || n < 2 || std::size_t(n) * std::size_t(n) != t.rows.size())
        return {};
    QVector<double> mean, sd;
    for (const auto& row : t.rows) {
        const bool upright = row[cs] == row[cu];
        mean.push_back(upright ? number(row[cm]) : std::nan(""));
        sd.push_back(upright ? number(row[cd]) : std::nan(""));
    }
    std::vector<std::string> files;
    auto draw = [&](const QString& what, const QVector<double>& v, const std::string& name) {
        LandscapePlot plot(QString("%1 over %2 seeds (%3; grey: fell)")
                               .arg(what)
                               .arg(def.seeds.size())
                               .arg(QString::fromStdString(label)));
        plot.setGrid(n, 360.0 / n, v);
        for (Gait g : {Gait::G1, Gait::G2, Gait::G3})
            plot.addMarker(gaitPhases(g).phi2, gaitPhases(g).phi3, gaitName(g));
        const fs::path file = dir / "figures" / (name + "_" + label + ".png");
        exportPlot(&plot, QString::fromStdString(file.string()), QSizeF(160, 130));
        files.push_back(file.string());
    };
    draw("Speed (BL/s), mean", mean, "landscape_mean");
    draw("Speed SD (BL/s)", sd, "landscape_sd");
    return files;
}

}  // namespace

std::vector<std::string> writeStudyFigures(const StudyDefinition& def, const fs::path& dir) {
    fs::create_directories(dir / "figures");
    std::vector<std::string> files;
    if (isLearningKind(def.kind))
        for (std::size_t c = 0; c < def.conditionCount(); ++c)
            files.push_back(learningCurve(def, c, dir));
    if (def.kind == ExperimentKind::Landscape)
        for (std::size_t c = 0; c < def.conditionCount(); ++c)
            for (const std::string& f : landscapeFigures(def, c, dir))
                files.push_back(f);
    const Table t = readCsvTable(dir / "study.csv");
    for (int col = int(def.factors.size()) + 2; col < int(t.header.size()); ++col)
        files.push_back(boxPlot(def, t, col, dir));
    return files;
}

}  // namespace hexafly
