// Speed-control experiments of the paper's §5.5 on the walking robot: `learn` (the Motor Map
// learns the phase increments that hold a reference speed, Figs. 5.4-5.7) and `track` (a
// frozen map follows a reference profile, Fig. 5.8). The robot walks in a walled arena; the
// avoidance reflex turns it away from walls and inhibits learning meanwhile.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/learning/avoidance_reflex.h"
#include "core/learning/motor_map.h"
#include "core/learning/phase_box.h"
#include "core/learning/speed_learner.h"
#include "lab/runners/learn_history.h"
#include "lab/runners/run_summary.h"
#include "lab/runners/walking_experiments.h"
#include "physics/learning_session.h"

namespace hexafly {

/// The band of the paper's "converges to the target": |speed - reference| <= 0.05 BL/s.
inline constexpr double kInBandBlS = 0.05;

struct SegmentResult {
    double targetBlS = 0;
    double startS = 0, endS = 0;
    double meanSpeedLastThirdBlS = 0;   ///< mean over the iterations in the segment's last third
    std::optional<double> timeToBandS;  ///< from the segment start to the first |e| <= 0.05
};

struct LearnResult {
    RunSummary run;
    LearnHistory history;
    int iterations = 0;
    double finalSpeedBlS = 0;       ///< mean of the last 5 measured iterations
    double meanAbsErrorLast20 = 0;  ///< BL/s, over the last 20 measured iterations
    int avoidanceEvents = 0;
    int reflexEscapes = 0;  ///< blocked turns that turned the other way
    int rescues = 0;        ///< wedged robots lifted and turned to the centre
    int discardedWindows = 0;
    int falls = 0;         ///< times the robot lay on its back for the righting delay (then righted, by default)
    int fallsTurning = 0;  ///< ...of which the tip-over began within 0.5 s of a reflex turn
    int failedTrials = 0;  ///< trials a fall failed (learning.fall_fails_trial)
    LearningSession::TurnStats turns;
    ContactGaitTally contactGaits;  ///< the gaits the feet walked, from the contacts (Fig. 5.7)
    std::vector<SegmentResult> segments;
    std::string mapFile;  ///< the learned map's file (empty: the gait line's baseline learns none)
    MotorMap map{MotorMapParams{}, 0};
    double gaitLineU = 0;  ///< learning.controller=gait_line: where on the line the phases ended
};

/// learn, track or generalize as spec.kind says; the map starts fresh from the seed, or from
/// spec.mapFile. The files are named after the kind (learn.csv, track_map.json, ...).
/// annotate, when given, adds the caller's own fields to the run's record before its
/// summary.json is written (once).
LearnResult runLearnExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress = {},
                               bool resume = false, const std::function<void(RunSummary&)>& annotate = {});

/// A learning session on sim as a spec sets it up, whatever runs it (runLearnExperiment, the
/// workbench's worker): the map (fresh from the seed, or spec.mapFile; frozen and searching as
/// the spec says), the reference profile, the reflex, the righting delay, the phase box and,
/// for learn, the segment starts. Throws MotorMapFileError, std::invalid_argument.
std::unique_ptr<LearningSession> makeLearningSession(const ExperimentSpec& spec, Simulation& sim);
/// The map a run of spec starts with: fresh from the seed, or spec.mapFile; frozen, searching
/// and with the frozen gain as the spec says. Throws MotorMapFileError.
MotorMap initialMotorMap(const ExperimentSpec& spec);

/// SegmentStarts::Tiles' phases, one pair per segment of the profile: the spec's start
/// phases, then the centres of the map's tiles in turn (round the lattice when there are more
/// segments than tiles).
std::vector<PhasePair> tileSegmentStarts(const ExperimentSpec& spec, const ReferenceProfile& profile,
                                         const MotorMapParams& map);

/// Neurons that won at least `times` learning steps.
int neuronsWinning(const MotorMap& map, int times);
/// A learning run reached its reference: learn, the mean |error| of its last 20 iterations
/// within kInBandBlS; track and generalize, every segment's last third within it.
bool runInBand(const LearnResult& r, ExperimentKind kind);

}  // namespace hexafly
