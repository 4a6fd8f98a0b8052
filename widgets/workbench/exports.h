// File ▸ Export plots: every plot as PNG, SVG and PDF and its data as CSV, and the buffered
// samples as samples.csv. Each plot is painted on the interface thread (Qwt's items live
// there), one per turn of the event loop; encoding and writing happen on a BackgroundWriter.
#pragma once

#include <deque>
#include <functional>
#include <utility>
#include <vector>

#include <QByteArray>
#include <QString>
#include <QStringList>

#include "physics/recording/plot_samples.h"

class QObject;
class QwtPlot;

namespace hexafly {

class BackgroundWriter;

/// The samples as CSV text: t, x, y, phases, reference, reflex, each leg's contact and
/// commanded stance, the command cells' x1.
QByteArray samplesCsv(const std::deque<SimSample>& samples);

/// One file of an export: its name, and capture, which runs on the interface thread, takes
/// what is drawn now and returns what makes the file's bytes (any thread; throws
/// std::runtime_error naming the file).
struct ExportJob {
    QString name;
    std::function<std::function<QByteArray()>()> capture;
};
std::vector<ExportJob> exportJobs(const std::vector<std::pair<QwtPlot*, QString>>& plots,
                                  const std::deque<SimSample>& samples, const QString& dir);
/// Writes every job now, on this thread; returns the names written. Throws std::runtime_error
/// on the first failure (naming the file).
QStringList exportNow(const std::vector<ExportJob>& jobs, const QString& dir);

struct ExportProgress {
    std::function<void(const QString& status)> status;  ///< "exporting plots: 3 of 33", then "wrote 33 files to DIR"
    std::function<void(const QString& error)> failed;   ///< the first failure; the export stops
};
/// Captures a job on context's thread and hands it to writer; the next is captured once that
/// file is written (so the interface thread paints one plot per turn of its event loop, and
/// nothing follows a failure). The callbacks run on context's thread.
void exportInBackground(std::vector<ExportJob> jobs, const QString& dir, BackgroundWriter& writer, QObject* context,
                        ExportProgress progress);

}  // namespace hexafly
