// Configuration of the CNN-CPG controller: one plain struct, units in comments, and the
// defaults in one place (the member initialisers); docs/MODEL.md §4 describes them.
#pragma once

#include <array>
#include <optional>

#include "core/cnn/cell.h"
#include "core/cpg/gait.h"
#include "core/cpg/primitive_design.h"
#include "core/cpg/primitives.h"

namespace hexafly {

struct ControllerConfig {
    CellParams cell;                          ///< Eq. 5.1 cell, shared by command and motor neurons
    double stepPeriodS = 1.5;                 ///< s, stepping period; sets the time scale 1/tau = T0 / period
    int phaseSign = -1;                       ///< -1: Table 5.1 angles are lags (default); +1: literal leads
    std::optional<double> k;                  ///< coupling gain of the command net; unset -> kMargin * kMin
    double kMargin = 1.3;                     ///< factor above the Eq. 5.8 bound when k is unset (gives k ~ 1.98)
    PhasePair phases = gaitPhases(Gait::G1);  ///< deg, (phi2, phi3) imposed at start [Table 5.1]
    double motorCoupling = 1.0;               ///< k_m, command cell -> coxa motor neuron (one-way)
    double impulseGain = 1.0;                 ///< beta of the impulsive reset of the double-frequency cells
    double maxModelStep = 0.01;               ///< model time units, largest RK4 sub-step
    double initialStateRange = 1.0;           ///< initial states uniform in [-r, r] from the controller's seed
    /// front, middle, hind; fitted for PrimitiveDesign's defaults (stride 1.6 mm, swing gates)
    std::array<LegPrimitive, 3> primitives = designLegPrimitives(PrimitiveDesign{});
};

}  // namespace hexafly
