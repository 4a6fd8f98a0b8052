// Headless experiments on the walking robot: `gaits` (G1, G2, G3 from rest, N cycles after a
// settling cycle) and `walk` (one long run). Both write summary.json and a CSV time series
// atomically into an OutputDir.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "lab/runners/cpg_experiment.h"
#include "lab/runners/run_summary.h"
#include "physics/simulation.h"

namespace hexafly {

struct GaitMeasurement {
    double speedBlS = 0;                         ///< planar displacement over the measured cycles / time / BL
    std::array<double, kLegCount> dutyFactor{};  ///< fraction of time in ground contact
    double stanceAgreement = 0;                  ///< fraction of (leg, step) samples with contact == commanded stance
    bool upright = true;                         ///< body z axis within 60 deg of vertical throughout
    double headingChangeDeg = 0;
    double maxAbsPitchDeg = 0, maxAbsRollDeg = 0;
    /// Static stability margin over the measured cycles (mm; < 0: the centre of mass was
    /// outside the support polygon of the feet in contact).
    double minMarginMm = std::numeric_limits<double>::infinity(), meanMarginMm = 0;
    /// Horizontal distance the feet slid on the ground per cycle (all six feet, mm): while the
    /// adhesion held them, and while they touched without being held (swing-gate overlap).
    double slipHeldMm = 0, slipReleasedMm = 0;
    std::string trajectoryHash;
};

struct GaitsResult {
    RunSummary run;
    std::array<GaitMeasurement, 3> gaits;
};

/// spec.kind must be Gaits (spec.sim's phases are replaced by each preset's).
GaitsResult runGaitsExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress = {});

struct WalkResult {
    RunSummary run;
    double speedBlS = 0;
    double distanceBl = 0;
    bool upright = true;
    std::string trajectoryHash;
};

WalkResult runWalkExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress = {});

/// FNV-1a hash of the body pose and joint angles, updated every step (determinism checks).
class TrajectoryHash {
public:
    void add(const SimSnapshot& s);
    std::uint64_t value() const { return m_hash; }
    std::string hex() const;
    template <class Ar> void state(Ar& ar) { ar(m_hash); }

private:
    std::uint64_t m_hash = 1469598103934665603ull;
};

/// What the run derived from its robot and controller, for a summary: body length, k and k_min, stepper.
nlohmann::ordered_json derivedSummary(const Simulation& sim);

}  // namespace hexafly
