#include "widgets/plots/plot_data.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <stdexcept>

#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSaveFile>
#include <QTextStream>

#include "widgets/plots/figure_export.h"
#include "widgets/plots/motor_map_plot.h"
#include "widgets/plots/stepping_diagram_plot.h"

namespace hexafly {

namespace {
QString quoted(QString s) {
    if (s.contains(',') || s.contains('"')) {
        s.replace("\"", "\"\"");
        return "\"" + s + "\"";
    }
    return s;
}
}  // namespace

QString plotDataCsv(const QwtPlot* plot) {
    QString text;
    QTextStream out(&text);
    out.setRealNumberPrecision(9);
    if (const auto* steps = dynamic_cast<const SteppingDiagramPlot*>(plot)) {
        static const char* legs[6] = {"L1", "R1", "L2", "R2", "L3", "R3"};
        out << "leg,stance_start_s,stance_end_s\n";
        for (int leg = 0; leg < 6; ++leg)
            for (const QPointF& iv : steps->stanceIntervals(leg))
                out << legs[leg] << ',' << iv.x() << ',' << iv.y() << '\n';
        return text;
    }
    if (const auto* map = dynamic_cast<const MotorMapPlot*>(plot)) {
        out << "neuron,row,col,w_in,w_out_phi2_deg,w_out_phi3_deg,winner\n";
        const MotorMapPlot::Data& d = map->data();
        for (int i = 0; i < int(d.wIn.size()); ++i)
            out << i + 1 << ',' << i / d.cols << ',' << i % d.cols << ',' << d.wIn[i] << ',' << d.wOut2[i] << ','
                << d.wOut3[i] << ',' << (i == d.winner ? 1 : 0) << '\n';
        return text;
    }
    const QString xName = plot->axisTitle(QwtPlot::xBottom).text();
    const QString yName = plot->axisTitle(QwtPlot::yLeft).text();
    out << "series," << quoted(xName.isEmpty() ? "x" : xName) << ',' << quoted(yName.isEmpty() ? "y" : yName) << '\n';
    for (const QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve)) {
        const auto* curve = static_cast<const QwtPlotCurve*>(item);
        const QString name = quoted(curve->title().text());
        for (std::size_t i = 0; i < curve->dataSize(); ++i) {
            const QPointF p = curve->sample(int(i));
            out << name << ',' << p.x() << ',' << p.y() << '\n';
        }
    }
    return text;
}

void exportPlotData(const QwtPlot* plot, const QString& file) {
    QSaveFile f(file);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text))
        throw std::runtime_error(file.toStdString() + ": cannot write (" + f.errorString().toStdString() + ")");
    const QByteArray bytes = plotDataCsv(plot).toUtf8();
    if (f.write(bytes) != bytes.size() || !f.commit())
        throw std::runtime_error(file.toStdString() + ": write failed (" + f.errorString().toStdString() + ")");
}

void addExportMenu(QwtPlot* plot, const QString& baseName) {
    plot->setContextMenuPolicy(Qt::CustomContextMenu);
    QObject::connect(plot, &QWidget::customContextMenuRequested, plot, [plot, baseName](const QPoint& at) {
        QMenu menu(plot);
        QAction* figure = menu.addAction("Export figure (PNG, SVG, PDF)…");
        QAction* data = menu.addAction("Export data (CSV)…");
        QAction* chosen = menu.exec(plot->mapToGlobal(at));
        try {
            if (chosen == figure) {
                QString filter = "PNG image (*.png)";
                const QString f = QFileDialog::getSaveFileName(
                    plot, "Export figure", baseName + ".png",
                    "PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)", &filter);
                if (!f.isEmpty())
                    exportPlot(plot, f);
            } else if (chosen == data) {
                const QString f = QFileDialog::getSaveFileName(plot, "Export data", baseName + ".csv", "CSV (*.csv)");
                if (!f.isEmpty())
                    exportPlotData(plot, f);
            }
        } catch (const std::exception& e) {
            QMessageBox::warning(plot, "Export", e.what());
        }
    });
}

}  // namespace hexafly
