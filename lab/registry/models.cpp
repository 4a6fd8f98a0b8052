// The named models' tables (docs/MODEL.md §2 reads each printed sentence).
#include "lab/registry/models.h"

#include "lab/registry/experiment_spec.h"

namespace hexafly {

using nlohmann::json;

namespace {

// Section 5.3 (Eqs. 5.9-5.12, Table 5.2) and 5.5 (the protocol), value by value.
std::vector<ModelValue> paperValues() {
    return {
        {"learning.map_input", "error",
         "§5.5: \"For a first trial we considered a fixed speed, limiting the input to the speed error\""},
        {"learning.lattice_rows", 3, "§5.5: \"a 3 x 3 lattice was adopted in the Kohonen layer\""},
        {"learning.lattice_cols", 3, "§5.5: \"a 3 x 3 lattice\""},
        {"learning.input_update", "rewarded",
         "Eq. 5.12: \"If DRF > b_q, the weights of the winner neuron and those of its neighbors are updated\" "
         "(input and output weights), from a random start (\"once randomly initialized the input and output "
         "weights\")"},
        {"learning.input_rate", 0.0, "Eq. 5.12: the input weights move at the same eta as the output weights"},
        {"learning.steps", "paper", "Eq. 5.9: A_q = w_q,out + a_q lambda, the increment as it is"},
        {"learning.step_length_deg", 0.0, "Eq. 5.9: a step is as long as the output and search make it"},
        {"learning.explore_deg", 20.0,
         "Eq. 5.9 and Table 5.2: lambda Gaussian with zero mean in [-40, 40] deg (its sd is not printed: 20, "
         "so that the bounds are 2 sd)"},
        {"learning.gate", "paper", "Eq. 5.12: learn when DRF > b_q, b_q = 0 at the start (Table 5.2)"},
        {"learning.search_floor", 0.2,
         "Eq. 5.11 and Table 5.2: a_q from 0.8 decays towards a_thr = 0.2 for the winner and its neighbours"},
        {"learning.eta_floor", 0.2, "Table 5.2: eta = 0.2 + 0.8 exp(-0.6 t)"},
        {"learning.tolerance_bl_s", 0.0, "Eq. 5.9: every error moves the phases (no dead band)"},
        {"learning.confirm_windows", 1, "§5.5: each trial is judged by its own window"},
        {"learning.local_linear", false, "§5.3: each neuron's output is one pair of weights"},
        {"learning.blend_deg", 0.0, "§5.3: winner-take-all (\"the neuron q which best matches the pattern\")"},
        {"learning.output_mean", false, "Eq. 5.12: the outputs move at eta"},
        {"learning.output_slope", false, "Eq. 5.12: the outputs move towards the rewarded action"},
        {"learning.stall_windows", 0, "§5.5: \"the learning process waits until the procedure is completed\""},
        {"learning.fall_fails_trial", false,
         "§5.5: \"if this choice is a failure ... the simulator cannot come back to the previous stage. "
         "Instead it continues with the applied phase\""},
        {"learning.phase_box", json{{"phi2", {180.0, 270.0}}, {"phi3", {0.0, 180.0}}},
         "§5.3: \"we preferred to move within the set of stable gaits G1, G2, G3\": the phases stay in the "
         "box the three gaits span, (phi2, phi3) in [180, 270] x [0, 180] deg (a step past an edge is "
         "reflected back inside)"},
        {"learning.segment_starts", "walk_on", "§5.5: one learning run from its start gait"},
        {"learning.prelearn_speeds_bl_s", json::array({0.57}),
         "§5.5 and Fig. 5.6: the map is learned at the target speed 0.57 BL/s"},
        {"learning.prelearn_duration_s", 1500.0, "Fig. 5.6: about 1500 s of learning"},
        {"learning.prelearn_rounds", 1, "§5.5: the map is learned once, then tested frozen"},
        {"learning.frozen_error_scale_bl_s", 0.0, "§5.5: the frozen map acts with the gain it learned with"},
    };
}

std::vector<ModelChoice> paperSilence() {
    return {
        {"contacts", "hexafly's: pad slip and power-stroke adhesion (physics.*), as calibrated to Table 5.1"},
        {"the reflex's turn",
         "hexafly's: the inner legs' whole stride reversed, changed in swing (learning.turn_whole_leg, "
         "learning.turn_in_swing); the paper says only \"a turning strategy is applied\""},
        {"a wedged robot", "hexafly's: lifted, faced to the arena's centre and put down (learning.wedge_lift)"},
        {"a fallen robot", "hexafly's: put back on its feet after 1 s where it lies (learning.righting)"},
        {"blow-ups",
         "hexafly's: the robot is put back where it last stood healthy and the run goes on, each recovery recorded"},
        {"the map's unprinted rates",
         "hexafly's: rho = 0.1 (Eq. 5.10), eta_a = 0.05 (Eq. 5.11), neighbourhood sd 0.5 lattice units "
         "(learning.neighbourhood), w_in ~ U(-0.4, 0.4) BL/s, w_out ~ U(-10, 10) deg, t of eta counted in "
         "trials"},
    };
}

constexpr std::uint32_t kFrozen = kindBit(ExperimentKind::Track) | kindBit(ExperimentKind::Generalize);

std::vector<ModelValue> buildLadder() {
    const std::string M = "mechanism", E = "engineering";
    return {
        {"learning.steps", "error", "error-scaled steps: s = min(1, |e| / 0.25 BL/s) times the map's step", kAllKinds,
         M, "the step shrinks with the error, so a map near its target stops throwing the phases"},
        {"learning.tolerance_bl_s", 0.025, "a dead band: no step within 0.025 BL/s of the reference", kAllKinds, E,
         "no step within 0.025 BL/s of the target (a deadband, not a property of the robot)"},
        {"learning.step_length_deg", 40.0, "40-deg steps: the map's outputs are directions only", kAllKinds, M,
         "every full step is Table 5.2's 40 deg in the direction the map proposes, so a neuron whose output was "
         "learned short still moves the phases as far as the error asks"},
        {"learning.phase_box", false, "the whole phase torus instead of the gaits' box", kAllKinds, M,
         "the gait region holds no gait as slow as 0.46 BL/s and reaches 0.57 only far from G1, where learning "
         "starts"},
        {"learning.frozen_error_scale_bl_s", 0.125, "a frozen gain twice the learning's (full steps at 0.125 BL/s)",
         kFrozen, M,
         "a frozen map is a proportional controller; at the learning's gain its loop gain along the slope is "
         "below 1 and a new reference is reached too late"},
    };
}

std::vector<Model> buildModels() {
    return {
        {"hexafly",
         "the program's defaults: the paper's CNN-CPG and Motor Map with every departure docs/MODEL.md lists",
         {},
         {}},
        {"paper", "the paper's Motor Map and protocol as printed (§5.3, §5.5, Table 5.2)", paperValues(),
         paperSilence()},
        {"gait_line",
         "the baseline that needs no learning: hexafly's defaults with the gait line's integral controller in "
         "place of the Motor Map (docs/MODEL.md §3)",
         {{"learning.controller", "gait_line",
           "the claim that the Motor Map is needed, against a classical controller"}},
         {}},
    };
}

}  // namespace

const std::vector<Model>& models() {
    static const std::vector<Model> m = buildModels();
    return m;
}

const Model* findModel(const std::string& name) {
    for (const Model& m : models())
        if (m.name == name)
            return &m;
    return nullptr;
}

const std::vector<ModelValue>& paperToHexaflyLadder() {
    static const std::vector<ModelValue> l = buildLadder();
    return l;
}

const ModelValue* findLadderChange(const std::string& param, const json& value) {
    for (const ModelValue& v : paperToHexaflyLadder())
        if (v.param == param && v.value == value)
            return &v;
    return nullptr;
}

std::string modelNameList() {
    std::string s;
    for (const Model& m : models())
        s += (s.empty() ? "" : ", ") + m.name;
    return s;
}

}  // namespace hexafly
