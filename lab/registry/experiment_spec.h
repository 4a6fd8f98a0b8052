// One experiment, fully specified: its kind and every parameter it runs with. The defaults
// live here and in ExperimentSpec::forKind (the per-kind ones) and nowhere else; the command
// line, scenario files, the paper report, studies and the workbench only override them
// through the parameter registry (experiment_params.h). runExperiment() runs any spec.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/cpg/primitive_design.h"
#include "core/learning/avoidance_reflex.h"
#include "core/learning/motor_map.h"
#include "core/learning/phase_box.h"
#include "core/learning/speed_learner.h"
#include "lab/registry/experiment_kind.h"
#include "physics/simulation_config.h"

namespace hexafly {

/// Default robot description, shipped in resources/robots/.
std::string defaultRobotFile();

/// The reference a frozen run's map is first learned on by default: ten 150-s segments over
/// learn's 1500 s that visit the slow, middle and fast speeds from below and from above.
inline const std::vector<double> kVaryingPreLearnBlS{0.46, 0.89, 0.57, 0.71, 0.46, 0.71, 0.89, 0.57, 0.71, 0.46};

/// The check of a map learned in rounds: speeds that none of the README's tracking profiles
/// uses, down, up and down again inside the robot's range (0.46-0.80 BL/s from G1's box).
inline const std::vector<double> kValidationSpeedsBlS{0.65, 0.51, 0.73, 0.60};

/// Where each segment of a map's learning begins (learn's own segments; the map that track
/// and generalize learn first).
enum class SegmentStarts {
    WalkOn,  ///< from where the last one left (the paper's single run)
    /// [hexafly's, docs/MODEL.md §2] segment 0 from the start gait, segment k >= 1 from the
    /// centre of tile (k - 1) mod n of the map's lattice on the phase torus (torusTileCentreDeg),
    /// so that the learning meets every tile's slope
    Tiles,
};

/// What sets the phases in the Motor Map experiments.
enum class SpeedControl {
    MotorMap,  ///< the paper's Motor Map (learns, then tested frozen)
    GaitLine,  ///< the baseline without learning: an integral law along the gait line (docs/MODEL.md §3)
};

struct ExperimentSpec {
    ExperimentKind kind = ExperimentKind::Walk;
    /// The named model the values were laid over (lab/registry/models.h): recorded, not applied
    /// here; applyParams applies a model's values.
    std::string model = "hexafly";
    std::uint64_t seed = 1;
    double durationS = 60.0;              ///< s of simulated time (cpg, walk, learn, track, generalize)
    double sampleDtS = 0.05;              ///< s between time-series CSV rows
    int cycles = 8;                       ///< gaits: stepping cycles measured per gait, after one settling cycle
    SimulationConfig sim;                 ///< robot, world, arena, controller (cpg: the controller and dt only)
    std::optional<Gait> gait = Gait::G1;  ///< the preset the start phases came from (none: phases given)
    /// What the legs' primitives are fitted for (stride, swing gates); sim.controller.primitives
    /// are designLegPrimitives(design) and are refitted when a design parameter is set.
    PrimitiveDesign design;

    // The Motor Map experiments (learn, track, generalize).
    SpeedControl control = SpeedControl::MotorMap;
    GaitLineParams gaitLine;  ///< control GaitLine's law
    MotorMapParams map = defaultMapParams();
    std::optional<std::string> mapFile;  ///< start from (learn) or act with (track, generalize) a saved map
    bool frozen = false;                 ///< test phase: act with w_out, no exploration, no learning
    bool frozenSearch = false;           ///< ... but with exploration (weights still frozen) [hexafly's]
    /// A frozen map's steps reach full size at this error (BL/s; 0: at the map's own
    /// errorScaleBlS) [hexafly's, docs/MODEL.md §2].
    double frozenErrorScaleBlS = 0.125;
    /// Reference speeds; empty startsS: equal segments over the duration (see referenceProfile()).
    ReferenceProfile profile{{}, {kPaperReferenceBlS}};
    /// track, generalize without a map: the reference speeds the map is first learned on
    /// (equal segments over learn's duration). The default is the paper's single reference
    /// {kPaperReferenceBlS}; kVaryingPreLearnBlS varies it (ten speeds over 0.46-0.89 BL/s),
    /// which on held-out seeds did not pay for itself (docs/RESULTS.md, the ladder).
    std::vector<double> preLearnSpeedsBlS = {kPaperReferenceBlS};
    double preLearnDurationS = 1500.0;  ///< ... over this long (learn's default duration)
    /// 1 (the default): the paper's single learning, no check. > 1: the map is learned in
    /// rounds, each continuing the last one's map, until, frozen, it holds every segment of
    /// the validation profile (validationSpeedsBlS, validationSegmentS each), at most this
    /// many: engineering (it keeps the maps that pass and relearns the others), which on
    /// held-out seeds did not pay for itself.
    int preLearnRounds = 1;
    std::vector<double> validationSpeedsBlS = kValidationSpeedsBlS;
    double validationSegmentS = 150.0;
    SegmentStarts segmentStarts = SegmentStarts::WalkOn;
    AvoidanceParams avoidance;
    PhaseBox phaseBox;              ///< off: the map acts on the whole torus (g1PhaseBox(): the old default)
    double rightingDelayS = 1.0;    ///< a robot fallen this long is put back on its feet
    bool righting = true;           ///< ... or, false, stays down (docs/MODEL.md §1)
    double checkpointS = 5.0;       ///< learn, track, generalize: s between checkpoints; 0: none
    double steppingWindowS = 15.0;  ///< s of per-step contacts kept for the stepping diagram
    /// Frames per simulated second of the run's recording (docs/FORMATS.md "Recordings"):
    /// learn, track and generalize always record (default 25 Hz); walk with --record; 0: none.
    double recordHz = 0.0;

    double landscapeStepDeg = 15.0;  ///< landscape: grid spacing, divides 360

    /// The defaults of an experiment kind (durations, arena, start gait, frozen map, profile).
    static ExperimentSpec forKind(ExperimentKind kind);
    /// The box around G1 that the learning experiments used to be confined to (before the
    /// error-scaled rule; docs/MODEL.md §2): --phase-box 225:345,135:285.
    static PhaseBox g1PhaseBox();
    /// The Motor Map of the experiments: Table 5.2's, with steps scaled by the error (full at
    /// 0.25 BL/s) and by the smaller error of the last two windows, no step within 0.025 BL/s,
    /// and the printed search amplitude (from 0.8 down to 0.2) [hexafly's, docs/MODEL.md §2].
    /// The printed rule: --model paper.
    static MotorMapParams defaultMapParams();

    /// The reference profile with its segment starts (equal segments when none were given).
    ReferenceProfile referenceProfile() const;
    /// Cross-field checks (sample >= dt, segment starts inside the duration, ...); throws
    /// ParamError naming the field.
    void validate() const;
};

/// The paper's 60 mm walled arena, robot at its centre (learning experiments, the workbench).
SimulationConfig learningSimulationConfig();
/// The open floor of walk and gaits: ExperimentSpec::forKind(Walk).sim.
SimulationConfig defaultSimulationConfig();

}  // namespace hexafly
