#include "widgets/plots/decimating_curve.h"

#include <algorithm>
#include <cmath>
#include <qwt_painter.h>
#include <qwt_scale_map.h>

#include <QPainter>

namespace hexafly {

namespace {
// One pixel column's points, by index: the first, the lowest and highest on the canvas, the last.
struct Column {
    long key = 0;
    int first = -1, low = -1, high = -1, last = -1;
    QPointF pFirst, pLow, pHigh, pLast;

    void start(long k, int i, const QPointF& p) {
        key = k;
        first = low = high = last = i;
        pFirst = pLow = pHigh = pLast = p;
    }
    void add(int i, const QPointF& p) {
        if (p.y() < pLow.y()) {
            low = i;
            pLow = p;
        }
        if (p.y() > pHigh.y()) {
            high = i;
            pHigh = p;
        }
        last = i;
        pLast = p;
    }
    void appendTo(QPolygonF& out) const {
        std::pair<int, QPointF> pts[] = {{first, pFirst}, {low, pLow}, {high, pHigh}, {last, pLast}};
        std::sort(std::begin(pts), std::end(pts), [](const auto& a, const auto& b) { return a.first < b.first; });
        int previous = -1;
        for (const auto& [index, p] : pts)
            if (index != previous) {
                out.push_back(p);
                previous = index;
            }
    }
};
}  // namespace

QPolygonF DecimatingCurve::reducedPolyline(const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvasRect,
                                           int from, int to, bool* dense) const {
    QPolygonF out;
    if (dense)
        *dense = false;
    if (to <= from)
        return out;
    // Points beyond the canvas gather in one column on either side, so that the lines into
    // the canvas still start outside it.
    const long left = long(std::floor(canvasRect.left())) - 1, right = long(std::ceil(canvasRect.right())) + 1;
    out.reserve(int(4 * (right - left + 1)));
    Column col;
    long columns = 0, tall = 0;
    auto close = [&] {
        col.appendTo(out);
        ++columns;
        tall += col.pHigh.y() - col.pLow.y() > 3.0 ? 1 : 0;
    };
    double lastX = -INFINITY;
    for (int i = from; i <= to; ++i) {
        const QPointF s = sample(size_t(i));
        if (!std::isfinite(s.x()) || !std::isfinite(s.y()) || s.x() < lastX)
            return {};
        lastX = s.x();
        const QPointF p(xMap.transform(s.x()), yMap.transform(s.y()));
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
            return {};  // a degenerate scale
        const long key = long(std::floor(std::clamp(p.x(), double(left), double(right))));
        if (col.first < 0)
            col.start(key, i, p);
        else if (key != col.key) {
            close();
            col.start(key, i, p);
        } else {
            col.add(i, p);
        }
    }
    close();
    if (dense)
        *dense = 2 * tall > columns;
    return out;
}

void DecimatingCurve::drawLines(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap,
                                const QRectF& canvasRect, int from, int to) const {
    const double columns = std::max(1.0, canvasRect.width());
    if (brush().style() != Qt::NoBrush || double(to - from + 1) < kReduceAbovePerPixel * columns) {
        QwtPlotCurve::drawLines(painter, xMap, yMap, canvasRect, from, to);
        return;
    }
    bool dense = false;
    const QPolygonF line = reducedPolyline(xMap, yMap, canvasRect, from, to, &dense);
    if (line.isEmpty()) {
        QwtPlotCurve::drawLines(painter, xMap, yMap, canvasRect, from, to);
        return;
    }
    const bool antialiased = painter->testRenderHint(QPainter::Antialiasing);
    if (dense)
        painter->setRenderHint(QPainter::Antialiasing, false);
    QwtPainter::drawPolyline(painter, line);
    painter->setRenderHint(QPainter::Antialiasing, antialiased);
}

}  // namespace hexafly
