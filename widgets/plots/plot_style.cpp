#include "widgets/plots/plot_style.h"

#include <qwt_plot_textlabel.h>

namespace hexafly {

namespace {
const char* const kEmptyNoteTitle = "hexafly: no data yet";

QwtPlotTextLabel* emptyNoteOf(QwtPlot* plot) {
    for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotTextLabel))
        if (item->title().text() == kEmptyNoteTitle)
            return static_cast<QwtPlotTextLabel*>(item);
    return nullptr;
}
}  // namespace

void setEmptyNote(QwtPlot* plot, bool empty) {
    QwtPlotTextLabel* note = emptyNoteOf(plot);
    if (empty && !note) {
        note = new QwtPlotTextLabel;
        note->setTitle(QwtText(kEmptyNoteTitle));
        QwtText text("no data yet");
        text.setColor(QColor(150, 150, 150));
        text.setRenderFlags(Qt::AlignCenter);
        note->setText(text);
        note->setItemAttribute(QwtPlotItem::Legend, false);
        note->attach(plot);
        plot->setAxisScale(QwtPlot::xBottom, 0, 1);
    } else if (!empty && note) {
        note->detach();
        delete note;
        plot->setAxisAutoScale(QwtPlot::xBottom, true);
    }
}

bool showsEmptyNote(QwtPlot* plot) {
    return emptyNoteOf(plot) != nullptr;
}

}  // namespace hexafly
