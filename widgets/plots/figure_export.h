// Writes a plot to PNG, SVG or PDF (by the file's suffix) with QwtPlotRenderer: no display
// needed. The file appears atomically (rendered to a temporary name, then renamed).
#pragma once

#include <QSizeF>
#include <QString>

class QwtPlot;

namespace hexafly {

/// Throws std::runtime_error naming the file when it cannot be written.
void exportPlot(QwtPlot* plot, const QString& file, QSizeF sizeMm = QSizeF(180, 100), int dpi = 150);

}  // namespace hexafly
