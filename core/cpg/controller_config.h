// Configuration of the CNN-CPG controller: one plain struct, units in comments, and the
// defaults in one place (the member initialisers). SPEC section numbers in brackets.
#pragma once

#include <array>
#include <optional>

#include "cnn/cell.h"
#include "cpg/gait.h"
#include "cpg/primitive_design.h"
#include "cpg/primitives.h"

namespace hexafly {

struct ControllerConfig {
    CellParams cell;                          ///< Eq. 5.1 cell, shared by command and motor neurons [§1]
    double stepPeriodS = 1.5;                 ///< s, stepping period; sets the time scale 1/tau = T0 / period [§1]
    int phaseSign = -1;                       ///< -1: Table 5.1 angles are lags (default); +1: literal leads [§2.2]
    std::optional<double> k;                  ///< coupling gain of the command net; unset -> kMargin * kMin [§2.6]
    double kMargin = 1.3;                     ///< factor above the Eq. 5.8 bound when k is unset (gives k ~ 1.98)
    PhasePair phases = gaitPhases(Gait::G1);  ///< deg, (phi2, phi3) imposed at start [Table 5.1]
    double motorCoupling = 1.0;               ///< k_m, command cell -> coxa motor neuron (one-way) [§3.2]
    double impulseGain = 1.0;                 ///< beta of the impulsive reset of the double-frequency cells [§3.3]
    double maxModelStep = 0.01;               ///< model time units, largest RK4 sub-step [§1 numerics]
    double initialStateRange = 1.0;           ///< initial states uniform in [-r, r] from the controller's seed
    /// front, middle, hind [§3.4]; fitted for PrimitiveDesign's defaults (stride 1.5 mm, swing gates)
    std::array<LegPrimitive, 3> primitives = designLegPrimitives(PrimitiveDesign{});
};

}  // namespace hexafly
