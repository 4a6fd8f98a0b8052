// Tests for physics/learning_session.cpp on the real robot: the Motor Map's phases
// stay in the phase box (a start outside it is brought in), the map learns the increment that
// was applied, and a robot wedged at a wall is rescued.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/falling_gait_map.h"

#include "lab/registry/registry.h"
#include "lab/runners/learning_experiments.h"
#include "lab/runners/run_experiment.h"
#include "physics/learning_session.h"
#include "tests/physics/physics_test_util.h"

using namespace hexafly;

TEST(LearningSession, PhasesStayInTheBoxAndTheMapLearnsWhatWasApplied) {
    ExperimentSpec cfg = ExperimentSpec::forKind(ExperimentKind::Learn);
    SimulationConfig sc = cfg.sim;
    sc.controller.phases = gaitPhases(Gait::G2);  // (240, 120): below the box's phi3 range
    Simulation sim(sc, 3);
    LearningSession session(sim, MotorMap(cfg.map, 3), ReferenceProfile::constant(0.57), cfg.avoidance);
    const PhaseBox box = ExperimentSpec::g1PhaseBox();
    session.setPhaseBox(box);
    ASSERT_FALSE(box.contains(sim.controller().phases()));
    std::vector<PhasePair> after;  // phases right after each iteration's action
    while (sim.time() < 120.0) {
        sim.step();
        if (session.afterStep()) {
            const PhasePair p = sim.controller().phases();
            ASSERT_TRUE(box.contains(p)) << "phases (" << p.phi2 << ", " << p.phi3 << ") at " << sim.time() << " s";
            after.push_back(p);
        }
    }
    const auto& its = session.learner().iterations();
    ASSERT_GE(its.size(), 10u);
    ASSERT_EQ(its.size(), after.size());
    // Iteration k+1 logs (and the map learned) the increment applied after iteration k: the
    // phase change it caused, reflections included.
    for (std::size_t k = 1; k + 1 < its.size(); ++k) {
        EXPECT_NEAR(its[k + 1].dphi2, std::remainder(after[k].phi2 - after[k - 1].phi2, 360.0), 1e-9) << k;
        EXPECT_NEAR(its[k + 1].dphi3, std::remainder(after[k].phi3 - after[k - 1].phi3, 360.0), 1e-9) << k;
    }
}

TEST(LearningSession, TheBoxCanBeSwitchedOffAndRejectsBadRanges) {
    ExperimentSpec cfg = ExperimentSpec::forKind(ExperimentKind::Learn);
    Simulation sim(cfg.sim, 1);
    LearningSession session(sim, MotorMap(cfg.map, 1), ReferenceProfile::constant(0.57), cfg.avoidance);
    PhaseBox bad = ExperimentSpec::g1PhaseBox();
    bad.phi2 = {300, 200};
    EXPECT_THROW(session.setPhaseBox(bad), std::invalid_argument);
    EXPECT_TRUE(session.phaseBox().enabled == false) << "a rejected box leaves the old one";
    session.setPhaseBox(ExperimentSpec::g1PhaseBox());
    EXPECT_TRUE(session.phaseBox().enabled);
    session.setPhaseBox(PhaseBox{});
    EXPECT_FALSE(session.phaseBox().enabled);
    // Switched off, a start far outside the default box (the tripod, phi3 = 0) stays outside
    // after the map's first increment (the box would have reflected it inside).
    SimulationConfig sc = cfg.sim;
    sc.controller.phases = gaitPhases(Gait::G3);
    Simulation free(sc, 2);
    LearningSession open(free, MotorMap(cfg.map, 2), ReferenceProfile::constant(0.57), cfg.avoidance);
    open.setPhaseBox(PhaseBox{});
    int iterations = 0;
    for (int i = 0; i < 2000 && iterations < 2; ++i) {
        free.step();
        iterations += open.afterStep() ? 1 : 0;
    }
    ASSERT_EQ(iterations, 2);
    EXPECT_FALSE(ExperimentSpec::g1PhaseBox().contains(free.controller().phases()))
        << free.controller().phases().phi2 << ", " << free.controller().phases().phi3;
}

TEST(LearningSession, AWedgedRobotIsRescuedAndFacesTheCentre) {
    // A 9 mm arena: the head rays see a wall whichever way the robot turns, so each turn is
    // blocked; after turning one way and the other, the robot is lifted and faced to the centre.
    // (Seed 3: with some seeds a turn clears the corner in time and no rescue is needed.)
    ExperimentSpec cfg = ExperimentSpec::forKind(ExperimentKind::Learn);
    Simulation sim(hexafly::testing::wedgingArena(cfg.sim), 3);
    LearningSession session(sim, MotorMap(cfg.map, 3), ReferenceProfile::constant(0.57), cfg.avoidance);
    session.setMode(LearningSession::Mode::Off);
    while (sim.time() < 120.0 && session.rescues() == 0) {
        sim.step();
        session.afterStep();
    }
    ASSERT_GE(session.rescues(), 1) << "reflex escapes: " << session.reflex().escapes();
    EXPECT_GE(session.reflex().escapes(), 2);
    const SimSnapshot& s = sim.snapshot();
    const double toCentre = std::atan2(-s.body.xyz.y(), -s.body.xyz.x()) * 180.0 / 3.14159265358979323846;
    EXPECT_NEAR(std::remainder(s.headingDeg - toCentre, 360.0), 0.0, 5.0) << "faces the centre after the rescue";
    EXPECT_FALSE(session.reflex().active());
}

TEST(LearningSession, TheMapInputIsSelectable) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
    // The default: the paper's map, the speed error alone, input weights that move with a
    // rewarded trial (Eq. 5.12), unsigned steps.
    EXPECT_EQ(spec.map.inputDim, 1);
    EXPECT_FALSE(spec.map.inputFixed);
    EXPECT_FALSE(spec.map.inputAlwaysLearns);
    EXPECT_FALSE(spec.map.signedSteps);
    EXPECT_EQ(spec.map.rows * spec.map.cols, 9);
    EXPECT_FALSE(MotorMap(spec.map, 1).tilesTheTorus());
    EXPECT_EQ(settingsOf(spec)["learning.map_input"], "error");
    // The tiled map: e and the phases, the nine neurons spread over the torus.
    applyParams(spec, {{"learning.map_input", "error,phases"},
                       {"learning.steps", "signed_error"},
                       {"learning.input_update", "never"}});
    EXPECT_EQ(spec.map.inputDim, 5);
    EXPECT_TRUE(spec.map.inputFixed);
    EXPECT_TRUE(spec.map.signedSteps);
    EXPECT_TRUE(MotorMap(spec.map, 1).tilesTheTorus());
    applyParams(spec, {{"learning.map_input", "error,reference"}});
    EXPECT_EQ(spec.map.inputDim, 2);
    EXPECT_EQ(settingsOf(spec)["learning.map_input"], "error,reference");
    // A (e, v_ref) map runs the learning protocol: each window's input carries the reference.
    Simulation sim(spec.sim, 1);
    LearningSession session(sim, MotorMap(spec.map, 1), ReferenceProfile::constant(0.57), spec.avoidance);
    int iterations = 0;
    for (int i = 0; i < 2000 && iterations < 3; ++i) {
        sim.step();
        iterations += session.afterStep() ? 1 : 0;
    }
    ASSERT_EQ(iterations, 3);
    EXPECT_THROW(applyParams(spec, {{"learning.map_input", "reference"}}), ParamError);
    // e and the phases: a 5-D input (e, then cos/sin of phi2 and phi3, scaled).
    applyParams(spec, {{"learning.map_input", "error,phases"}});
    EXPECT_EQ(spec.map.inputDim, 5);
    Simulation sim5(spec.sim, 1);
    LearningSession s5(sim5, MotorMap(spec.map, 1), ReferenceProfile::constant(0.57), spec.avoidance);
    iterations = 0;
    for (int i = 0; i < 2000 && iterations < 3; ++i) {
        sim5.step();
        iterations += s5.afterStep() ? 1 : 0;
    }
    EXPECT_EQ(iterations, 3);
}

// A frozen run without a map first learns one: from G1, with the frozen spec's map settings,
// on the pre-learning reference (by default the paper's single 0.57 BL/s; whatever
// learning.prelearn_speeds_bl_s says otherwise, in equal segments over learn's duration).
TEST(LearningSession, TheMapOfAFrozenRunIsLearnedOnThePreLearningReference) {
    ExperimentSpec track = ExperimentSpec::forKind(ExperimentKind::Track);
    applyParams(track, {{"learning.map_input", "error,reference"}, {"controller.gait", "G3"}});
    ExperimentSpec pre = preLearningSpec(track);
    EXPECT_EQ(pre.kind, ExperimentKind::Learn);
    EXPECT_FALSE(pre.frozen);
    EXPECT_EQ(pre.map.inputDim, 2);
    EXPECT_EQ(pre.sim.controller.phases.phi2, gaitPhases(Gait::G1).phi2);
    EXPECT_EQ(pre.profile.speedsBlS, std::vector<double>({kPaperReferenceBlS}));
    EXPECT_EQ(pre.durationS, 1500.0);
    ExperimentSpec down = track;  // the test's recovery switches hold while its map is learned
    applyParams(down, {{"learning.righting", false}, {"checkpoint_s", 20.0}});
    EXPECT_FALSE(preLearningSpec(down).righting);
    EXPECT_EQ(preLearningSpec(down).checkpointS, 20.0);
    EXPECT_FALSE(validationSpec(down, 2, "m.json").righting);
    applyParams(track, {{"learning.prelearn_speeds_bl_s", nlohmann::json::array({0.46, 0.89, 0.57})}});
    EXPECT_EQ(settingsOf(track)["learning.prelearn_speeds_bl_s"].dump(), "[0.46,0.89,0.57]");
    pre = preLearningSpec(track);
    EXPECT_EQ(pre.profile.speedsBlS, std::vector<double>({0.46, 0.89, 0.57}));
    EXPECT_TRUE(pre.profile.startsS.empty()) << "equal segments over the duration";
    EXPECT_DOUBLE_EQ(pre.referenceProfile().at(pre.durationS / 3 + 1), 0.89);
    EXPECT_THROW(applyParams(track, {{"learning.prelearn_speeds_bl_s", nlohmann::json::array({0.0})}}), ParamError);
    ExperimentSpec learn = ExperimentSpec::forKind(ExperimentKind::Learn);
    EXPECT_THROW(applyParams(learn, {{"learning.prelearn_speeds_bl_s", nlohmann::json::array({0.5})}}), ParamError)
        << "learn has no pre-learning";
}

// learning.fall_fails_trial on the real robot, started at a gait that tips over when the
// reversed-coxa turn turns it away from a wall (docs/MODEL.md §1; the default turn keeps it
// up, so the test turns the old way to have falls): each fall with an action pending fails
// that trial, and the phases go back to where they were before its increment; off (the
// paper's protocol), no trial fails.
TEST(LearningSession, AFallFailsTheTrialAndUndoesItsIncrementOnlyWhenAsked) {
    for (bool fails : {false, true}) {
        ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
        // The map whose phases make this gait fall at the walls.
        applyParams(spec, hexafly::testing::fallingGaitMap({{"learning.fall_fails_trial", fails},
                                                            {"learning.turn_whole_leg", false},
                                                            {"learning.turn_in_swing", false},
                                                            {"controller.phases_deg", {301.0, 222.0}},
                                                            {"reference.speeds_bl_s", {0.50}}}));
        spec.seed = 3;  // as `learn --seed 3` builds it (learning_experiments.cpp)
        Simulation sim(spec.sim, spec.seed);
        LearningSession session(sim, MotorMap(spec.map, spec.seed ^ 0x9e3779b97f4a7c15ull), spec.referenceProfile(),
                                spec.avoidance, spec.rightingDelayS);
        PhasePair before = sim.controller().phases();
        int failed = 0, undone = 0;
        while (sim.time() < 200.0) {
            sim.step();
            session.afterStep();
            const PhasePair p = sim.controller().phases();
            if (session.learner().failedTrials() != failed) {
                ++failed;
                // The failed trial's increment (0 when the map took no step) is taken back.
                const LearnIteration& it = session.learner().iterations().back();
                EXPECT_EQ(it.speedBlS, 0.0);
                EXPECT_NEAR(std::remainder(p.phi2 - (before.phi2 - it.dphi2), 360.0), 0.0, 1e-9) << sim.time();
                EXPECT_NEAR(std::remainder(p.phi3 - (before.phi3 - it.dphi3), 360.0), 0.0, 1e-9) << sim.time();
                undone += std::hypot(it.dphi2, it.dphi3) > 1.0 ? 1 : 0;
            }
            before = p;
        }
        EXPECT_GE(session.falls(), 1) << "the gait falls at the walls";
        if (fails) {
            EXPECT_GE(undone, 1) << "a trial that moved the phases failed and was undone";
            EXPECT_LE(failed, session.falls());
        } else {
            EXPECT_EQ(failed, 0);
        }
    }
}

// learning.turn_inner_gain and turn_outer_gain: while the reflex turns, the inner side's legs
// get the one factor (here 0: they hold), the outer side's the other (here 0.5); walking
// straight, every leg is at +1.
TEST(LearningSession, TheReflexTurnsWithTheInnerSidesStrideFactor) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
    applyParams(spec, {{"learning.turn_inner_gain", 0.0}, {"learning.turn_outer_gain", 0.5}});
    EXPECT_THROW(applyParams(spec, {{"learning.turn_inner_gain", -1.5}}), ParamError);
    EXPECT_THROW(applyParams(spec, {{"learning.turn_outer_gain", -0.1}}), ParamError);
    EXPECT_THROW(applyParams(spec, {{"learning.turn_patience_cycles", 0.0}}), ParamError);
    Simulation sim(spec.sim, 2);
    const auto session = makeLearningSession(spec, sim);
    int turningSteps = 0;
    while (sim.time() < 90.0 && turningSteps < 200) {
        sim.step();
        session->afterStep();
        const int side = session->turningSide();
        for (LegId leg : kAllLegs) {
            const bool inner = (side == 1 && isLeftLeg(leg)) || (side == -1 && !isLeftLeg(leg));
            const double expected = side == AvoidanceReflex::kBackUp ? -1.0 : inner ? 0.0 : side != 0 ? 0.5 : 1.0;
            ASSERT_EQ(sim.controller().strideTarget(leg), expected) << "side " << side << " at " << sim.time() << " s";
        }
        turningSteps += side == 1 || side == -1;
    }
    EXPECT_GT(turningSteps, 0) << "the robot met a wall and turned";
}
