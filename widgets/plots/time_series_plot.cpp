#include "widgets/plots/time_series_plot.h"

#include <algorithm>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_shapeitem.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QPen>
#include <QResizeEvent>

#include "widgets/plots/decimating_curve.h"
#include "widgets/plots/plot_style.h"

namespace hexafly {

TimeSeriesPlot::TimeSeriesPlot(const QString& title, QWidget* parent) : QwtPlot(parent) {
    applyPlotStyle(this, title);
    setCanvasBackground(Qt::white);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QPen(QColor(220, 220, 220), 0, Qt::DotLine));
    grid->attach(this);
    insertLegend(new QwtLegend, QwtPlot::RightLegend);
    // The x axis ends where the data end (a scrolling buffer), not at the next round tick.
    axisScaleEngine(QwtPlot::xBottom)->setAttribute(QwtScaleEngine::Floating, true);
    setEmptyNote(this, true);
}

void TimeSeriesPlot::updateEmptyNote() {
    bool empty = true;
    for (const QwtPlotCurve* c : m_curves)
        empty = empty && c->dataSize() == 0;
    setEmptyNote(this, empty);
}

QColor TimeSeriesPlot::paletteColor(int i) {
    static const QColor colors[] = {
        QColor(31, 119, 180), QColor(255, 127, 14),  QColor(44, 160, 44),   QColor(214, 39, 40),  QColor(148, 103, 189),
        QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127), QColor(188, 189, 34), QColor(23, 190, 207)};
    return colors[i % 10];
}

QwtPlotCurve* TimeSeriesPlot::setSeries(const QString& name, const QVector<double>& x, const QVector<double>& y,
                                        const QColor& color, Style style, Qt::PenStyle pen) {
    QwtPlotCurve* curve = nullptr;
    for (QwtPlotCurve* c : m_curves)
        if (c->title().text() == name)
            curve = c;
    if (!curve) {
        curve = new DecimatingCurve(name);  // minutes of samples: a few points per pixel column
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        curve->attach(this);
        m_curves.push_back(curve);
    }
    curve->setPen(QPen(color, 1.5, pen));
    curve->setStyle(style == Style::Markers ? QwtPlotCurve::NoCurve
                    : style == Style::Steps ? QwtPlotCurve::Steps
                                            : QwtPlotCurve::Lines);
    if (style == Style::Markers || style == Style::LineAndMarkers)
        curve->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(color), QPen(color), QSize(5, 5)));
    else
        curve->setSymbol(nullptr);
    curve->setSamples(x, y);
    updateEmptyNote();
    return curve;
}

void TimeSeriesPlot::keepOnlySeries(const QStringList& keep) {
    QVector<QwtPlotCurve*> kept;
    for (QwtPlotCurve* c : m_curves) {
        if (keep.contains(c->title().text())) {
            kept.push_back(c);
        } else {
            c->detach();
            delete c;
        }
    }
    m_curves = kept;
    updateEmptyNote();
}

void TimeSeriesPlot::addHorizontalLine(double y, const QString& label, const QColor& color) {
    auto* m = new QwtPlotMarker(label);
    m->setLineStyle(QwtPlotMarker::HLine);
    m->setLinePen(QPen(color, 1.5, Qt::DashLine));
    m->setYValue(y);
    QwtText t(label);
    t.setColor(color);
    m->setLabel(t);
    m->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
    m->setItemAttribute(QwtPlotItem::Legend, false);
    m->attach(this);
}

void TimeSeriesPlot::addBand(double y0, double y1, const QColor& color) {
    auto* band = new QwtPlotShapeItem("band");
    QPainterPath path;
    path.addRect(QRectF(QPointF(-1e9, y0), QPointF(1e9, y1)));
    band->setShape(path);
    band->setBrush(color);
    band->setPen(QPen(Qt::NoPen));
    band->setItemAttribute(QwtPlotItem::Legend, false);
    band->setItemAttribute(QwtPlotItem::AutoScale, false);
    band->setZ(-1);
    band->attach(this);
}

void TimeSeriesPlot::resizeEvent(QResizeEvent* e) {
    QwtPlot::resizeEvent(e);  // lays out the canvas for the new size first
    const int x = std::clamp(canvas()->width() / 70, 2, 8), y = std::clamp(canvas()->height() / 28, 3, 8);
    // Minor ticks at least 6 px apart: a short plot's axis is otherwise a solid ladder of them.
    const int yMinor = std::clamp(canvas()->height() / (6 * y), 1, 5);
    if (x != axisMaxMajor(QwtPlot::xBottom) || y != axisMaxMajor(QwtPlot::yLeft) ||
        yMinor != axisMaxMinor(QwtPlot::yLeft)) {
        setAxisMaxMajor(QwtPlot::xBottom, x);  // labels ~5 digits wide
        setAxisMaxMajor(QwtPlot::yLeft, y);
        setAxisMaxMinor(QwtPlot::yLeft, yMinor);
        replot();
    }
}

void TimeSeriesPlot::setLegendVisible(bool on) {
    if (!on)
        insertLegend(nullptr);
    else if (!legend())
        insertLegend(new QwtLegend, m_legendBelow ? QwtPlot::BottomLegend : QwtPlot::RightLegend);
}

void TimeSeriesPlot::setLegendBelow(bool below) {
    m_legendBelow = below;
    if (legend())
        insertLegend(new QwtLegend, below ? QwtPlot::BottomLegend : QwtPlot::RightLegend);
}

void TimeSeriesPlot::setAxisTitles(const QString& x, const QString& y) {
    setAxisTitleOneLine(this, QwtPlot::xBottom, x);
    setAxisTitleOneLine(this, QwtPlot::yLeft, y);
}

}  // namespace hexafly
