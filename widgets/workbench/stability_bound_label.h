// The coupling gain k of the command network against the bound of Eq. 5.8, k > k_min =
// sup lambda_max / lambda_1, shown live beside the k control: what the bound is made of, how
// far above it k is, and a warning while k is below it (phase locking is then not guaranteed).
#pragma once

#include <QLabel>

#include "core/cpg/command_network.h"

namespace hexafly {

class StabilityBoundLabel : public QLabel {
public:
    explicit StabilityBoundLabel(const StabilityBound& bound, QWidget* parent = nullptr);
    void setBound(const StabilityBound& bound);
    void setGain(double k);
    double gain() const { return m_k; }
    const StabilityBound& bound() const { return m_bound; }
    /// k <= k_min: contraction (Eq. 5.8) no longer guarantees the imposed phases.
    bool belowBound() const { return m_k <= m_bound.kMin; }
    /// For the status bar: empty while k is above the bound.
    QString warning() const;

private:
    void refreshText();
    StabilityBound m_bound;
    double m_k = 0;
};

}  // namespace hexafly
