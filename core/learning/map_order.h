// How a Motor Map's lattice is ordered by its input weights. The paper (Figs. 5.4-5.6): "the
// topological arrangement of the Kohonen layer leads to the specialization of each neuron to
// a specific range of the input value". Measured on the weights' first input component, the
// speed error's.
#pragma once

#include "core/learning/motor_map.h"

namespace hexafly {

struct MapOrder {
    /// Spearman's rank correlation, over every pair of neurons, between their distance on the
    /// lattice and the distance between their error weights: 1, lattice neighbours stand for
    /// neighbouring errors everywhere; about 0, no order; NaN when the weights do not differ.
    double topographicRho = 0;
    double errorSpanBlS = 0;  ///< max - min of the neurons' error weights
};

MapOrder mapOrder(const MotorMap& map);

/// Spearman's rank correlation of two equally long series (ties get their mean rank); NaN when
/// either is constant or they are shorter than 2.
double spearmanRho(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace hexafly
