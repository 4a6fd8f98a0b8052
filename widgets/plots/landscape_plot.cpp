#include "widgets/plots/landscape_plot.h"

#include <algorithm>
#include <cmath>
#include <qwt_color_map.h>
#include <qwt_matrix_raster_data.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_shapeitem.h>
#include <qwt_plot_spectrogram.h>
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QPen>
#include <QPainterPath>

#include "widgets/plots/plot_style.h"

namespace hexafly {

namespace {
QwtLinearColorMap* speedColorMap() {
    auto* m = new QwtLinearColorMap(QColor(30, 30, 120), QColor(250, 250, 60));
    m->addColorStop(0.33, QColor(40, 120, 200));
    m->addColorStop(0.66, QColor(60, 190, 120));
    return m;
}
}  // namespace

LandscapePlot::LandscapePlot(const QString& title, QWidget* parent) : QwtPlot(parent) {
    applyPlotStyle(this, title);
    setAxisTitle(QwtPlot::xBottom, "phi2 = lag of L2 behind L1 (deg)");
    setAxisTitle(QwtPlot::yLeft, "phi3 = lag of L3 behind L1 (deg)");
    setAxisScale(QwtPlot::xBottom, 0, 360, 60);
    setAxisScale(QwtPlot::yLeft, 0, 360, 60);
    setCanvasBackground(QColor(190, 190, 190));
}

void LandscapePlot::setGrid(int n, double stepDeg, const QVector<double>& values) {
    // Raster rows run along phi3 (y), columns along phi2 (x): transpose the phi2-major input.
    QVector<double> raster(n * n);
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double v = values[i * n + j];
            raster[j * n + i] = v;  // NaN (no data, the robot fell) stays transparent: canvas grey
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
    if (!(hi > lo))
        hi = lo + 1.0;
    auto* raster2 = new QwtMatrixRasterData;
    raster2->setValueMatrix(raster, n);
    raster2->setInterval(Qt::XAxis, QwtInterval(-stepDeg / 2, 360 - stepDeg / 2));
    raster2->setInterval(Qt::YAxis, QwtInterval(-stepDeg / 2, 360 - stepDeg / 2));
    raster2->setInterval(Qt::ZAxis, QwtInterval(lo, hi));
    auto* spec = new QwtPlotSpectrogram("speed");
    spec->setColorMap(speedColorMap());
    spec->setData(raster2);
    spec->attach(this);
    setAxisScale(QwtPlot::xBottom, -stepDeg / 2, 360 - stepDeg / 2, 60);
    setAxisScale(QwtPlot::yLeft, -stepDeg / 2, 360 - stepDeg / 2, 60);
    QwtScaleWidget* bar = axisWidget(QwtPlot::yRight);
    bar->setColorBarEnabled(true);
    bar->setColorMap(QwtInterval(lo, hi), speedColorMap());
    bar->setTitle("speed (BL/s)");
    setAxisScale(QwtPlot::yRight, lo, hi);
    enableAxis(QwtPlot::yRight);
}

// A labelled point on the map: a symbol and its name in bold white, on the first side of
// the point (the preferred one, then the others) where the name covers no earlier name.
void LandscapePlot::addLabelledPoint(double phi2, double phi3, QwtSymbol* symbol, const QString& label,
                                     Qt::Alignment preferred) {
    auto* m = new QwtPlotMarker(label);
    m->setValue(phi2, phi3);
    m->setSymbol(symbol);
    QwtText t(label);
    t.setColor(Qt::white);
    QFont f = t.font();
    f.setBold(true);
    t.setFont(f);
    m->setLabel(t);
    // The name's box in degrees, from the figures' scale (about 2 px per degree); enough to
    // tell sides apart, not a layout engine.
    const double w = 8.0 * double(label.size()) + 6.0, h = 14.0, gap = 5.0;
    auto box = [&](Qt::Alignment al) {
        const double x = al & Qt::AlignLeft ? phi2 - gap - w : phi2 + gap;
        const double y = al & Qt::AlignBottom ? phi3 - gap - h : phi3 + gap;
        return QRectF(x, y, w, h);
    };
    const Qt::Alignment sides[] = {preferred, Qt::AlignRight | Qt::AlignTop, Qt::AlignLeft | Qt::AlignTop,
                                   Qt::AlignRight | Qt::AlignBottom, Qt::AlignLeft | Qt::AlignBottom};
    Qt::Alignment chosen = preferred;
    for (Qt::Alignment al : sides) {
        const QRectF r = box(al);
        if (std::none_of(m_labelBoxes.begin(), m_labelBoxes.end(), [&](const QRectF& o) { return o.intersects(r); })) {
            chosen = al;
            break;
        }
    }
    m_labelBoxes.push_back(box(chosen));
    m->setLabelAlignment(chosen);
    m->attach(this);
}

void LandscapePlot::addMarker(double phi2, double phi3, const QString& label) {
    addLabelledPoint(phi2, phi3, new QwtSymbol(QwtSymbol::Diamond, QBrush(Qt::white), QPen(Qt::black), QSize(10, 10)),
                     label, Qt::AlignRight | Qt::AlignTop);
}

void LandscapePlot::addBox(double phi2Lo, double phi2Hi, double phi3Lo, double phi3Hi, const QString& label) {
    auto* box = new QwtPlotShapeItem(label);
    QPainterPath path;
    path.addRect(QRectF(QPointF(phi2Lo, phi3Lo), QPointF(phi2Hi, phi3Hi)));
    box->setShape(path);
    box->setPen(QPen(Qt::white, 2, Qt::DashLine));
    box->setBrush(Qt::NoBrush);
    box->setItemAttribute(QwtPlotItem::AutoScale, false);
    box->attach(this);
    auto* m = new QwtPlotMarker(label);
    m->setValue(phi2Lo, phi3Hi);
    QwtText t(label);
    t.setColor(Qt::white);
    m->setLabel(t);
    m->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);
    m->attach(this);
}

// The path in the order it was taken: a line through the points, broken where it wraps
// round the torus, with its start and end marked.
void LandscapePlot::setTrajectory(const QVector<double>& phi2, const QVector<double>& phi3) {
    const int n = std::min(phi2.size(), phi3.size());
    if (n == 0)
        return;
    const double lo = axisScaleDiv(QwtPlot::xBottom).lowerBound();  // the grid's first cell edge
    auto wrap = [lo](double v) {
        v = std::fmod(v - lo, 360.0);
        return (v < 0 ? v + 360.0 : v) + lo;
    };
    QVector<double> x, y;
    auto flush = [&] {
        if (x.isEmpty())
            return;
        auto* c = new QwtPlotCurve("trajectory");
        c->setStyle(QwtPlotCurve::Lines);
        c->setPen(QPen(QColor(230, 40, 40), 1.5));
        c->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(230, 40, 40)), QPen(Qt::black, 0.5), QSize(5, 5)));
        c->setSamples(x, y);
        c->attach(this);
        x.clear();
        y.clear();
    };
    for (int k = 0; k < n; ++k) {
        const double p2 = wrap(phi2[k]), p3 = wrap(phi3[k]);
        if (!x.isEmpty() && (std::fabs(p2 - x.back()) > 180 || std::fabs(p3 - y.back()) > 180))
            flush();  // wrapped round the torus: a new piece
        x.push_back(p2);
        y.push_back(p3);
    }
    flush();
    auto end = [this](double p2, double p3, QwtSymbol::Style style, const QColor& fill, const QString& label) {
        addLabelledPoint(p2, p3, new QwtSymbol(style, QBrush(fill), QPen(Qt::black, 1.5), QSize(11, 11)), label,
                         Qt::AlignLeft | Qt::AlignBottom);
    };
    end(wrap(phi2[0]), wrap(phi3[0]), QwtSymbol::Ellipse, QColor(60, 200, 90), "start");
    end(wrap(phi2[n - 1]), wrap(phi3[n - 1]), QwtSymbol::Rect, QColor(230, 40, 40), "end");
}

}  // namespace hexafly
