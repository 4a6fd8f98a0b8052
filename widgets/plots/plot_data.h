// A plot's data as CSV, and the right-click "Export figure / Export data" menu every plot in
// the workbench carries. Time-series plots write one row per point (series, x, y); the stepping
// diagram one row per stance bar; the Motor Map lattice one row per neuron. Files are written
// atomically (QSaveFile): a failed export never leaves a half-written file.
#pragma once

#include <QString>

class QwtPlot;

namespace hexafly {

/// The plot's data as CSV text (header line first).
QString plotDataCsv(const QwtPlot* plot);
/// Writes plotDataCsv() to file. Throws std::runtime_error naming the file on failure.
void exportPlotData(const QwtPlot* plot, const QString& file);
/// Adds a context menu to the plot: export the figure (PNG, SVG or PDF by suffix) or its data
/// (CSV); baseName is the suggested file name without suffix. Errors show in a message box.
void addExportMenu(QwtPlot* plot, const QString& baseName);

}  // namespace hexafly
