#include "widgets/plots/motor_map_plot.h"

#include <algorithm>
#include <cmath>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QPen>
#include <QWidget>

#include "widgets/plots/plot_style.h"

namespace hexafly {

namespace {
// Blue for negative errors (too slow), white near zero, red for positive (too fast).
QColor errorColor(double e, double range) {
    const double u = std::clamp(e / range, -1.0, 1.0);
    if (u < 0)
        return QColor::fromRgbF(1.0 + u, 1.0 + u * 0.6, 1.0);
    return QColor::fromRgbF(1.0, 1.0 - u * 0.6, 1.0 - u);
}
}  // namespace

MotorMapPlot::MotorMapPlot(const QString& title, QWidget* parent) : QwtPlot(parent) {
    applyPlotStyle(this, title);
    setCanvasBackground(Qt::white);
    enableAxis(QwtPlot::xBottom, false);
    enableAxis(QwtPlot::yLeft, false);
    setEmptyNote(this, true);  // until a map is drawn (the Motor Map off, no map loaded)
}

void MotorMapPlot::setMap(int rows, int cols, const std::vector<double>& wIn, const std::vector<double>& wOut2,
                          const std::vector<double>& wOut3, int winner, bool tiles) {
    detachItems(QwtPlotItem::Rtti_PlotMarker, true);
    detachItems(QwtPlotItem::Rtti_PlotCurve, true);
    const int n = std::min<int>(rows * cols, int(wIn.size()));
    double maxOut = 1e-9;
    for (int i = 0; i < n; ++i)
        maxOut = std::max(maxOut, std::hypot(wOut2[i], wOut3[i]));
    // Discs fill about 40 % of a lattice cell's smaller side on the canvas, so the lattice reads
    // in a small dock and in a large figure alike.
    const QSize canvasSize = canvas()->size();
    const int disc = std::clamp(
        int(0.4 * std::min(canvasSize.width() / std::max(cols, 1), canvasSize.height() / std::max(rows, 1))), 12, 48);
    for (int i = 0; i < n; ++i) {
        const double x = i % cols, y = tiles ? i / cols : rows - 1 - i / cols;
        auto* m = new QwtPlotMarker;
        m->setValue(x, y);
        // A tile's input weights are where it lies, not a speed error: no error colour.
        const QColor fill = tiles ? QColor(235, 235, 235) : errorColor(wIn[i], 0.4);
        m->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(fill),
                                   QPen(i == winner ? Qt::black : QColor(120, 120, 120), i == winner ? 4 : 1),
                                   QSize(disc, disc)));
        // The numbers under the disc when a lattice cell has room for two lines, else the error
        // (or the tile's centre) only.
        const bool roomy = canvasSize.height() / std::max(rows, 1) >= 64;
        const QString what = tiles ? QString("at %1°, %2°")
                                         .arg((i % cols + 0.5) * 360.0 / cols, 0, 'f', 0)
                                         .arg((i / cols + 0.5) * 360.0 / rows, 0, 'f', 0)
                                   : QString("e %1").arg(wIn[i], 0, 'f', 2);
        QwtText label(roomy ? what + QString("\n(%1°, %2°)").arg(wOut2[i], 0, 'f', 0).arg(wOut3[i], 0, 'f', 0) : what);
        QFont f = label.font();
        f.setPointSize(disc >= 30 ? 8 : 7);
        label.setFont(f);
        m->setLabel(label);
        m->setLabelAlignment(Qt::AlignBottom);
        m->attach(this);
        // Output weights as an arrow (dphi2 right, dphi3 up), longest = 0.4 lattice units.
        const double s = 0.4 / maxOut;
        auto* arrow = new QwtPlotCurve;
        arrow->setPen(QPen(QColor(20, 20, 20), 2));
        arrow->setSamples(QVector<double>{x, x + s * wOut2[i]}, QVector<double>{y, y + s * wOut3[i]});
        arrow->attach(this);
    }
    m_drawn = n;
    m_data = {rows,
              std::max(cols, 1),
              std::vector<double>(wIn.begin(), wIn.begin() + n),
              std::vector<double>(wOut2.begin(), wOut2.begin() + n),
              std::vector<double>(wOut3.begin(), wOut3.begin() + n),
              winner,
              tiles};
    setEmptyNote(this, n == 0);
    setAxisScale(QwtPlot::xBottom, -0.7, cols - 0.3);
    setAxisScale(QwtPlot::yLeft, -0.8, rows - 0.3);
}

}  // namespace hexafly
