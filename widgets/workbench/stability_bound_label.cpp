#include "widgets/workbench/stability_bound_label.h"

namespace hexafly {

StabilityBoundLabel::StabilityBoundLabel(const StabilityBound& bound, QWidget* parent)
    : QLabel(parent), m_bound(bound), m_k(1.3 * bound.kMin) {
    setObjectName("stabilityBound");
    setWordWrap(true);
    setToolTip("Eq. 5.8: the command network locks any imposed phases (partial contraction) when\n"
               "k · λ1 > sup λmax, i.e. k > k_min. λ1: algebraic connectivity of the network's tree;\n"
               "sup λmax: the largest eigenvalue of the cell's symmetric Jacobian over its states.");
    refreshText();
}

void StabilityBoundLabel::setBound(const StabilityBound& bound) {
    m_bound = bound;
    refreshText();
}

void StabilityBoundLabel::setGain(double k) {
    m_k = k;
    refreshText();
}

QString StabilityBoundLabel::warning() const {
    if (!belowBound())
        return {};
    return QString("k = %1 is below k_min = %2: phase locking not guaranteed")
        .arg(m_k, 0, 'f', 3)
        .arg(m_bound.kMin, 0, 'f', 3);
}

void StabilityBoundLabel::refreshText() {
    const double ratio = m_bound.kMin > 0 ? m_k / m_bound.kMin : 0.0;
    const QString head = QString("k = %1 × k_min, k_min = %2").arg(ratio, 0, 'f', 2).arg(m_bound.kMin, 0, 'f', 3);
    const QString parts =
        QString("(sup λmax %1 / λ1 %2)").arg(m_bound.supLambdaMax, 0, 'f', 3).arg(m_bound.lambda1, 0, 'f', 3);
    if (belowBound())
        setText(QString("<span style='color:#c0392b'><b>⚠ %1: below the bound</b></span><br>%2").arg(head, parts));
    else
        setText(head + "<br>" + parts);
}

}  // namespace hexafly
