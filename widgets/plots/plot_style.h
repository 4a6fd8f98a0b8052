// Shared look of hexafly's plots (title font, canvas, plain axis numbers), so figures and docks
// match.
#pragma once

#include <qwt_plot.h>
#include <qwt_scale_draw.h>
#include <qwt_text.h>

#include <QString>

namespace hexafly {

/// Axis labels as plain numbers: "1445", not the locale's "1,445" (which reads as a decimal).
class PlainScaleDraw : public QwtScaleDraw {
public:
    QwtText label(double v) const override { return QwtText(QString::number(v, 'g', 6)); }
};

/// Sets the title in the plots' title font.
inline void setPlotTitle(QwtPlot* plot, const QString& title) {
    QwtText t(title);
    QFont f = t.font();
    f.setPointSize(11);
    f.setBold(true);
    t.setFont(f);
    plot->setTitle(t);
}

/// Sets an axis title on one line: Qwt wraps a title to the axis's length, so that a short plot
/// read "BL/" over "s"; a title that does not fit is clipped at its ends instead.
inline void setAxisTitleOneLine(QwtPlot* plot, QwtPlot::Axis axis, const QString& title) {
    QwtText t(title);
    t.setRenderFlags(Qt::AlignHCenter | Qt::TextSingleLine);
    plot->setAxisTitle(axis, t);
}

/// An empty plot says so: "no data yet" in grey across its canvas and a 0-1 time axis (Qwt
/// scales an empty axis 0-1000, which reads as a time span with nothing in it). empty false
/// removes the note and gives the time axis back to autoscaling.
void setEmptyNote(QwtPlot* plot, bool empty);
bool showsEmptyNote(QwtPlot* plot);

inline void applyPlotStyle(QwtPlot* plot, const QString& title) {
    setPlotTitle(plot, title);
    plot->setAutoReplot(false);
    plot->setAxisScaleDraw(QwtPlot::xBottom, new PlainScaleDraw);
    plot->setAxisScaleDraw(QwtPlot::yLeft, new PlainScaleDraw);
    plot->setAxisMaxMajor(QwtPlot::xBottom, 6);
}

}  // namespace hexafly
