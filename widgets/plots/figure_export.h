// Writes a plot to PNG, SVG or PDF (by the file's suffix) with QwtPlotRenderer: no display
// needed. The file appears atomically (written to a temporary name, then renamed).
#pragma once

#include <functional>

#include <QByteArray>
#include <QSizeF>
#include <QString>

class QImage;
class QwtPlot;

namespace hexafly {

/// Throws std::runtime_error naming the file when it cannot be written.
void exportPlot(QwtPlot* plot, const QString& file, QSizeF sizeMm = QSizeF(180, 100), int dpi = 150);

/// The two halves of exportPlot, for writing off the interface thread: capture paints the plot
/// now (the thread that owns it) into memory and returns what encodes the file's bytes, which
/// may run on any thread. suffix: png, svg or pdf (else std::runtime_error naming file).
std::function<QByteArray()> captureFigure(QwtPlot* plot, const QString& file, QSizeF sizeMm = QSizeF(180, 100),
                                          int dpi = 150);
/// An image as PNG bytes (any thread).
QByteArray pngBytes(const QImage& image);
/// Writes bytes to file atomically (QSaveFile). Any thread. Throws std::runtime_error naming
/// the file and the reason.
void writeFileAtomically(const QString& file, const QByteArray& bytes);

}  // namespace hexafly
