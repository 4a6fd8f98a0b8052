// Designing the primitive functions for a stride (docs/MODEL.md §4, as code): the coxa
// gain is set so that the foot sweeps `stride` along a straight stance line at lateral
// distance d, and the femur/knee terms are least-squares fits of the inverse kinematics that
// keep the foot on the ground along that line, over the stance half-cycle.
// Front and middle legs use {1, cos th, cos 2th} (double-frequency cell), hind legs use
// {1, cos th, sin th} (same frequency only).
#pragma once

#include <array>
#include <optional>
#include <stdexcept>

#include "core/cpg/leg_kinematics.h"
#include "core/cpg/primitives.h"

namespace hexafly {

struct LegDesign {
    double stanceLine = 1.0;   ///< mm, lateral distance of the stance line from the coxa base
    double coxaOffsetDeg = 0;  ///< deg, psi at mid-stance
    double swingGate = 0.0;    ///< see LegPrimitive::swingGate (0: the paper's [-yC2]+)
};

/// Defaults: the paper's (docs/MODEL.md §4) stance lines; stride, coxa offsets and swing gates chosen by walking
/// the ODE robot (docs/MODEL.md §4), one set for every gait: S = 1.6 mm (the stride that
/// brings the default robot, whose pads slip, to Table 5.1; 1.5 mm for the sticking robot of
/// physics.friction_slip = 0, on which the rest was chosen); the front
/// stance 5 deg further forward and the hind stance 10 deg further back than the paper's (docs/MODEL.md §4) (so the
/// hind feet stay behind the centre of mass and no phase pair tips the robot onto its abdomen);
/// the feet stay down 17 deg (front), 30 deg (middle) and 44 deg (hind) of phase past AEP and
/// PEP, so successive support sets overlap.
struct PrimitiveDesign {
    double stride = 1.6;    ///< mm, foot travel relative to the body during stance (all legs)
    double liftDeg = 20.0;  ///< deg of femur elevation at mid-swing
    std::array<LegDesign, 3> legs{{{0.9, 15.0, 0.3}, {1.3, 0.0, 0.5}, {1.4, -25.0, 0.7}}};  ///< front, middle, hind
    std::array<LegGeometry, 3> geometry{defaultLegGeometry(LegType::Front), defaultLegGeometry(LegType::Middle),
                                        defaultLegGeometry(LegType::Hind)};
};

struct PrimitiveFitReport {
    double maxHeightErrorMm = 0;  ///< worst |foot height| over the stance (ideal harmonic signals)
    double strideMm = 0;          ///< achieved foot travel along the line
};

/// Inverse kinematics of the leg plane: femur elevation and knee flexion (deg) that put the
/// foot on the ground at horizontal reach r (mm) from the coxa axis; nullopt if out of reach.
std::optional<LegAngles> legPlaneInverseKinematics(const LegGeometry& g, double reach, double psiDeg);

/// the paper's (docs/MODEL.md §4) design: stride 1.8 mm, no swing gate (the published table's inputs).
PrimitiveDesign specPrimitiveDesign();

/// Fits one leg type's primitive. Throws std::invalid_argument if the stride is out of reach.
LegPrimitive designLegPrimitive(LegType type, const PrimitiveDesign& d, PrimitiveFitReport* report = nullptr);
std::array<LegPrimitive, 3> designLegPrimitives(const PrimitiveDesign& d);

}  // namespace hexafly
