// What a learning run keeps for its figures: the map's weights and the phases after each
// iteration, and the per-step contacts of the run's last stretch.
#pragma once

#include <array>
#include <vector>

#include "core/cpg/legs.h"
#include "core/learning/speed_learner.h"

namespace hexafly {

/// Per-iteration state for figures (Figs. 5.4-5.6) and per-step contacts of the last stretch
/// of the run (the stepping diagram, Fig. 5.7).
struct LearnHistory {
    std::vector<LearnIteration> iterations;
    std::vector<std::vector<double>> wIn;    ///< [iteration][neuron] first input component
    std::vector<std::vector<double>> wOut2;  ///< [iteration][neuron] dphi2 output
    std::vector<std::vector<double>> wOut3;  ///< [iteration][neuron] dphi3 output
    std::vector<double> phi2, phi3;          ///< phases after each iteration (deg)
    double steppingT0 = 0, steppingDt = 0;
    std::vector<std::array<bool, kLegCount>> steppingContact, steppingCommanded;
    template <class Ar> void state(Ar& ar) {
        ar(iterations, wIn, wOut2, wOut3, phi2, phi3, steppingT0, steppingDt, steppingContact, steppingCommanded);
    }
};

}  // namespace hexafly
