// The 9-cell command network (docs/MODEL.md §4): a diffusive tree of CNN cells whose coupling,
// assembled from rotation blocks, makes the flow-invariant subspace x_c = R(theta_e) x_p
// globally attracting when k exceeds the bound of Eq. 5.8 (partial contraction).
//
//         L1 -- B1 -- R1        cell order: B1 B2 B3 L1 R1 L2 R2 L3 R3
//               |               edges (parent -> child) and their phase (lag, degrees):
//         L2 -- B2 -- R2          B1->B2 0, B2->B3 0, B1->L1 0, B1->R1 180,
//               |                 B2->L2 phi2, B2->R2 phi2-180, B3->L3 phi3, B3->R3 phi3+180
//         L3 -- B3 -- R3
//
// Dynamics in model time: dx/dt = f(x) - k L x. The leg edges' phases equal the legs' lags
// behind L1 because both backbone edges and B1->L1 carry phase 0.
#pragma once

#include <array>

#include <Eigen/Core>

#include "core/cnn/cell.h"
#include "core/cpg/gait.h"
#include "core/cpg/legs.h"
#include "core/io/state_archive.h"

namespace hexafly {

constexpr int kCommandCells = 9;
constexpr int kCommandStates = 2 * kCommandCells;
constexpr int kTreeEdges = 8;

enum class CommandCell : int { B1 = 0, B2, B3, L1, R1, L2, R2, L3, R3 };

const char* commandCellName(int cell);
/// Index of the command cell that drives a leg.
int commandCellOfLeg(LegId leg);

struct TreeEdge {
    int parent;
    int child;
};
/// The tree's oriented edges; edges 2..7 are the leg edges in kAllLegs order.
const std::array<TreeEdge, kTreeEdges>& commandTreeEdges();
int edgeOfLeg(LegId leg);

/// Numbers of Eq. 5.8, computed from the graph and the cell.
struct StabilityBound {
    double lambda1 = 0;       ///< algebraic connectivity of the tree (2 - sqrt 3)
    double supLambdaMax = 0;  ///< sup of the largest eigenvalue of the symmetric cell Jacobian
    double kMin = 0;          ///< supLambdaMax / lambda1: synchronisation needs k > kMin
};
StabilityBound computeStabilityBound(const CellParams& cell);

using GraphLaplacian = Eigen::Matrix<double, kCommandCells, kCommandCells>;
/// Plain graph Laplacian (degrees on the diagonal) of the 9-cell tree.
GraphLaplacian commandGraphLaplacian();

class CommandNetwork {
public:
    using State = Eigen::Matrix<double, kCommandStates, 1>;
    using Laplacian = Eigen::Matrix<double, kCommandStates, kCommandStates>;

    /// phaseSign: -1 reads edge phases as lags (default, docs/MODEL.md §4), +1 as leads (literal).
    explicit CommandNetwork(const CellParams& cell, int phaseSign = -1);

    void setEdgePhase(int edge, double phaseDeg);
    double edgePhase(int edge) const { return m_edgePhaseDeg[edge]; }
    /// Sets the four middle/hind leg edges from (phi2, phi3); the front pair stays 0/180.
    void setPhases(const PhasePair& p);
    PhasePair phases() const;
    int phaseSign() const { return m_phaseSign; }

    /// The 18x18 coupling matrix L, rebuilt whenever a phase changes.
    const Laplacian& laplacian() const { return m_laplacian; }

    /// dx/dt = f(x) - k L x in model time units.
    void derivative(const State& x, double k, State* dx) const;

    const CellParams& cell() const { return m_cell; }

    /// Checkpoint state (io/state_archive.h): the members that change while it runs.
    template <class Ar> void state(Ar& ar) { ar(m_template, m_phaseSign, m_edgePhaseDeg, m_laplacian); }

private:
    void rebuildLaplacian();

    CellParams m_cell;
    Mat2 m_template;
    int m_phaseSign;
    std::array<double, kTreeEdges> m_edgePhaseDeg{};
    Laplacian m_laplacian;
};

}  // namespace hexafly
