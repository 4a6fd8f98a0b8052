// The decimating line curve draws what Qwt's own curve draws from every point: column by
// column the same vertical extent of ink (within a pen's tip), with a few points per pixel column instead of
// hundreds; a line whose x does not increase is drawn point by point.
#include <QImage>
#include <QPainter>
#include <QtTest>
#include <cmath>
#include <cstdint>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_map.h>

#include "widgets/plots/decimating_curve.h"

using namespace hexafly;

namespace {
constexpr int kW = 640, kH = 320;

// A noisy oscillation (a seeded linear congruential generator: no global RNG).
void fill(QVector<double>& x, QVector<double>& y, int n) {
    std::uint64_t s = 12345;
    for (int i = 0; i < n; ++i) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        const double noise = double(s >> 11) / double(1ULL << 53) - 0.5;
        x.push_back(10.0 * i / n);
        y.push_back(std::sin(2.0 * x.back()) + 0.3 * noise + (i % 5000 == 0 ? 0.8 : 0.0));
    }
}

QImage render(QwtPlotCurve* curve, const QVector<double>& x, const QVector<double>& y) {
    QwtPlot plot;
    plot.enableAxis(QwtPlot::yLeft, false);
    plot.enableAxis(QwtPlot::xBottom, false);
    plot.setCanvasBackground(Qt::white);
    plot.setAxisScale(QwtPlot::xBottom, 0, 10);
    plot.setAxisScale(QwtPlot::yLeft, -2, 2);
    curve->setPen(QPen(Qt::black, 1.5));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setSamples(x, y);
    curve->attach(&plot);
    plot.resize(kW, kH);
    plot.replot();
    return plot.canvas()->grab().toImage().convertToFormat(QImage::Format_Grayscale8);
}

// The topmost and bottommost inked row of every column (-1 where a column has no ink).
std::vector<std::pair<int, int>> extents(const QImage& img) {
    std::vector<std::pair<int, int>> e(std::size_t(img.width()), {-1, -1});
    for (int c = 0; c < img.width(); ++c)
        for (int r = 0; r < img.height(); ++r)
            if (qGray(img.pixel(c, r)) < 160) {
                if (e[std::size_t(c)].first < 0)
                    e[std::size_t(c)].first = r;
                e[std::size_t(c)].second = r;
            }
    return e;
}
}  // namespace

class TstDecimatingCurve : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void drawsTheSameInkAsEveryPoint() {
        QVector<double> x, y;
        fill(x, y, 120000);
        const QImage full = render(new QwtPlotCurve, x, y), reduced = render(new DecimatingCurve, x, y);
        QCOMPARE(full.size(), reduced.size());
        const auto a = extents(full), b = extents(reduced);
        int inked = 0, off = 0, worst = 0;
        for (std::size_t c = 2; c + 2 < a.size(); ++c) {  // the canvas frame's columns aside
            if (a[c].first < 0 && b[c].first < 0)
                continue;
            QVERIFY2(a[c].first >= 0 && b[c].first >= 0, qPrintable(QString("ink in one column %1 only").arg(c)));
            ++inked;
            const int d = std::max(std::abs(a[c].first - b[c].first), std::abs(a[c].second - b[c].second));
            worst = std::max(worst, d);
            off += d > 2 ? 1 : 0;
        }
        qInfo("%d inked columns, %d differ by more than 2 px, at most %d px", inked, off, worst);
        if (qEnvironmentVariableIsSet("HEXAFLY_TEST_IMAGES")) {
            full.save(qEnvironmentVariable("HEXAFLY_TEST_IMAGES") + "/full.png");
            reduced.save(qEnvironmentVariable("HEXAFLY_TEST_IMAGES") + "/reduced.png");
        }
        QVERIFY(inked > kW / 2);
        // Within twice the pen's width (a spike's tip ends in a cap in Qwt's chunked polylines,
        // in a join in the reduced one); a dropped spike would differ by tens of pixels.
        QVERIFY2(worst <= 3, qPrintable(QString("a column's ink differs by %1 px").arg(worst)));
        QVERIFY2(off <= inked / 20,
                 qPrintable(QString("%1 of %2 columns differ by more than 2 px").arg(off).arg(inked)));
    }

    void keepsAFewPointsPerColumn() {
        QVector<double> x, y;
        fill(x, y, 120000);
        DecimatingCurve curve;
        curve.setSamples(x, y);
        QwtScaleMap xm, ym;
        xm.setScaleInterval(0, 10);
        xm.setPaintInterval(0, kW);
        ym.setScaleInterval(-2, 2);
        ym.setPaintInterval(kH, 0);
        bool dense = false;
        const QPolygonF line = curve.reducedPolyline(xm, ym, QRectF(0, 0, kW, kH), 0, int(x.size()) - 1, &dense);
        QVERIFY2(dense, "the noisy line spans more than 3 px in most columns");
        QVERIFY(line.size() > kW);
        QVERIFY2(line.size() <= 4 * (kW + 3), qPrintable(QString::number(line.size())));
        QCOMPARE(line.front().x(), xm.transform(x.front()));
        QCOMPARE(line.back().y(), ym.transform(y.back()));
        // The highest and the lowest sample are kept.
        const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
        double top = 1e9, bottom = -1e9;
        for (const QPointF& p : line) {
            top = std::min(top, p.y());
            bottom = std::max(bottom, p.y());
        }
        QCOMPARE(top, ym.transform(*hi));
        QCOMPARE(bottom, ym.transform(*lo));
        // A smooth line as dense in samples is no band: drawn antialiased.
        QVector<double> sx, sy;
        for (int i = 0; i < 120000; ++i) {
            sx.push_back(10.0 * i / 120000);
            sy.push_back(std::sin(0.5 * sx.back()));
        }
        curve.setSamples(sx, sy);
        QVERIFY(!curve.reducedPolyline(xm, ym, QRectF(0, 0, kW, kH), 0, int(sx.size()) - 1, &dense).isEmpty());
        QVERIFY(!dense);
        // x going back (a phase portrait) or a gap (NaN): no reduction.
        QVector<double> px = {0, 1, 0.5, 2}, py = {0, 1, 0, 1};
        curve.setSamples(px, py);
        QVERIFY(curve.reducedPolyline(xm, ym, QRectF(0, 0, kW, kH), 0, 3).isEmpty());
        py[2] = std::nan("");
        px[2] = 1.5;
        curve.setSamples(px, py);
        QVERIFY(curve.reducedPolyline(xm, ym, QRectF(0, 0, kW, kH), 0, 3).isEmpty());
    }
};

QTEST_MAIN(TstDecimatingCurve)
#include "tst_decimating_curve.moc"
