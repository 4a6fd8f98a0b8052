#include "plots/figure_export.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <qwt_plot.h>
#include <qwt_plot_renderer.h>
#include <stdexcept>
#include <unistd.h>

namespace hexafly {

void exportPlot(QwtPlot* plot, const QString& file, QSizeF sizeMm, int dpi) {
    const QFileInfo info(file);
    const QString suffix = info.suffix().toLower();
    if (suffix != "png" && suffix != "svg" && suffix != "pdf")
        throw std::runtime_error(file.toStdString() + ": figures are written as .png, .svg or .pdf");
    const QString temp =
        info.dir().filePath("." + info.completeBaseName() + ".tmp-" + QString::number(::getpid()) + "." + suffix);
    plot->replot();
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    renderer.renderDocument(plot, temp, suffix, sizeMm, dpi);
    if (!QFileInfo::exists(temp))
        throw std::runtime_error(file.toStdString() + ": cannot write the figure");
    QFile::remove(file);
    if (!QFile::rename(temp, file)) {
        QFile::remove(temp);
        throw std::runtime_error(file.toStdString() + ": cannot move the figure into place");
    }
}

}  // namespace hexafly
