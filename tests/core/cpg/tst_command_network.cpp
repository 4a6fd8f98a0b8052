// Tests for core/cpg/command_network.cpp: the Laplacian's structure, spectrum and kernel,
// and the contraction numbers of Eq. 5.8 (SPEC §2.3-2.6, §7).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/cnn/rotation.h"
#include "core/cpg/command_network.h"

using namespace hexafly;

namespace {
std::vector<double> treeSpectrum() {
    const double r3 = std::sqrt(3.0), r6 = std::sqrt(6.0);
    std::vector<double> v{0, 2 - r3, 3 - r6, 1, 1, 1, 3, 2 + r3, 3 + r6};
    std::sort(v.begin(), v.end());
    return v;
}
}  // namespace

TEST(CommandNetwork, TreeDegrees) {
    const GraphLaplacian l = commandGraphLaplacian();
    const double expected[kCommandCells] = {3, 4, 3, 1, 1, 1, 1, 1, 1};
    for (int i = 0; i < kCommandCells; ++i)
        EXPECT_EQ(l(i, i), expected[i]) << commandCellName(i);
    EXPECT_EQ(l.trace(), 16.0);
}

TEST(CommandNetwork, StabilityBoundNumbers) {
    const StabilityBound b = computeStabilityBound(CellParams{});
    EXPECT_NEAR(b.lambda1, 2.0 - std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(b.supLambdaMax, 0.407606, 1e-6);
    EXPECT_NEAR(b.kMin, 1.52121, 1e-5);
}

class LaplacianForPhases : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(LaplacianForPhases, SymmetricWithDoubledTreeSpectrum) {
    CommandNetwork net(CellParams{});
    net.setPhases({GetParam().first, GetParam().second});
    const auto& l = net.laplacian();
    EXPECT_LT((l - l.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    Eigen::SelfAdjointEigenSolver<CommandNetwork::Laplacian> es(l);
    const auto ev = es.eigenvalues();
    const auto tree = treeSpectrum();
    for (int i = 0; i < kCommandStates; ++i)
        EXPECT_NEAR(ev(i), tree[i / 2], 1e-10) << "eigenvalue " << i;
}

TEST_P(LaplacianForPhases, KernelIsThePhaseLockedSubspace) {
    // x_i = R(Theta_i) z with Theta_i the absolute lead of node i (lag convention: -lag).
    CommandNetwork net(CellParams{});
    const PhasePair p{GetParam().first, GetParam().second};
    net.setPhases(p);
    const auto lags = legLags(p);
    CommandNetwork::State x;
    const Vec2 z(0.3, -0.8);
    for (int b = 0; b < 3; ++b)
        x.segment<2>(2 * b) = z;
    for (LegId leg : kAllLegs)
        x.segment<2>(2 * commandCellOfLeg(leg)) = rotationDeg(-lags[legIndex(leg)]) * z;
    EXPECT_LT((net.laplacian() * x).norm(), 1e-12);
    // Off the subspace L x is not zero.
    x(2 * commandCellOfLeg(LegId::L3)) += 0.1;
    EXPECT_GT((net.laplacian() * x).norm(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Phases, LaplacianForPhases,
                         ::testing::Values(std::make_pair(270.0, 180.0), std::make_pair(240.0, 120.0),
                                           std::make_pair(180.0, 0.0), std::make_pair(200.0, 100.0),
                                           std::make_pair(17.0, 333.0)));

TEST(CommandNetwork, LeadConventionFlipsRotations) {
    CommandNetwork lag(CellParams{}, -1), lead(CellParams{}, +1);
    lag.setPhases({200, 100});
    lead.setPhases({200, 100});
    // Leaf L2 (cell 5) hangs on B2 (cell 1): block L_cp = -R(theta), theta = sign * phase.
    const Mat2 blockLag = lag.laplacian().block<2, 2>(10, 2);
    const Mat2 blockLead = lead.laplacian().block<2, 2>(10, 2);
    EXPECT_LT((blockLag + rotationDeg(-200)).norm(), 1e-12);
    EXPECT_LT((blockLead + rotationDeg(200)).norm(), 1e-12);
    EXPECT_THROW(CommandNetwork(CellParams{}, 0), std::invalid_argument);
}

TEST(CommandNetwork, PhasesRoundTripAndWrap) {
    CommandNetwork net(CellParams{});
    net.setPhases({-30, 725});
    EXPECT_NEAR(net.phases().phi2, 330, 1e-12);
    EXPECT_NEAR(net.phases().phi3, 5, 1e-12);
    EXPECT_NEAR(net.edgePhase(edgeOfLeg(LegId::R2)), 150, 1e-12);
    EXPECT_NEAR(net.edgePhase(edgeOfLeg(LegId::R3)), 185, 1e-12);
    EXPECT_NEAR(net.edgePhase(edgeOfLeg(LegId::R1)), 180, 1e-12);
    EXPECT_THROW(net.setEdgePhase(8, 0), std::out_of_range);
}
