#include "widgets/plots/stepping_diagram_plot.h"

#include <qwt_interval_symbol.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_scale_draw.h>
#include <qwt_text.h>

#include <QPen>

#include "widgets/plots/plot_style.h"

namespace hexafly {

namespace {
// Row of each leg from the top: L1 L2 L3 R1 R2 R3, as in the paper's stepping diagrams.
int rowOfLeg(int leg) {
    return (leg % 2 == 0) ? leg / 2 : 3 + leg / 2;
}
const char* kRowNames[6] = {"L1", "L2", "L3", "R1", "R2", "R3"};

class LegScaleDraw : public QwtScaleDraw {
public:
    QwtText label(double v) const override {
        const int row = int(std::lround(v));
        return (row >= 0 && row < 6 && std::fabs(v - row) < 1e-6) ? QwtText(kRowNames[5 - row]) : QwtText();
    }
};

QVector<QPointF> intervals(double t0, double dt, const std::vector<std::array<bool, 6>>& flags, int leg) {
    QVector<QPointF> out;
    double start = -1;
    for (std::size_t k = 0; k < flags.size(); ++k) {
        const double t = t0 + double(k) * dt;
        if (flags[k][leg] && start < 0)
            start = t;
        if (!flags[k][leg] && start >= 0) {
            out.push_back({start, t});
            start = -1;
        }
    }
    if (start >= 0)
        out.push_back({start, t0 + double(flags.size()) * dt});
    return out;
}

void addBars(QwtPlot* plot, const QVector<QPointF>& iv, double y, int widthPx, const QColor& color) {
    QVector<QwtIntervalSample> samples;
    for (const QPointF& p : iv)
        samples.push_back(QwtIntervalSample(y, p.x(), p.y()));
    auto* c = new QwtPlotIntervalCurve;
    c->setOrientation(Qt::Horizontal);
    c->setStyle(QwtPlotIntervalCurve::NoCurve);
    auto* sym = new QwtIntervalSymbol(QwtIntervalSymbol::Box);
    sym->setWidth(widthPx);
    sym->setBrush(color);
    sym->setPen(QPen(color));
    c->setSymbol(sym);
    c->setSamples(samples);
    c->attach(plot);
}
}  // namespace

SteppingDiagramPlot::SteppingDiagramPlot(const QString& title, QWidget* parent) : QwtPlot(parent) {
    applyPlotStyle(this, title);
    setCanvasBackground(Qt::white);
    setAxisScaleDraw(QwtPlot::yLeft, new LegScaleDraw);
    setAxisScale(QwtPlot::yLeft, -0.6, 5.6, 1.0);
    setAxisMaxMinor(QwtPlot::yLeft, 0);
    setAxisTitle(QwtPlot::xBottom, "time (s)");
    setEmptyNote(this, true);
}

void SteppingDiagramPlot::setContacts(double t0, double dt, const std::vector<std::array<bool, 6>>& contact,
                                      const std::vector<std::array<bool, 6>>* commanded) {
    detachItems(QwtPlotItem::Rtti_PlotIntervalCurve, true);
    for (int leg = 0; leg < 6; ++leg) {
        const double y = 5 - rowOfLeg(leg);
        m_intervals[leg] = intervals(t0, dt, contact, leg);
        addBars(this, m_intervals[leg], y, 14, Qt::black);
        if (commanded)
            addBars(this, intervals(t0, dt, *commanded, leg), y - 0.38, 3, QColor(150, 150, 150));
    }
    setEmptyNote(this, contact.empty());
    if (!contact.empty())
        setAxisScale(QwtPlot::xBottom, t0, t0 + double(contact.size()) * dt);
}

}  // namespace hexafly
