#include "widgets/plots/box_plot.h"

#include <algorithm>
#include <cmath>
#include <qwt_plot_grid.h>
#include <qwt_plot_item.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include <QPainter>

#include "widgets/plots/plot_style.h"

namespace hexafly {

namespace {

struct BoxStats {
    double lo, q25, median, q75, hi;
    QVector<double> points;
};

BoxStats statsOf(QVector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    BoxStats s{};
    s.points = v;
    if (v.isEmpty())
        return s;
    std::sort(v.begin(), v.end());
    auto q = [&](double p) {
        const double h = (v.size() - 1) * p;
        const int lo = int(std::floor(h)), hi = std::min(lo + 1, int(v.size()) - 1);
        return v[lo] + (h - lo) * (v[hi] - v[lo]);
    };
    s = {v.front(), q(0.25), q(0.5), q(0.75), v.back(), s.points};
    return s;
}

class BoxItem : public QwtPlotItem {
public:
    explicit BoxItem(QVector<BoxStats> boxes) : m_boxes(std::move(boxes)) { setZ(20); }
    int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem; }
    void draw(QPainter* p, const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF&) const override {
        p->setRenderHint(QPainter::Antialiasing, true);
        for (int i = 0; i < m_boxes.size(); ++i) {
            const BoxStats& b = m_boxes[i];
            if (b.points.isEmpty())
                continue;
            const double x = xMap.transform(i), w = std::fabs(xMap.transform(i + 0.3) - x);
            auto y = [&](double v) { return yMap.transform(v); };
            p->setPen(QPen(QColor(60, 60, 60), 1.2));
            p->drawLine(QPointF(x, y(b.lo)), QPointF(x, y(b.q25)));
            p->drawLine(QPointF(x, y(b.q75)), QPointF(x, y(b.hi)));
            p->drawLine(QPointF(x - w / 2, y(b.lo)), QPointF(x + w / 2, y(b.lo)));
            p->drawLine(QPointF(x - w / 2, y(b.hi)), QPointF(x + w / 2, y(b.hi)));
            p->setBrush(QColor(31, 119, 180, 70));
            p->drawRect(QRectF(QPointF(x - w, y(b.q75)), QPointF(x + w, y(b.q25))));
            p->setPen(QPen(QColor(214, 39, 40), 2.0));
            p->drawLine(QPointF(x - w, y(b.median)), QPointF(x + w, y(b.median)));
            p->setPen(Qt::NoPen);
            p->setBrush(QColor(0, 0, 0, 150));
            for (int k = 0; k < b.points.size(); ++k) {  // a deterministic spread, no random jitter
                const double dx = w * 0.8 * (((k * 37) % 11) / 10.0 - 0.5);
                p->drawEllipse(QPointF(x + dx, y(b.points[k])), 2.2, 2.2);
            }
        }
    }

private:
    QVector<BoxStats> m_boxes;
};

class LabelDraw : public QwtScaleDraw {
public:
    explicit LabelDraw(QStringList labels) : m_labels(std::move(labels)) {}
    QwtText label(double v) const override {
        const int i = int(std::lround(v));
        return std::fabs(v - i) < 1e-6 && i >= 0 && i < m_labels.size() ? QwtText(m_labels[i]) : QwtText();
    }

private:
    QStringList m_labels;
};

}  // namespace

BoxPlot::BoxPlot(const QString& title, QWidget* parent) : QwtPlot(parent) {
    applyPlotStyle(this, title);
    setCanvasBackground(Qt::white);
    auto* grid = new QwtPlotGrid;
    grid->enableX(false);
    grid->setMajorPen(QPen(QColor(220, 220, 220), 0, Qt::DotLine));
    grid->attach(this);
}

void BoxPlot::setGroups(const QStringList& labels, const QVector<QVector<double>>& values) {
    QVector<BoxStats> boxes;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& v : values) {
        boxes.push_back(statsOf(v));
        if (!boxes.back().points.isEmpty()) {
            lo = std::min(lo, boxes.back().lo);
            hi = std::max(hi, boxes.back().hi);
        }
    }
    m_groups = int(values.size());
    (new BoxItem(boxes))->attach(this);
    setAxisScaleDraw(QwtPlot::xBottom, new LabelDraw(labels));
    setAxisScale(QwtPlot::xBottom, -0.6, m_groups - 0.4, 1.0);
    setAxisMaxMinor(QwtPlot::xBottom, 0);
    if (std::isfinite(lo)) {
        const double pad = hi > lo ? 0.08 * (hi - lo) : std::max(0.05 * std::fabs(hi), 0.01);
        setAxisScale(QwtPlot::yLeft, lo - pad, hi + pad);
    }
    replot();
}

void BoxPlot::setAxisTitle(const QString& y) {
    QwtPlot::setAxisTitle(QwtPlot::yLeft, y);
}

}  // namespace hexafly
