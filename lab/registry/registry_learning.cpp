// The registry's entries of the Motor Map experiments: reference.* and learning.*.
#include <cmath>
#include <stdexcept>

#include "core/params/param.h"
#include "lab/registry/registry_builders.h"

namespace hexafly::params_detail {

namespace {

json phaseBoxJson(const PhaseBox& b) {
    if (!b.enabled)
        return false;
    return json{{"phi2", {b.phi2.lo, b.phi2.hi}}, {"phi3", {b.phi3.lo, b.phi3.hi}}};
}

PhaseBox phaseBoxOf(const json& v) {
    PhaseBox b;
    if (v.is_boolean() && !v.get<bool>())
        return b;
    if (!v.is_object() || v.size() != 2 || !v.contains("phi2") || !v.contains("phi3"))
        throw std::invalid_argument(R"(must be false or {"phi2": [lo, hi], "phi3": [lo, hi]} in degrees)");
    auto rangeOf = [](const json& r, const char* name) {
        if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
            throw std::invalid_argument(std::string(name) + " must be [lo, hi] in degrees, got " + jsonText(r));
        return PhaseRange{r[0].get<double>(), r[1].get<double>()};
    };
    b.enabled = true;
    b.phi2 = rangeOf(v["phi2"], "phi2");
    b.phi3 = rangeOf(v["phi3"], "phi3");
    validatePhaseBox(b);
    return b;
}

// Command line: "P2LO:P2HI,P3LO:P3HI" (degrees) or "off".
json phaseBoxText(const std::string& text) {
    if (text == "off" || text == "false")
        return false;
    const auto comma = text.find(',');
    auto part = [&](const std::string& s) {
        const auto colon = s.find(':');
        char* e1 = nullptr;
        char* e2 = nullptr;
        if (colon != std::string::npos) {
            const std::string lo = s.substr(0, colon), hi = s.substr(colon + 1);
            const double a = std::strtod(lo.c_str(), &e1), b = std::strtod(hi.c_str(), &e2);
            if (!lo.empty() && !hi.empty() && *e1 == 0 && *e2 == 0)
                return json{a, b};
        }
        throw std::invalid_argument("range '" + s + "' is not LO:HI in degrees");
    };
    if (comma == std::string::npos)
        throw std::invalid_argument("needs PHI2LO:PHI2HI,PHI3LO:PHI3HI or off, got '" + text + "'");
    return json{{"phi2", part(text.substr(0, comma))}, {"phi3", part(text.substr(comma + 1))}};
}

// reference.* and the prelearning of track and generalize.
void addReferenceParams(std::vector<ExperimentParam>& r) {
    using T = ParamType;
    {
        ParamInfo p = range(info("reference.speeds_bl_s", "profile", "BL/s", T::Reals,
                                 "reference speeds, one per segment (--target V: one speed)"),
                            0.05, 2);
        r.push_back(plain<std::vector<double>>(
            p, kLearningKinds, [](auto& s) -> auto& { return s.profile.speedsBlS; }));
    }
    {
        ParamInfo p =
            range(info("learning.prelearn_speeds_bl_s", "", "BL/s", T::Reals,
                       "without --map: the reference speeds the map is first learned on from G1, "
                       "in equal segments over learning.prelearn_duration_s (default 0.57, the paper's single "
                       "reference; e.g. 0.46,0.89,0.57,0.71,0.46,0.71,0.89,0.57,0.71,0.46 visits 0.46-0.89)"),
                  0.05, 2);
        r.push_back(plain<std::vector<double>>(
            p, kindBit(ExperimentKind::Track) | kindBit(ExperimentKind::Generalize),
            [](auto& s) -> auto& { return s.preLearnSpeedsBlS; }));
    }
    r.push_back(enumChoice<SegmentStarts>(
        info("learning.segment_starts", "", "", T::Choice,
             "where each reference segment of the learning begins (learn's; for track and generalize the "
             "map's learned first): walk_on, from where the last one left; tiles, segment 0 from the start "
             "gait and segment k from the centre of tile k - 1 of the map's lattice on the phase torus "
             "(phi2 along its columns, phi3 along its rows), so that the map meets every tile's slope"),
        {"walk_on", "tiles"}, kLearningKinds, [](auto& s) -> auto& { return s.segmentStarts; }));
    r.push_back(plain<double>(
        range(info("learning.prelearn_duration_s", "", "s", T::Real,
                   "without --map: how long the map is first learned (learn's default duration)"),
              1, 1e6),
        kindBit(ExperimentKind::Track) | kindBit(ExperimentKind::Generalize),
        [](auto& s) -> auto& { return s.preLearnDurationS; }));
    r.push_back(plain<int>(
        range(info("learning.prelearn_rounds", "", "", T::Integer,
                   "without --map: > 1, the map is learned in rounds of learning.prelearn_duration_s, each "
                   "continuing the last one's map, until, frozen, it holds every segment of the validation "
                   "profile within 0.05 BL/s (engineering, not the paper's: it keeps the maps that pass; the check "
                   "is another run, with a seed of its own), at most this many; 1 (default): one learning and "
                   "no check, the paper's"),
              1, 20),
        kindBit(ExperimentKind::Track) | kindBit(ExperimentKind::Generalize),
        [](auto& s) -> auto& { return s.preLearnRounds; }));
    r.push_back(plain<std::vector<double>>(
        range(info("learning.validation_speeds_bl_s", "", "BL/s", T::Reals,
                   "with learning.prelearn_rounds > 1: the reference speeds of the check, from G1, one "
                   "segment of learning.validation_segment_s each (keep them apart from the test's)"),
              0.05, 2),
        kindBit(ExperimentKind::Track) | kindBit(ExperimentKind::Generalize),
        [](auto& s) -> auto& { return s.validationSpeedsBlS; }));
    r.push_back(plain<double>(
        range(info("learning.validation_segment_s", "", "s", T::Real,
                   "with learning.prelearn_rounds > 1: how long each speed of the check lasts"),
              10, 1e5),
        kindBit(ExperimentKind::Track) | kindBit(ExperimentKind::Generalize),
        [](auto& s) -> auto& { return s.validationSegmentS; }));
    {
        ParamInfo p = range(
            info("reference.starts_s", "", "s", T::Reals, "start of each reference segment, the first 0"), 0, 1e6);
        p.nullable = true;
        p.nullMeaning = "equal segments over the duration";
        r.push_back({p, kLearningKinds,
                     [](const ExperimentSpec& s) {
                         return s.profile.startsS.empty() ? json(nullptr) : json(s.profile.startsS);
                     },
                     [](ExperimentSpec& s, const json& v) {
                         s.profile.startsS = v.is_null() ? std::vector<double>{} : v.get<std::vector<double>>();
                     }});
    }
}

// The session around the map: mode, map file, gate, reflex, search, phase box.
void addSessionParams(std::vector<ExperimentParam>& r) {
    using T = ParamType;
    r.push_back({choices(info("learning.mode", "", "", T::Choice,
                              "the map learns (on), acts with frozen weights (frozen), or acts with frozen weights "
                              "and still explores, its search scaled by the error like its steps (frozen_search); "
                              "track and generalize test with frozen weights as the paper does, and with on the map "
                              "they learn first goes on learning during the test (not the paper's test)"),
                         {"on", "frozen", "frozen_search"}),
                 kLearningKinds,
                 [](const ExperimentSpec& s) {
                     return json(!s.frozen ? "on" : s.frozenSearch ? "frozen_search" : "frozen");
                 },
                 [](ExperimentSpec& s, const json& v) {
                     s.frozen = v != "on";
                     s.frozenSearch = v == "frozen_search";
                 }});
    r.push_back(enumChoice<SpeedControl>(
        info("learning.controller", "", "", T::Choice,
             "what sets the phases: motor_map, the paper's Motor Map (track and generalize learn it first and test "
             "it frozen); gait_line, the baseline that needs no learning, an integral law that moves the phases "
             "along the line through G3, G2 and G1 (continued to (360, 360)) by the speed error of every window, "
             "at most 40 deg per phase (docs/MODEL.md §3): no map is learned, the experiment's run is its test"),
        {"motor_map", "gait_line"}, kLearningKinds, [](auto& s) -> auto& { return s.control; }));
    r.push_back(plain<double>(
        range(info("learning.gait_line_gain", "", "1/(BL/s)", T::Real,
                   "with learning.controller=gait_line: how far along the line (its length 1, G3 to the corner "
                   "(360, 360)) a window's speed error of 1 BL/s moves the phases; 1.5 is half the dead-beat gain "
                   "of Table 5.1's slope from G3 to G1"),
              0.01, 100, false),
        kLearningKinds, [](auto& s) -> auto& { return s.gaitLine.gain; }));
    {
        ParamInfo p = info("learning.map", "map", "", T::Text, "a saved Motor Map (JSON) to start from or to act with");
        p.isFile = true;
        p.nullable = true;
        p.nullMeaning = "a fresh map; track and generalize learn one first";
        r.push_back({p, kLearningKinds,
                     [](const ExperimentSpec& s) { return s.mapFile ? json(*s.mapFile) : json(nullptr); },
                     [](ExperimentSpec& s, const json& v) {
                         s.mapFile = v.is_null() ? std::nullopt : std::optional<std::string>(v.get<std::string>());
                     }});
    }
    r.push_back(
        {choices(info("learning.gate", "gate", "", T::Choice,
                      "learn from a trial: paper, Eq. 5.12 as printed, DRF > b; strict, only when DRF > max(b, 0)"),
                 {"paper", "strict"}),
         kLearningKinds, [](const ExperimentSpec& s) { return json(s.map.strictImprovement ? "strict" : "paper"); },
         [](ExperimentSpec& s, const json& v) { s.map.strictImprovement = v == "strict"; }});
    {
        ParamInfo p = info("learning.avoidance", "", "", T::Bool, "the wall and obstacle avoidance reflex");
        p.cliOff = "no-avoidance";
        r.push_back(plain<bool>(
            p, kLearningKinds, [](auto& s) -> auto& { return s.avoidance.enabled; }));
    }
    r.push_back(plain<double>(
        range(info("learning.avoid_trigger_mm", "", "mm", T::Real,
                   "the avoidance reflex turns when a head ray sees a wall or obstacle closer than this "
                   "(3.75 mm = 1.5 BL; the rays reach 15 mm)"),
              0.5, 15, false),
        kLearningKinds, [](auto& s) -> auto& { return s.avoidance.triggerDistanceMm; }));
    r.push_back(plain<double>(
        range(info("learning.turn_inner_gain", "", "", T::Real,
                   "while the avoidance reflex turns, the inner side's stride factor: -1 reverses its "
                   "stride (turning on the spot), 0 steps those legs in place (a pivot about them), in "
                   "between a shorter stride"),
              -1, 1),
        kLearningKinds, [](auto& s) -> auto& { return s.avoidance.innerStride; }));
    r.push_back(plain<double>(
        range(info("learning.turn_outer_gain", "", "", T::Real,
                   "while the avoidance reflex turns, the outer side's stride factor: 1 walks it on; "
                   "with learning.turn_inner_gain = -this the robot turns on the spot at this amplitude"),
              0, 1),
        kLearningKinds, [](auto& s) -> auto& { return s.avoidance.outerStride; }));
    r.push_back(plain<bool>(
        info("learning.turn_whole_leg", "", "", T::Bool,
             "a turning leg's femur and tibia follow its coxa's stride factor, so the foot stays on its "
             "stance line (a reversed stride retraces it); false: the coxa alone changes (the reversed-coxa "
             "turn), and a reversed front or hind foot sweeps 0.7-1.2 mm sideways in stance"),
        kLearningKinds, [](auto& s) -> auto& { return s.avoidance.strideChange.wholeLeg; }));
    r.push_back(plain<bool>(
        info("learning.turn_in_swing", "", "", T::Bool,
             "a leg's stride factor changes only while its foot swings (reaching the new one by "
             "touchdown), as the turn begins and ends; false: every leg at once, stance legs too"),
        kLearningKinds, [](auto& s) -> auto& { return s.avoidance.strideChange.inSwing; }));
    r.push_back(plain<double>(
        range(info("learning.turn_patience_cycles", "", "cycles", T::Real,
                   "a reflex turn still blocked after this many step cycles tries the other side; blocked "
                   "both ways, the robot is lifted out and faced to the arena's centre (learning.wedge_lift)"),
              0.5, 100),
        kLearningKinds, [](auto& s) -> auto& { return s.avoidance.stuckCycles; }));
    r.push_back(plain<bool>(
        info("learning.wedge_lift", "", "", T::Bool,
             "a robot wedged at a wall (its reflex turn blocked both ways) is lifted, faced to the arena's "
             "centre and put down where it was (counted as a rescue; the paper is silent); false: the reflex "
             "goes on turning one way and the other"),
        kLearningKinds, [](auto& s) -> auto& { return s.avoidance.wedgeLift; }));
    r.push_back(plain<bool>(
        info("learning.righting", "", "", T::Bool,
             "a robot on its back for 1 s is put back on its feet where it lies (the paper is silent); "
             "false: it stays down until it rolls back by itself (a fall is counted either way)"),
        kLearningKinds, [](auto& s) -> auto& { return s.righting; }));
    r.push_back(plain<double>(
        range(info("learning.explore_deg", "explore", "deg", T::Real,
                   "standard deviation of the exploration noise lambda (clipped to +-40)"),
              0, 180, true),
        kLearningKinds, [](auto& s) -> auto& { return s.map.lambdaSigmaDeg; }));
    {
        ParamInfo p = info("learning.phase_box", "phase-box", "deg", T::Json,
                           "confine the map's phases to {phi2: [lo, hi], phi3: [lo, hi]} (hi may pass 360), or false "
                           "(command line: P2LO:P2HI,P3LO:P3HI or off)");
        p.parseText = phaseBoxText;
        p.check = [](const json& v) { phaseBoxOf(v); };
        r.push_back({p, kLearningKinds, [](const ExperimentSpec& s) { return phaseBoxJson(s.phaseBox); },
                     [](ExperimentSpec& s, const json& v) { s.phaseBox = phaseBoxOf(v); }});
    }
}

// What the map sees and how it steps: input, step scaling, step length, tolerance.
void addStepParams(std::vector<ExperimentParam>& r) {
    using T = ParamType;
    r.push_back(
        {choices(info("learning.map_input", "map-input", "", T::Choice,
                      "the map's input: the speed error e (the paper's); (e, v_ref) so that one map can "
                      "serve several references; or e and the phases (on the circle), so that the map's "
                      "direction can depend on where the robot is (a fresh map's lattice tiles the torus)"),
                 {"error", "error,reference", "error,phases"}),
         kLearningKinds,
         [](const ExperimentSpec& s) {
             return json(s.map.inputDim == 1 ? "error" : s.map.inputDim == 2 ? "error,reference" : "error,phases");
         },
         [](ExperimentSpec& s, const json& v) {
             s.map.inputDim = v == "error" ? 1 : v == "error,reference" ? 2 : 5;
             s.map.tiledAngleRadius = s.map.inputDim == 5 ? kPhaseInputScale : 0.0;
         }});
    r.push_back({choices(info("learning.steps", "steps", "", T::Choice,
                              "phase increments as printed (paper); scaled by min(1, |e| / scale) (error): the map's "
                              "outputs become directions and the error sets the step; or by clamp(e / scale, -1, 1) "
                              "(signed_error): the error's sign turns the step round"),
                         {"paper", "error", "signed_error"}),
                 kLearningKinds,
                 [](const ExperimentSpec& s) {
                     return json(!s.map.errorScaledSteps ? "paper" : s.map.signedSteps ? "signed_error" : "error");
                 },
                 [](ExperimentSpec& s, const json& v) {
                     s.map.errorScaledSteps = v != "paper";
                     s.map.signedSteps = v == "signed_error";
                 }});
    r.push_back(plain<double>(
        range(info("learning.step_length_deg", "", "deg", T::Real,
                   "with learning.steps=error or signed_error: > 0 gives every full-size step this length, in the "
                   "direction the map proposes (its outputs are directions only); 0: the output's own length"),
              0, 180),
        kLearningKinds, [](auto& s) -> auto& { return s.map.stepLengthDeg; }));
    r.push_back(plain<double>(
        range(info("learning.step_error_scale_bl_s", "", "BL/s", T::Real,
                   "with learning.steps=error or signed_error: the error at which a step reaches full size while "
                   "the map learns (frozen: learning.frozen_error_scale_bl_s); smaller errors step proportionally "
                   "less"),
              0, 10, true),
        kLearningKinds, [](auto& s) -> auto& { return s.map.errorScaleBlS; }));
    r.push_back(plain<double>(
        range(info("learning.frozen_error_scale_bl_s", "", "BL/s", T::Real,
                   "with learning.steps=error or signed_error: a frozen map's steps reach full size at this "
                   "error instead of its learning.step_error_scale_bl_s (the learned control law's gain; 0: the "
                   "map's own, the paper's)"),
              0, 10),
        kLearningKinds, [](auto& s) -> auto& { return s.frozenErrorScaleBlS; }));
    r.push_back(plain<double>(
        range(info("learning.tolerance_bl_s", "", "BL/s", T::Real,
                   "with learning.steps=error: an error smaller than this is none; the map takes no step "
                   "(0: every error moves the phases)"),
              0, 1, false),
        kLearningKinds, [](auto& s) -> auto& { return s.map.toleranceBlS; }));
}

// How a trial searches and teaches, and when a lost one counts: search floor, rate, failed trials.
void addTrialParams(std::vector<ExperimentParam>& r) {
    using T = ParamType;
    r.push_back(plain<double>(
        range(info("learning.search_floor", "", "", T::Real,
                   "the amplitude a of Eq. 5.11 that each neuron's search amplitude (from 0.8) decays to; "
                   "0.8: no decay"),
              0, 0.8, false),
        kLearningKinds, [](auto& s) -> auto& { return s.map.aThreshold; }));
    r.push_back({range(info("learning.eta_floor", "", "", T::Real,
                            "the rate Eq. 5.12's eta(t) decays to from 1 (eta = f + (1 - f) exp(-0.6 t)): each "
                            "rewarded trial moves the output weights (and input weights that learn at eta) this "
                            "far towards what it tried, so a neuron remembers about its last 1/f rewarded trials; 0.2: "
                            "the paper's"),
                       0, 1, true),
                 kLearningKinds, [](const ExperimentSpec& s) { return json(s.map.etaFloor); },
                 [](ExperimentSpec& s, const json& v) {
                     s.map.etaFloor = v.get<double>();
                     s.map.etaAmp = 1.0 - s.map.etaFloor;  // eta(0) = 1, as Eq. 5.12's
                 }});
    r.push_back(plain<int>(
        range(info("learning.confirm_windows", "", "", T::Integer,
                   "with learning.steps=error: the step follows the smallest error of the last N "
                   "windows (1: the last one's)"),
              1, 10),
        kLearningKinds, [](auto& s) -> auto& { return s.map.confirmWindows; }));
    r.push_back(plain<int>(
        range(info("learning.stall_windows", "", "", T::Integer,
                   "after this many measuring windows in a row are lost to the avoidance reflex, the next "
                   "loss counts as a trial at 0 BL/s, so that the map steps on (a gait that falls at a "
                   "wall gives no clean window); 0: never, as the paper"),
              0, 1000),
        kLearningKinds, [](auto& s) -> auto& { return s.map.stallWindows; }));
    r.push_back(plain<bool>(
        info("learning.fall_fails_trial", "", "", T::Bool,
             "a fall (on its back for the righting delay) fails the trial: it counts at 0 BL/s against "
             "the last valid reward and its phase increment is undone; false: the window goes on, as the "
             "paper (the time on the robot's back counts in its speed)"),
        kLearningKinds, [](auto& s) -> auto& { return s.map.fallFailsTrial; }));
}

// The lattice and its outputs: size, local linear maps, blending, mean and slope outputs, inputs.
void addLatticeParams(std::vector<ExperimentParam>& r) {
    using T = ParamType;
    r.push_back(plain<int>(
        range(info("learning.lattice_rows", "", "", T::Integer,
                   "rows of the map's Kohonen lattice (the paper's is 3 x 3); with "
                   "--map-input error,phases the lattice tiles the torus, rows along phi3"),
              1, 20),
        kLearningKinds, [](auto& s) -> auto& { return s.map.rows; }));
    r.push_back(plain<int>(
        range(info("learning.lattice_cols", "", "", T::Integer,
                   "columns of the map's Kohonen lattice (with --map-input error,phases: "
                   "along phi2)"),
              1, 20),
        kLearningKinds, [](auto& s) -> auto& { return s.map.cols; }));
    r.push_back(plain<double>(
        range(info("learning.neighbourhood", "", "lattice units", T::Real,
                   "width sigma of the Kohonen neighbourhood exp(-d^2 / 2 sigma^2): how much the winner's "
                   "lattice neighbours learn with it (with a tiled map the distance wraps round the torus)"),
              0.05, 10),
        kLearningKinds, [](auto& s) -> auto& { return s.map.sigma; }));
    r.push_back(plain<bool>(
        info("learning.local_linear", "", "", T::Bool,
             "with --map-input error,phases: each neuron's output is a local linear map of where the "
             "robot is in its tile (w_out + A u, u the phases' offset from the tile's centre, both "
             "learned from the rewarded trials), so that a step's direction can turn inside a tile; "
             "false: one direction per tile"),
        kLearningKinds, [](auto& s) -> auto& { return s.map.localLinear; }));
    r.push_back(plain<double>(
        range(info("learning.blend_deg", "", "deg", T::Real,
                   "with --map-input error,phases, > 0: a step is the average of every neuron's output at "
                   "the robot's phases, weighted by a Gaussian of this width in their distance from each "
                   "neuron's own phases (soft competition: the steps change smoothly across tile "
                   "boundaries); 0: the winner's output alone"),
              0, 180),
        kLearningKinds, [](auto& s) -> auto& { return s.map.blendDeg; }));
    r.push_back(plain<bool>(
        info("learning.output_mean", "", "", T::Bool,
             "each neuron's output is the mean of every rewarded trial's direction (weighted by the "
             "neighbourhood), so that it keeps all it was taught; false: Eq. 5.12's rate, which at "
             "learning.eta_floor keeps about the last 1/eta_floor"),
        kLearningKinds, [](auto& s) -> auto& { return s.map.outputMean; }));
    r.push_back(plain<bool>(
        info("learning.output_slope", "", "", T::Bool,
             "with learning.steps=signed_error: each neuron's output points down the speed's slope, "
             "fitted by least squares to the speed change of every step it tried, rewarded or not; "
             "false: the rewarded trials' directions"),
        kLearningKinds, [](auto& s) -> auto& { return s.map.outputSlope; }));
    r.push_back({choices(info("learning.input_update", "", "", T::Choice,
                              "when the map's input weights move: with a rewarded trial only (rewarded, Eq. 5.12), "
                              "on every trial, as in Kohonen's map (always), or never (never: with --map-input "
                              "error,phases the lattice stays a fixed tiling of the torus)"),
                         {"rewarded", "always", "never"}),
                 kLearningKinds,
                 [](const ExperimentSpec& s) {
                     return json(s.map.inputFixed ? "never" : s.map.inputAlwaysLearns ? "always" : "rewarded");
                 },
                 [](ExperimentSpec& s, const json& v) {
                     s.map.inputAlwaysLearns = v == "always";
                     s.map.inputFixed = v == "never";
                 }});
    r.push_back(plain<double>(
        range(info("learning.input_rate", "", "", T::Real,
                   "constant rate at which the map's input weights move (0: Eq. 5.12's eta(t), as the "
                   "output weights)"),
              0, 1),
        kLearningKinds, [](auto& s) -> auto& { return s.map.inputRate; }));
}

}  // namespace

void addLearningParams(std::vector<ExperimentParam>& r) {
    addReferenceParams(r);
    addSessionParams(r);
    addStepParams(r);
    addTrialParams(r);
    addLatticeParams(r);
}

}  // namespace hexafly::params_detail
