// Speed-control experiments of the paper's §5.5 on the walking robot: `learn` (the Motor Map
// learns the phase increments that hold a reference speed, Figs. 5.4-5.7) and `track` (a
// frozen map follows a reference profile, Fig. 5.8). The robot walks in a walled arena; the
// avoidance reflex turns it away from walls and inhibits learning meanwhile.
#pragma once

#include <optional>
#include <string>

#include "experiments/walking_experiments.h"
#include "learning/avoidance_reflex.h"
#include "learning/motor_map.h"
#include "learning/phase_box.h"
#include "learning/speed_learner.h"

namespace hexafly {

struct LearnExperimentConfig {
    std::string experiment = "learn";   ///< "learn" or "track" (names the files and summary)
    SimulationConfig sim = learningSimulationConfig();
    MotorMapParams map;
    std::optional<std::string> mapFile; ///< start from a saved map instead of a fresh one
    bool frozen = false;                ///< test phase: act with w_out, no exploration, no learning
    ReferenceProfile profile = ReferenceProfile::constant(0.57);
    AvoidanceParams avoidance;
    PhaseBox phaseBox = defaultPhaseBox();  ///< where the map may take the phases
    SpeedProtocol protocol;             ///< step period and body length are taken from the simulation
    std::optional<Gait> gait = Gait::G1;
    double durationS = 1500.0;
    std::uint64_t seed = 1;
    double sampleDtS = 0.05;            ///< s between trajectory rows
    double rightingDelayS = 1.0;        ///< a robot fallen this long is put back on its feet
    double steppingWindowS = 15.0;      ///< s of per-step contacts kept for the stepping diagram

    /// The paper's 60 mm walled arena, robot at its centre.
    static SimulationConfig learningSimulationConfig();
    /// The default confinement of the learned phases (see docs/ARCHITECTURE.md, "Speed learning").
    static PhaseBox defaultPhaseBox();
};

struct SegmentResult {
    double targetBlS = 0;
    double startS = 0, endS = 0;
    double meanSpeedLastThirdBlS = 0;   ///< mean over the iterations in the segment's last third
    std::optional<double> timeToBandS;  ///< from the segment start to the first |e| <= 0.05
};

/// Per-iteration state for figures (Figs. 5.4-5.6) and per-step contacts of the last stretch
/// of the run (the stepping diagram, Fig. 5.7).
struct LearnHistory {
    std::vector<LearnIteration> iterations;
    std::vector<std::vector<double>> wIn;   ///< [iteration][neuron] first input component
    std::vector<std::vector<double>> wOut2; ///< [iteration][neuron] dphi2 output
    std::vector<std::vector<double>> wOut3; ///< [iteration][neuron] dphi3 output
    std::vector<double> phi2, phi3;         ///< phases after each iteration (deg)
    double steppingT0 = 0, steppingDt = 0;
    std::vector<std::array<bool, kLegCount>> steppingContact, steppingCommanded;
};

struct LearnResult {
    LearnHistory history;
    int iterations = 0;
    double finalSpeedBlS = 0;           ///< mean of the last 5 measured iterations
    double meanAbsErrorLast20 = 0;      ///< BL/s, over the last 20 measured iterations
    int avoidanceEvents = 0;
    double wallTimeS = 0;               ///< wall time of the stepping loop
    int reflexEscapes = 0;              ///< blocked turns that turned the other way
    int rescues = 0;                    ///< wedged robots lifted and turned to the centre
    int discardedWindows = 0;
    int falls = 0;                      ///< times the robot was put back on its feet
    std::vector<SegmentResult> segments;
    std::string mapFile;
    std::string summaryFile;
    MotorMap map{MotorMapParams{}, 0};
    bool blewUp = false;
    std::string message;                ///< what stopped the run early
};

LearnResult runLearnExperiment(const LearnExperimentConfig& cfg, OutputDir& out, const ProgressFn& progress = {});

}  // namespace hexafly
