// The topographic order of a Motor Map's input weights (core/learning/map_order.cpp), on hand
// cases: Spearman's rho with ties, and a lattice whose error weights follow it or do not.
#include <cmath>

#include <gtest/gtest.h>

#include "core/learning/map_order.h"

using namespace hexafly;

TEST(MapOrder, SpearmansRhoAveragesTiedRanks) {
    EXPECT_DOUBLE_EQ(spearmanRho({1, 2, 3}, {10, 20, 30}), 1.0);
    EXPECT_DOUBLE_EQ(spearmanRho({1, 2, 3}, {3, 2, 1}), -1.0);
    // Ranks (1.5, 3, 1.5) and (3, 1.5, 1.5): deviations (-.5, 1, -.5), (1, -.5, -.5) -> -0.75 / 1.5.
    EXPECT_DOUBLE_EQ(spearmanRho({1, 2, 1}, {2, 1, 1}), -0.5);
    EXPECT_TRUE(std::isnan(spearmanRho({1, 1, 1}, {1, 2, 3}))) << "a constant series has no order";
    EXPECT_TRUE(std::isnan(spearmanRho({1}, {1})));
}

TEST(MapOrder, ALatticeOrderedByItsErrorWeightsScoresHigherThanAShuffledOne) {
    MotorMapParams p;
    p.rows = 1;
    p.cols = 3;
    MotorMap m(p, 1);
    auto set = [&](double a, double b, double c) {
        const double w[3] = {a, b, c};
        for (int i = 0; i < 3; ++i)
            m.setWeights(i, MotorMap::Vec::Constant(1, w[i]), m.wOut(i));
    };
    set(-0.2, 0.0, 0.2);  // pairs: lattice 1, 2, 1; weights 0.2, 0.4, 0.2
    EXPECT_DOUBLE_EQ(mapOrder(m).topographicRho, 1.0);
    EXPECT_NEAR(mapOrder(m).errorSpanBlS, 0.4, 1e-12);
    set(-0.2, 0.2, 0.0);  // weights 0.4, 0.2, 0.2: the hand case of SpearmansRhoAveragesTiedRanks
    EXPECT_DOUBLE_EQ(mapOrder(m).topographicRho, -0.5);
    set(0.1, 0.1, 0.1);
    EXPECT_TRUE(std::isnan(mapOrder(m).topographicRho)) << "every neuron stands for the same error";
    EXPECT_EQ(mapOrder(m).errorSpanBlS, 0.0);
}
