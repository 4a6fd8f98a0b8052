#include "widgets/workbench/compare_panel.h"

#include <cmath>
#include <algorithm>
#include <qwt_abstract_legend.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_layout.h>
#include <qwt_plot_marker.h>
#include <qwt_series_data.h>

#include <QPen>
#include <QScrollArea>
#include <QVBoxLayout>

#include "lab/studies/study.h"
#include "lab/studies/study_curves.h"
#include "widgets/plots/time_series_plot.h"

namespace hexafly {

namespace fs = std::filesystem;

namespace {

TimeSeriesPlot* comparePlot(const QString& title, const QString& y) {
    auto* p = new TimeSeriesPlot(title);
    p->setAxisTitles("time (s)", y);
    p->setLegendBelow(true);               // a study's names are long: under the plot they keep the canvas wide
    p->plotLayout()->setLegendRatio(0.8);  // and the plot grows with them (fitLegends), not a scroll bar
    p->setMinimumSize(240, 200);
    return p;
}

// Speed (BL/s) over the two cycles before frame f (planar displacement of the body).
double speedAt(const Recording& r, std::size_t f) {
    const double window = 2 * r.stepPeriodS();
    const std::size_t f0 = r.frameAt(r.time(f) - window);
    const double dt = r.time(f) - r.time(f0);
    if (dt < 0.5 * window)
        return std::nan("");
    const SimSample &a = r.sample(f0), &b = r.sample(f);
    return std::hypot(b.x - a.x, b.y - a.y) / dt / r.bodyLengthMm();
}

// One line per varied parameter (name=value), so that a legend under the plot keeps a narrow
// dock's width; "base" when nothing varies.
QString conditionName(const StudyDefinition& def, std::size_t c) {
    const std::vector<std::size_t> levels = def.levels(c);
    QStringList lines;
    for (std::size_t f = 0; f < def.factors.size(); ++f)
        lines << QString::fromStdString(def.factors[f].column + "=" + def.factors[f].texts[levels[f]]);
    return lines.isEmpty() ? QString("base") : lines.join('\n');
}

}  // namespace

ComparePanel::ComparePanel(QWidget* parent) : QWidget(parent) {
    // The three plots scroll in a short dock (an 800-px screen) instead of making the window
    // taller than the screen; with room they share it.
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* inner = new QWidget;
    auto* col = new QVBoxLayout(inner);
    col->setContentsMargins(0, 0, 0, 0);
    scroll->setWidget(inner);
    outer->addWidget(scroll);
    m_speed = comparePlot("Speed per iteration", "BL/s");
    m_phases = comparePlot("Phases (φ2 dark, φ3 light)", "deg");
    m_winner = comparePlot("Winning neuron", "neuron");
    m_winner->setAxisScale(QwtPlot::yLeft, 0.5, 9.5, 2);
    for (TimeSeriesPlot* p : {m_speed, m_phases, m_winner}) {
        col->addWidget(p, 1);
        auto* line = new QwtPlotMarker;
        line->setLineStyle(QwtPlotMarker::VLine);
        line->setLinePen(QPen(QColor(90, 90, 90), 1, Qt::DashLine));
        line->attach(p);
        m_timeLines.push_back(line);
    }
}

QString ComparePanel::uniqueLabel(const QString& title) {
    QString label = title;
    for (int n = 2; m_labels.contains(label); ++n)
        label = QString("%1 (%2)").arg(title).arg(n);
    m_labels.push_back(label);
    return label;
}

QString ComparePanel::addRecording(const Recording& r) {
    r.requireFrames();  // before anything is drawn or labelled
    const QString label = uniqueLabel(QString::fromStdString(r.title()));
    const QColor colour = TimeSeriesPlot::paletteColor(m_labels.size() - 1);
    QVector<double> t, v, p2, p3, win, ref;
    if (!r.iterations().empty()) {
        for (const LearnSample& s : r.iterations()) {
            const SimSample& at = r.sample(r.frameAt(s.it.tS));
            t.push_back(s.it.tS);
            v.push_back(s.it.speedBlS);
            ref.push_back(s.it.refBlS);
            p2.push_back(at.phi2);
            p3.push_back(at.phi3);
            win.push_back(s.it.winner + 1);
        }
    } else {  // no learning: every second of the run
        for (double s = r.startTime(); s <= r.endTime() + 1e-9; s += 1.0) {
            const std::size_t f = r.frameAt(s);
            t.push_back(r.time(f));
            v.push_back(speedAt(r, f));
            p2.push_back(r.sample(f).phi2);
            p3.push_back(r.sample(f).phi3);
        }
    }
    m_speed->setSeries(label, t, v, colour, TimeSeriesPlot::Style::LineAndMarkers);
    if (!m_referenceDrawn && !ref.isEmpty()) {
        m_speed->setSeries("reference", t, ref, QColor(200, 0, 0), TimeSeriesPlot::Style::Steps, Qt::DashLine);
        m_referenceDrawn = true;
    }
    // Markers: a phase wraps at 360 deg, where a line would draw a jump across the plot.
    m_phases->setSeries(label + " φ2", t, p2, colour.darker(130), TimeSeriesPlot::Style::Markers);
    m_phases->setSeries(label + " φ3", t, p3, colour.lighter(140), TimeSeriesPlot::Style::Markers);
    if (!win.isEmpty())
        m_winner->setSeries(label, t, win, colour, TimeSeriesPlot::Style::Markers);
    replotAll();
    return label;
}

int ComparePanel::addStudy(const fs::path& dir) {
    const StudyDefinition def = readStudyPlan(dir).definition;
    int drawn = 0;
    for (std::size_t c = 0; c < def.conditionCount(); ++c) {
        const LearningCurves lc = learningCurves(def, c, dir);
        if (lc.seeds.empty())
            continue;
        const QString label = uniqueLabel(conditionName(def, c) + QString(" (%1 seeds)").arg(lc.seeds.size()));
        const QColor colour = TimeSeriesPlot::paletteColor(m_labels.size() - 1);
        QVector<QwtIntervalSample> band;
        for (std::size_t k = 0; k < lc.t.size(); ++k)
            band.push_back(QwtIntervalSample(lc.t[k], lc.q25[k], lc.q75[k]));
        auto* iqr = new QwtPlotIntervalCurve(label + " interquartile band");
        iqr->setSamples(band);
        iqr->setPen(QPen(Qt::NoPen));
        QColor fill = colour;
        fill.setAlpha(70);
        iqr->setBrush(fill);
        iqr->setItemAttribute(QwtPlotItem::Legend, false);
        iqr->attach(m_speed);
        m_speed->setSeries(label, QVector<double>(lc.t.begin(), lc.t.end()),
                           QVector<double>(lc.median.begin(), lc.median.end()), colour, TimeSeriesPlot::Style::Line);
        ++drawn;
    }
    if (drawn > 0) {
        QwtText note("a study: the median over its seeds of 30-s bins, shaded between the quartiles");
        note.setColor(QColor(90, 90, 90));
        note.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
        m_speed->setFooter(note);
    }
    replotAll();
    return drawn;
}

void ComparePanel::clear() {
    for (TimeSeriesPlot* p : {m_speed, m_phases, m_winner}) {
        p->keepOnlySeries({});
        p->detachItems(QwtPlotItem::Rtti_PlotIntervalCurve, true);
    }
    m_speed->setFooter(QwtText());
    m_labels.clear();
    m_referenceDrawn = false;
    replotAll();
}

void ComparePanel::setTime(double t) {
    for (QwtPlotMarker* m : m_timeLines)
        m->setXValue(t);
    replotAll();
}

void ComparePanel::replotAll() {
    fitLegends();
    for (TimeSeriesPlot* p : {m_speed, m_phases, m_winner})
        p->replot();
}

void ComparePanel::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    fitLegends();
}

void ComparePanel::fitLegends() {
    // The legend's rows at this width plus a canvas of 150 px; the panel scrolls when the sum of
    // the three is taller than the dock (a study of many conditions).
    for (TimeSeriesPlot* p : {m_speed, m_phases, m_winner}) {
        const QwtAbstractLegend* legend = p->legend();
        const int rows = legend ? legend->heightForWidth(p->width()) : 0;
        p->setMinimumHeight(std::max(200, 150 + std::max(rows, 0) + p->footer().textSize().toSize().height()));
    }
}

}  // namespace hexafly
