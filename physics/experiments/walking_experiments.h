// Headless experiments on the walking robot: `gaits` (G1, G2, G3 from rest, N cycles after a
// settling cycle) and `walk` (one long run). Both write summary.json and a CSV time series
// atomically into an OutputDir.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "experiments/cpg_experiment.h"
#include "io/output_dir.h"
#include "simulation.h"

namespace hexafly {

/// Default robot description, shipped in resources/robots/.
std::string defaultRobotFile();

/// A simulation configuration with hexafly's defaults and the default robot.
SimulationConfig defaultSimulationConfig();

struct GaitsExperimentConfig {
    SimulationConfig sim = defaultSimulationConfig();
    int cycles = 8;             ///< stepping cycles measured per gait, after one settling cycle
    std::uint64_t seed = 1;
    double sampleDtS = 0.02;    ///< s between CSV rows
};

struct GaitMeasurement {
    double speedBlS = 0;        ///< planar displacement over the measured cycles / time / BL
    std::array<double, kLegCount> dutyFactor{};  ///< fraction of time in ground contact
    double stanceAgreement = 0; ///< fraction of (leg, step) samples with contact == commanded stance
    bool upright = true;        ///< body z axis within 60 deg of vertical throughout
    double headingChangeDeg = 0;
    double maxAbsPitchDeg = 0, maxAbsRollDeg = 0;
};

struct GaitsResult {
    std::array<GaitMeasurement, 3> gaits;
    std::string summaryFile;
};

GaitsResult runGaitsExperiment(const GaitsExperimentConfig& cfg, OutputDir& out, const ProgressFn& progress = {});

struct WalkExperimentConfig {
    SimulationConfig sim = defaultSimulationConfig();
    std::optional<Gait> gait = Gait::G1;  ///< the preset the phases came from, if any (reporting)
    double durationS = 60.0;
    std::uint64_t seed = 1;
    double sampleDtS = 0.05;
};

struct WalkResult {
    double speedBlS = 0;
    double distanceBl = 0;
    bool upright = true;
    bool blewUp = false;
    std::string message;        ///< what stopped a run early
    std::string summaryFile;
};

WalkResult runWalkExperiment(const WalkExperimentConfig& cfg, OutputDir& out, const ProgressFn& progress = {});

/// FNV-1a hash of the body pose and joint angles, updated every step (determinism checks).
class TrajectoryHash {
public:
    void add(const SimSnapshot& s);
    std::uint64_t value() const { return m_hash; }
    std::string hex() const;

private:
    std::uint64_t m_hash = 1469598103934665603ull;
};

}  // namespace hexafly
