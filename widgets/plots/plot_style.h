// Shared look of hexafly's plots (title font, canvas), so figures and docks match.
#pragma once

#include <QString>
#include <qwt_plot.h>
#include <qwt_text.h>

namespace hexafly {

inline void applyPlotStyle(QwtPlot* plot, const QString& title) {
    QwtText t(title);
    QFont f = t.font();
    f.setPointSize(11);
    f.setBold(true);
    t.setFont(f);
    plot->setTitle(t);
    plot->setAutoReplot(false);
}

}  // namespace hexafly
