// A Qwt plot of named time series (lines or markers), with a legend and optional horizontal
// reference lines and bands. Used for the headless figures and by the workbench's docks.
#pragma once

#include <qwt_plot.h>

#include <QColor>
#include <QString>
#include <QStringList>
#include <QVector>

class QwtPlotCurve;

namespace hexafly {

class TimeSeriesPlot : public QwtPlot {
public:
    explicit TimeSeriesPlot(const QString& title, QWidget* parent = nullptr);

    enum class Style { Line, Markers, LineAndMarkers, Steps };

    /// Adds (or replaces) a series; returns its curve.
    QwtPlotCurve* setSeries(const QString& name, const QVector<double>& x, const QVector<double>& y,
                            const QColor& color, Style style = Style::Line, Qt::PenStyle pen = Qt::SolidLine);
    /// A horizontal line (e.g. a target speed), dashed, with a label.
    void addHorizontalLine(double y, const QString& label, const QColor& color);
    /// A shaded horizontal band [y0, y1] (e.g. the +-0.05 BL/s tolerance).
    void addBand(double y0, double y1, const QColor& color);
    void setAxisTitles(const QString& x, const QString& y);
    /// Shows or hides the legend (on the right, or below the plot: long names in a narrow dock).
    void setLegendVisible(bool on);
    void setLegendBelow(bool below);
    int seriesCount() const { return int(m_curves.size()); }
    /// Detaches and deletes every series whose name is not in keep.
    void keepOnlySeries(const QStringList& keep);
    /// Distinct colours for n series (a qualitative palette).
    static QColor paletteColor(int i);

protected:
    void resizeEvent(QResizeEvent* e) override;  // fewer time ticks when narrow

private:
    void updateEmptyNote();  // "no data yet" while every series is empty

    QVector<QwtPlotCurve*> m_curves;
    bool m_legendBelow = false;
};

}  // namespace hexafly
