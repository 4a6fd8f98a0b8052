// The stepping diagram (paper Fig. 5.7): one row per leg, L1-L3 then R1-R3 from the top,
// stance drawn black and swing white, from per-step contact flags. Optionally the CPG's
// commanded stance as thin grey bars under each row.
#pragma once

#include <array>
#include <qwt_plot.h>
#include <vector>

#include <QString>
#include <QVector>

namespace hexafly {

class SteppingDiagramPlot : public QwtPlot {
public:
    explicit SteppingDiagramPlot(const QString& title, QWidget* parent = nullptr);

    /// contact[k][leg] for samples t0 + k dt; legs in L1 R1 L2 R2 L3 R3 order.
    void setContacts(double t0, double dt, const std::vector<std::array<bool, 6>>& contact,
                     const std::vector<std::array<bool, 6>>* commanded = nullptr);
    /// Stance intervals drawn for a leg (for tests): [start, end) pairs in seconds.
    QVector<QPointF> stanceIntervals(int leg) const { return m_intervals[leg]; }

private:
    std::array<QVector<QPointF>, 6> m_intervals;
};

}  // namespace hexafly
