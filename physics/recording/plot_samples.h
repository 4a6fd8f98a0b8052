// What the plots need from one step and from one learning iteration, copied by value across
// threads and written to recordings: the live workbench, a recording's replay and the
// headless runs all take them from the same two functions.
#pragma once

#include <array>
#include <vector>

#include "core/cpg/command_network.h"
#include "core/cpg/legs.h"
#include "core/learning/speed_learner.h"

namespace hexafly {

class Simulation;
class LearningSession;
class MotorMap;

/// One step, for the plots.
struct SimSample {
    double t = 0;
    std::array<bool, kLegCount> contact{};
    std::array<bool, kLegCount> stanceCommanded{};
    std::array<double, kCommandCells> cellX1{};
    std::array<double, kCommandCells> cellX2{};
    std::array<double, kLegCount> legX1{};     ///< coxa motor neurons' x1
    std::array<double, kLegCount> doubleX1{};  ///< double-frequency cells' x1 (NaN for hind legs)
    double x = 0, y = 0;                       ///< mm
    double phi2 = 0, phi3 = 0;
    double vRef = 0;  ///< BL/s, the learning reference at this step
    int turning = 0;  ///< the reflex's turning side (0: walking)
};

/// One completed learning iteration, with the map's weights after it (for the Motor Map plots).
struct LearnSample {
    LearnIteration it;
    std::vector<double> wIn, wOut2, wOut3;  ///< per neuron
    int winner = -1;
    /// A map whose lattice tiles the phase torus: its rows (along phi3) and columns (along
    /// phi2); 0 for a map whose input weights stand for speed errors.
    int tileRows = 0, tileCols = 0;
};

/// The sample of the simulation's current step; vRef and turning from its learning session.
SimSample sampleOf(const Simulation& sim, double vRef, int turning);
SimSample sampleOf(const Simulation& sim, const LearningSession& session);
/// The iteration just completed (the learner's last) and the map's weights now.
LearnSample learnSampleOf(const LearnIteration& it, const MotorMap& map);

}  // namespace hexafly
