// A colour map of speed over (phi2, phi3) (Fig. 5.10), with a colour bar, optional marker
// points (the gait presets) and an optional phase trajectory overlaid.
#pragma once

#include <qwt_plot.h>

#include <QRectF>
#include <QString>
#include <QVector>

class QwtSymbol;

namespace hexafly {

class LandscapePlot : public QwtPlot {
public:
    explicit LandscapePlot(const QString& title, QWidget* parent = nullptr);
    /// values[i * n + j] = speed at phi2 = i * step, phi3 = j * step (NaN: fell / no data).
    void setGrid(int n, double stepDeg, const QVector<double>& values);
    void addMarker(double phi2, double phi3, const QString& label);
    void setTrajectory(const QVector<double>& phi2, const QVector<double>& phi3);
    /// Outlines the rectangle [phi2Lo, phi2Hi] x [phi3Lo, phi3Hi] (degrees, inside 0..360), e.g.
    /// the Motor Map's phase box.
    void addBox(double phi2Lo, double phi2Hi, double phi3Lo, double phi3Hi, const QString& label);

private:
    void addLabelledPoint(double phi2, double phi3, QwtSymbol* symbol, const QString& label, Qt::Alignment preferred);
    QVector<QRectF> m_labelBoxes;  ///< where the names placed so far are, in degrees
};

}  // namespace hexafly
