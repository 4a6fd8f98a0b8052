#include "core/cpg/command_network.h"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "core/cnn/rotation.h"

namespace hexafly {

const char* commandCellName(int cell) {
    static const char* names[kCommandCells] = {"B1", "B2", "B3", "L1", "R1", "L2", "R2", "L3", "R3"};
    return names[cell];
}

int commandCellOfLeg(LegId leg) {
    return 3 + legIndex(leg);
}

const std::array<TreeEdge, kTreeEdges>& commandTreeEdges() {
    // Backbone first, then one edge per leg in kAllLegs order (L1 R1 L2 R2 L3 R3).
    static const std::array<TreeEdge, kTreeEdges> edges{
        {{0, 1}, {1, 2}, {0, 3}, {0, 4}, {1, 5}, {1, 6}, {2, 7}, {2, 8}}};
    return edges;
}

int edgeOfLeg(LegId leg) {
    return 2 + legIndex(leg);
}

GraphLaplacian commandGraphLaplacian() {
    GraphLaplacian l = GraphLaplacian::Zero();
    for (const TreeEdge& e : commandTreeEdges()) {
        l(e.parent, e.parent) += 1;
        l(e.child, e.child) += 1;
        l(e.parent, e.child) -= 1;
        l(e.child, e.parent) -= 1;
    }
    return l;
}

StabilityBound computeStabilityBound(const CellParams& cell) {
    Eigen::SelfAdjointEigenSolver<GraphLaplacian> es(commandGraphLaplacian(), Eigen::EigenvaluesOnly);
    StabilityBound b;
    b.lambda1 = es.eigenvalues()(1);  // ascending; (0) is the zero eigenvalue of a connected graph
    b.supLambdaMax = supSymmetricJacobianEigenvalue(cell);
    b.kMin = b.supLambdaMax / b.lambda1;
    return b;
}

CommandNetwork::CommandNetwork(const CellParams& cell, int phaseSign)
    : m_cell(cell), m_template(cellTemplate(cell)), m_phaseSign(phaseSign) {
    if (phaseSign != -1 && phaseSign != 1)
        throw std::invalid_argument("phase_sign must be -1 (lag) or +1 (lead)");
    m_edgePhaseDeg = {0, 0, 0, 180, 270, 90, 180, 0};  // G1
    rebuildLaplacian();
}

void CommandNetwork::setEdgePhase(int edge, double phaseDeg) {
    if (edge < 0 || edge >= kTreeEdges)
        throw std::out_of_range("command network edge index out of range");
    m_edgePhaseDeg[edge] = wrapDeg360(phaseDeg);
    rebuildLaplacian();
}

void CommandNetwork::setPhases(const PhasePair& p) {
    const auto lags = legLags(p);
    for (LegId leg : {LegId::L2, LegId::R2, LegId::L3, LegId::R3})
        m_edgePhaseDeg[edgeOfLeg(leg)] = lags[legIndex(leg)];
    rebuildLaplacian();
}

PhasePair CommandNetwork::phases() const {
    return {m_edgePhaseDeg[edgeOfLeg(LegId::L2)], m_edgePhaseDeg[edgeOfLeg(LegId::L3)]};
}

void CommandNetwork::rebuildLaplacian() {
    m_laplacian.setZero();
    const auto& edges = commandTreeEdges();
    for (int e = 0; e < kTreeEdges; ++e) {
        const int p = edges[e].parent, c = edges[e].child;
        const Mat2 r = rotationDeg(m_phaseSign * m_edgePhaseDeg[e]);  // x_c = R(theta) x_p
        m_laplacian.block<2, 2>(2 * p, 2 * p) += Mat2::Identity();
        m_laplacian.block<2, 2>(2 * c, 2 * c) += Mat2::Identity();
        m_laplacian.block<2, 2>(2 * p, 2 * c) = -r.transpose();
        m_laplacian.block<2, 2>(2 * c, 2 * p) = -r;
    }
}

void CommandNetwork::derivative(const State& x, double k, State* dx) const {
    *dx = -k * (m_laplacian * x);
    for (int i = 0; i < kCommandCells; ++i)
        dx->segment<2>(2 * i) += cellField(m_cell, m_template, x.segment<2>(2 * i));
}

}  // namespace hexafly
