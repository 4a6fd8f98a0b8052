#include "widgets/plots/figure_export.h"

#include <cmath>
#include <memory>
#include <qwt_plot.h>
#include <qwt_plot_renderer.h>
#include <stdexcept>

#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>

namespace hexafly {

namespace {
void render(QwtPlot* plot, QPainter* painter, const QRectF& rect) {
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    renderer.render(plot, painter, rect);
}
}  // namespace

std::function<QByteArray()> captureFigure(QwtPlot* plot, const QString& file, QSizeF sizeMm, int dpi) {
    const QString suffix = QFileInfo(file).suffix().toLower();
    if (suffix != "png" && suffix != "svg" && suffix != "pdf")
        throw std::runtime_error(file.toStdString() + ": figures are written as .png, .svg or .pdf");
    plot->replot();
    const double mmToInch = 1.0 / 25.4;
    const QRectF page(QPointF(0, 0), sizeMm * mmToInch * dpi);  // in device pixels at dpi
    if (suffix == "png") {
        auto image = std::make_shared<QImage>(page.size().toSize(), QImage::Format_ARGB32);
        const int dotsPerMeter = int(std::lround(dpi * mmToInch * 1000.0));
        image->setDotsPerMeterX(dotsPerMeter);
        image->setDotsPerMeterY(dotsPerMeter);
        image->fill(Qt::white);
        QPainter painter(image.get());
        render(plot, &painter, page);
        painter.end();
        return [image] { return pngBytes(*image); };  // compression is most of the cost: off the interface thread
    }
    auto bytes = std::make_shared<QByteArray>();
    QBuffer buffer(bytes.get());
    buffer.open(QIODevice::WriteOnly);
    if (suffix == "svg") {
        QSvgGenerator svg;
        svg.setTitle(plot->title().text());
        svg.setOutputDevice(&buffer);
        svg.setResolution(dpi);
        svg.setSize(page.size().toSize());
        svg.setViewBox(page);
        QPainter painter(&svg);
        render(plot, &painter, page);
    } else {
        QPdfWriter pdf(&buffer);
        pdf.setTitle(plot->title().text());
        pdf.setPageSize(QPageSize(sizeMm, QPageSize::Millimeter));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setResolution(dpi);
        QPainter painter(&pdf);
        render(plot, &painter, page);
    }
    return [bytes] { return *bytes; };
}

QByteArray pngBytes(const QImage& image) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

void writeFileAtomically(const QString& file, const QByteArray& bytes) {
    if (bytes.isEmpty())
        throw std::runtime_error(file.toStdString() + ": nothing to write (the figure could not be drawn)");
    QSaveFile f(file);
    if (!f.open(QIODevice::WriteOnly))
        throw std::runtime_error(file.toStdString() + ": cannot write (" + f.errorString().toStdString() + ")");
    if (f.write(bytes) != bytes.size() || !f.commit())
        throw std::runtime_error(file.toStdString() + ": write failed (" + f.errorString().toStdString() + ")");
}

void exportPlot(QwtPlot* plot, const QString& file, QSizeF sizeMm, int dpi) {
    writeFileAtomically(file, captureFigure(plot, file, sizeMm, dpi)());
}

}  // namespace hexafly
