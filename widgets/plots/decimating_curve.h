// A line curve that draws at most a few points per pixel column. A plot holding minutes of
// samples (the workbench keeps up to 600 s at 10 ms: 60 000 points per line, 18 lines in the
// CNN panel) otherwise strokes every point, antialiased, at each refresh; with x increasing,
// each pixel column's first, lowest, highest and last point draw the same picture (the M4
// reduction) at a cost set by the plot's width; a line that oscillates within most columns
// (a band of ink) is drawn without antialiasing. The curve's data stay whole: exports and
// figures read them unchanged.
#pragma once

#include <qwt_plot_curve.h>

#include <QPolygonF>

namespace hexafly {

class DecimatingCurve : public QwtPlotCurve {
public:
    using QwtPlotCurve::QwtPlotCurve;
    /// Points per pixel column above which a line is reduced (below it, drawn as Qwt does).
    static constexpr double kReduceAbovePerPixel = 4.0;
    /// The canvas polyline for samples [from, to]: per pixel column the first, lowest, highest
    /// and last, in their order; empty when x is not increasing or a value is not finite
    /// (then the curve is drawn point by point).
    /// dense (optional): set to whether most columns span more than 3 px (the line oscillates
    /// within a column: a band of ink, drawn without antialiasing, which costs ~5x as much
    /// for full-height strokes and changes nothing one can see in a band).
    QPolygonF reducedPolyline(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvasRect, int from,
                              int to, bool* dense = nullptr) const;

protected:
    void drawLines(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvasRect,
                   int from, int to) const override;
};

}  // namespace hexafly
