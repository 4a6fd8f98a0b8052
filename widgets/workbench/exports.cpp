#include "widgets/workbench/exports.h"

#include <memory>
#include <stdexcept>

#include <QTextStream>
#include <QTimer>

#include "core/params/signals.h"
#include "widgets/plots/figure_export.h"
#include "widgets/plots/plot_data.h"
#include "widgets/workbench/background_writer.h"

namespace hexafly {

QByteArray samplesCsv(const std::deque<SimSample>& samples) {
    QString text;
    QTextStream out(&text);
    out.setRealNumberPrecision(9);
    CsvColumns cols;
    for (const char* n : {"t", "x", "y", "phi2", "phi3", "v_ref", "reflex"})
        cols.add(n);
    cols.perLeg("LEG.contact").perLeg("LEG.stance_cmd");
    for (int c = 0; c < kCommandCells; ++c)
        cols.add(std::string(commandCellName(c)) + ".x1");
    out << QString::fromStdString(cols.header());
    for (const SimSample& s : samples) {
        out << s.t << ',' << s.x << ',' << s.y << ',' << s.phi2 << ',' << s.phi3 << ',' << s.vRef << ',' << s.turning;
        for (bool b : s.contact)
            out << ',' << (b ? 1 : 0);
        for (bool b : s.stanceCommanded)
            out << ',' << (b ? 1 : 0);
        for (double x : s.cellX1)
            out << ',' << x;
        out << '\n';
    }
    out.flush();
    return text.toUtf8();
}

std::vector<ExportJob> exportJobs(const std::vector<std::pair<QwtPlot*, QString>>& plots,
                                  const std::deque<SimSample>& samples, const QString& dir) {
    std::vector<ExportJob> jobs;
    for (const auto& [plot, name] : plots) {
        for (const char* suffix : {".png", ".svg", ".pdf"}) {
            const QString file = dir + "/" + name + suffix;
            jobs.push_back({name + suffix, [plot = plot, file] { return captureFigure(plot, file); }});
        }
        jobs.push_back({name + ".csv", [plot = plot]() -> std::function<QByteArray()> {
                            const QByteArray csv = plotDataCsv(plot).toUtf8();
                            return [csv] { return csv; };
                        }});
    }
    jobs.push_back({"samples.csv", [samples]() -> std::function<QByteArray()> {  // a copy: the buffer moves on
                        return [samples] { return samplesCsv(samples); };
                    }});
    return jobs;
}

QStringList exportNow(const std::vector<ExportJob>& jobs, const QString& dir) {
    QStringList written;
    for (const ExportJob& j : jobs) {
        writeFileAtomically(dir + "/" + j.name, j.capture()());
        written << j.name;
    }
    return written;
}

namespace {
struct ExportRun {
    std::vector<ExportJob> jobs;
    QString dir;
    BackgroundWriter* writer;
    QObject* context;
    ExportProgress progress;
    std::size_t written = 0;
    bool failed = false;
};

void fail(const std::shared_ptr<ExportRun>& run, const QString& error) {
    if (run->failed)
        return;
    run->failed = true;
    if (run->progress.failed)
        run->progress.failed(error);
}

void captureNext(const std::shared_ptr<ExportRun>& run, std::size_t k) {
    if (run->failed || k == run->jobs.size())
        return;
    const ExportJob& job = run->jobs[k];
    std::function<QByteArray()> bytes;
    try {
        bytes = job.capture();
    } catch (const std::exception& e) {
        fail(run, QString::fromStdString(e.what()));
        return;
    }
    // The next plot is painted once this file is written: an export stops at its first failure.
    run->writer->write(run->dir + "/" + job.name, std::move(bytes), run->context, [run, k](const QString& error) {
        if (!error.isEmpty())
            return fail(run, error);
        ++run->written;
        if (run->progress.status)
            run->progress.status(run->written == run->jobs.size()
                                     ? QString("wrote %1 files to %2").arg(run->written).arg(run->dir)
                                     : QString("exporting plots: %1 of %2").arg(run->written).arg(run->jobs.size()));
        captureNext(run, k + 1);
    });
}
}  // namespace

void exportInBackground(std::vector<ExportJob> jobs, const QString& dir, BackgroundWriter& writer, QObject* context,
                        ExportProgress progress) {
    auto run = std::make_shared<ExportRun>(ExportRun{std::move(jobs), dir, &writer, context, std::move(progress)});
    captureNext(run, 0);
}

}  // namespace hexafly
