// Named models (lab/registry/models.h): `paper` sets every rule the paper prints, `hexafly` is
// the defaults, a model lies under a scenario's values, an unknown one is refused, and the two
// behaviours the paper is silent on (lifting a wedged robot, righting a fallen one) switch off.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/falling_gait_map.h"

#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "lab/registry/scenario.h"
#include "lab/runners/learning_experiments.h"
#include "lab/studies/study.h"
#include "physics/learning_session.h"
#include "tests/physics/physics_test_util.h"

using namespace hexafly;
using nlohmann::json;

namespace {
ExperimentSpec withModel(ExperimentKind k, const std::string& model) {
    ExperimentSpec s = ExperimentSpec::forKind(k);
    applyParams(s, {{"model", model}});
    return s;
}
}  // namespace

TEST(Models, ThePaperModelSetsEveryPrintedRule) {
    const ExperimentSpec s = withModel(ExperimentKind::Learn, "paper");
    EXPECT_EQ(s.model, "paper");
    const MotorMapParams& m = s.map;
    EXPECT_EQ(m.inputDim, 1) << "the speed error alone";
    EXPECT_EQ(m.rows, 3);
    EXPECT_EQ(m.cols, 3);
    EXPECT_FALSE(m.inputFixed) << "input weights learn (Eq. 5.12)";
    EXPECT_FALSE(m.inputAlwaysLearns) << "... with a rewarded trial only";
    EXPECT_EQ(m.inputRate, 0.0);
    EXPECT_EQ(m.tiledAngleRadius, 0.0) << "from a random start, not a tiling";
    EXPECT_FALSE(m.errorScaledSteps) << "Eq. 5.9's increment as it is";
    EXPECT_FALSE(m.strictImprovement) << "the gate DRF > b_q";
    EXPECT_EQ(m.aInit, 0.8);
    EXPECT_EQ(m.aThreshold, 0.2);
    EXPECT_EQ(m.bInit, 0.0);
    EXPECT_EQ(m.etaFloor, 0.2);
    EXPECT_EQ(m.etaAmp, 0.8);
    EXPECT_EQ(m.etaRate, 0.6);
    EXPECT_EQ(m.lambdaClipDeg, 40.0);
    EXPECT_EQ(m.toleranceBlS, 0.0);
    EXPECT_EQ(m.confirmWindows, 1);
    EXPECT_EQ(m.stallWindows, 0);
    EXPECT_FALSE(m.fallFailsTrial) << "no undo of a failed trial";
    EXPECT_FALSE(m.localLinear || m.outputMean || m.outputSlope || m.blendDeg > 0);
    EXPECT_TRUE(s.phaseBox.enabled) << "within the stable gaits";
    for (Gait g : {Gait::G1, Gait::G2, Gait::G3})
        EXPECT_TRUE(s.phaseBox.contains(gaitPhases(g))) << gaitName(g);
    EXPECT_EQ(s.segmentStarts, SegmentStarts::WalkOn);

    const ExperimentSpec t = withModel(ExperimentKind::Track, "paper");
    EXPECT_EQ(t.preLearnSpeedsBlS, std::vector<double>{0.57}) << "learned at the reference";
    EXPECT_EQ(t.preLearnRounds, 1) << "once, no check";
    EXPECT_EQ(t.preLearnDurationS, 1500.0);
    EXPECT_EQ(t.frozenErrorScaleBlS, 0.0) << "frozen with the gain it learned with";
    EXPECT_TRUE(t.frozen) << "the test is frozen under either model";
    EXPECT_EQ(t.profile.speedsBlS, (std::vector<double>{0.71, 0.57, 0.71})) << "the model leaves the experiment";
}

// The gait region of the paper model: a step past G1's corner is reflected back inside it.
TEST(Models, APaperStepPastTheGaitRegionIsReflectedInside) {
    const PhaseBox box = withModel(ExperimentKind::Learn, "paper").phaseBox;
    const PhasePair p = box.reflect({275.0, 190.0});  // G1 (270, 180) + (5, 10)
    EXPECT_DOUBLE_EQ(p.phi2, 265.0);
    EXPECT_DOUBLE_EQ(p.phi3, 170.0);
    const PhasePair q = box.reflect({175.0, 350.0});  // G3 (180, 0) + (-5, -10)
    EXPECT_DOUBLE_EQ(q.phi2, 185.0);
    EXPECT_DOUBLE_EQ(q.phi3, 10.0);
}

TEST(Models, TheHexaflyModelIsTheDefaultsAndEveryModelFitsEveryKind) {
    for (ExperimentKind k : allExperimentKinds()) {
        json a = settingsOf(ExperimentSpec::forKind(k)), b = settingsOf(withModel(k, "hexafly"));
        EXPECT_EQ(a, b) << experimentName(k);
        EXPECT_EQ(a["model"], "hexafly") << "every summary records its model";
        for (const Model& m : models())
            EXPECT_NO_THROW(withModel(k, m.name)) << m.name << " for " << experimentName(k);
    }
    for (const Model& m : models())
        for (const ModelValue& v : m.values) {
            EXPECT_NE(findExperimentParam(v.param), nullptr) << v.param;
            EXPECT_FALSE(v.source.empty()) << v.param;
        }
    EXPECT_EQ(json(settingsOf(withModel(ExperimentKind::Walk, "paper"))), [] {
        json w = settingsOf(ExperimentSpec::forKind(ExperimentKind::Walk));
        w["model"] = "paper";
        return w;
    }()) << "the paper model changes nothing a walk runs with";
}

TEST(Models, AModelLiesUnderEverythingGivenWithIt) {
    ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Learn);
    applyParams(s, {{"model", "paper"}, {"learning.gate", "strict"}});
    EXPECT_TRUE(s.map.strictImprovement) << "given beats the model";
    EXPECT_FALSE(s.map.errorScaledSteps) << "the rest is the model's";
    const Scenario sc = parseScenario(
        R"({"format": "hexafly-scenario", "version": 1, "experiment": "learn", "model": "paper",
            "learning": {"steps": "signed_error"}})",
        "/tmp/paper-scenario.json");
    EXPECT_EQ(sc.spec.model, "paper");
    EXPECT_TRUE(sc.spec.map.errorScaledSteps && sc.spec.map.signedSteps) << "the scenario beats its model";
    EXPECT_EQ(sc.spec.map.inputDim, 1);
    EXPECT_EQ(settingsOf(sc.spec)["learning.steps"], "signed_error");
}

TEST(Models, AnUnknownModelIsRefusedNamingTheKnownOnes) {
    ExperimentSpec s = ExperimentSpec::forKind(ExperimentKind::Learn);
    try {
        applyParams(s, {{"model", "printed"}});
        FAIL() << "accepted";
    } catch (const ParamError& e) {
        EXPECT_EQ(e.field, "model");
        EXPECT_NE(std::string(e.what()).find("hexafly|paper|gait_line"), std::string::npos) << e.what();
    }
    EXPECT_EQ(findModel("printed"), nullptr);
    EXPECT_EQ(modelNameList(), "hexafly, paper, gait_line");
}

// learning.wedge_lift: the 9 mm arena of AWedgedRobotIsRescuedAndFacesTheCentre, where the
// robot is lifted after its turn is blocked both ways; switched off, it never is.
TEST(Models, AWedgedRobotIsLeftWhereItIsWithoutTheLift) {
    ExperimentSpec cfg = ExperimentSpec::forKind(ExperimentKind::Learn);
    applyParams(cfg, {{"learning.wedge_lift", false}});
    Simulation sim(hexafly::testing::wedgingArena(cfg.sim), 3);
    LearningSession session(sim, MotorMap(cfg.map, 3), ReferenceProfile::constant(0.57), cfg.avoidance);
    session.setMode(LearningSession::Mode::Off);
    while (sim.time() < 60.0 && session.reflex().escapes() < 4) {
        sim.step();
        session.afterStep();
    }
    EXPECT_GE(session.reflex().escapes(), 4) << "blocked one way and the other, again and again";
    EXPECT_EQ(session.rescues(), 0);
}

// learning.righting: the gait and seed of AFallFailsTheTrialAndUndoesItsIncrementOnlyWhenAsked,
// which tips over at the walls with the reversed-coxa turn. With righting the robot is put
// back on its feet after 1 s on its back; without, the fall is counted all the same and the
// robot lies until its legs roll it back (with this seed after several seconds).
TEST(Models, AFallenRobotStaysDownWithoutRighting) {
    for (bool righting : {true, false}) {
        ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Learn);
        // The map whose phases make this gait fall at the walls.
        applyParams(spec, hexafly::testing::fallingGaitMap({{"learning.righting", righting},
                                                            {"learning.turn_whole_leg", false},
                                                            {"learning.turn_in_swing", false},
                                                            {"controller.phases_deg", {301.0, 222.0}},
                                                            {"reference.speeds_bl_s", {0.50}}}));
        spec.seed = 3;
        Simulation sim(spec.sim, spec.seed);
        const auto session = makeLearningSession(spec, sim);
        double downSince = -1, firstDownS = -1;  // the first spell on its back
        while (sim.time() < 100.0 && firstDownS < 0) {
            sim.step();
            session->afterStep();
            if (!sim.snapshot().upright && downSince < 0)
                downSince = sim.time();
            if (sim.snapshot().upright && downSince >= 0)
                firstDownS = sim.time() - downSince;
        }
        ASSERT_GE(firstDownS, 0) << "the gait falls at the walls and gets back up (righting " << righting << ")";
        EXPECT_EQ(session->falls(), 1) << righting;
        if (righting)
            EXPECT_NEAR(firstDownS, spec.rightingDelayS, 0.05) << "put back after the delay";
        else
            EXPECT_GT(firstDownS, 2 * spec.rightingDelayS) << "left to get up by itself";
    }
}

// study --ladder paper-to-hexafly: the departures, applied in order to the paper model, give
// every value the hexafly model runs with; each one changes something.
TEST(Models, TheLadderFromPaperToHexaflyEndsAtHexaflysValues) {
    for (ExperimentKind k : {ExperimentKind::Learn, ExperimentKind::Track, ExperimentKind::Generalize}) {
        std::vector<LadderChange> changes;
        for (const ModelValue& v : paperToHexaflyLadder())
            if (v.kinds & kindBit(k))
                changes.push_back({v.param, v.value, v.param});
        const StudyFactor ladder = ladderFactor(changes);
        json below = settingsOf(withModel(k, "paper"));
        for (std::size_t l = 1; l < ladder.values.size(); ++l) {
            std::map<std::string, json> values = ladder.valuesAt(l);
            values["model"] = "paper";
            ExperimentSpec s = ExperimentSpec::forKind(k);
            applyParams(s, values);
            const json here = settingsOf(s);
            EXPECT_NE(here, below) << experimentName(k) << ": rung " << l << " changes nothing";
            below = here;
        }
        for (const ModelValue& v : paperToHexaflyLadder())  // (what a learn run does not use)
            if (!(v.kinds & kindBit(k)) && below.contains(v.param))
                below[v.param] = v.value;
        json hexafly = settingsOf(ExperimentSpec::forKind(k));
        below["model"] = "hexafly";
        EXPECT_EQ(below, hexafly) << experimentName(k);
    }
}

TEST(Models, EveryRungOfTheLadderSaysWhetherItIsAMechanismAndWhatItAnswers) {
    for (const ModelValue& v : paperToHexaflyLadder()) {
        EXPECT_TRUE(v.role == "mechanism" || v.role == "engineering") << v.param << ": '" << v.role << "'";
        EXPECT_GT(v.answers.size(), 20u) << v.param;
        EXPECT_EQ(v.answers.find('"'), std::string::npos) << v.param << " (a CSV cell in ladder.csv)";
        EXPECT_EQ(findLadderChange(v.param, v.value), &v);
    }
    EXPECT_EQ(findLadderChange("learning.gate", "paper"), nullptr);
}
