// A box plot of one scalar across conditions: per condition the interquartile box, the
// median, whiskers to the extreme values and every run as a dot. For study figures.
#pragma once

#include <qwt_plot.h>

#include <QString>
#include <QStringList>
#include <QVector>

namespace hexafly {

class BoxPlot : public QwtPlot {
public:
    explicit BoxPlot(const QString& title, QWidget* parent = nullptr);
    /// One box per entry of `values` (NaNs are skipped), labelled below the axis.
    void setGroups(const QStringList& labels, const QVector<QVector<double>>& values);
    void setAxisTitle(const QString& y);
    int groupCount() const { return m_groups; }

private:
    int m_groups = 0;
};

}  // namespace hexafly
