#include "cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <thread>
#include <sstream>

#include "experiments/cpg_experiment.h"
#include "experiments/landscape_experiment.h"
#include "experiments/learning_experiments.h"
#include "experiments/walking_experiments.h"

namespace hexafly::cli {

namespace {

double parseNumber(const std::string& option, const std::string& text) {
    if (text.empty())
        throw UsageError("option " + option + " needs a number, got an empty value");
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v))
        throw UsageError("option " + option + ": '" + text + "' is not a finite number");
    return v;
}

double parsePositive(const std::string& option, const std::string& text, double max) {
    const double v = parseNumber(option, text);
    if (v <= 0.0)
        throw UsageError("option " + option + " must be > 0, got " + text);
    if (v > max) {
        std::ostringstream s;
        s << "option " << option << " must be at most " << max << ", got " << text;
        throw UsageError(s.str());
    }
    return v;
}

// "P2LO:P2HI,P3LO:P3HI" (degrees) or "off".
PhaseBox parsePhaseBox(const std::string& option, const std::string& text) {
    PhaseBox box;
    if (text == "off")
        return box;
    const auto comma = text.find(',');
    auto range = [&](const std::string& part, const char* name) {
        const auto colon = part.find(':');
        if (colon == std::string::npos)
            throw UsageError("option " + option + ": " + name + " range '" + part + "' is not LO:HI");
        return PhaseRange{parseNumber(option, part.substr(0, colon)), parseNumber(option, part.substr(colon + 1))};
    };
    if (comma == std::string::npos)
        throw UsageError("option " + option + " needs PHI2LO:PHI2HI,PHI3LO:PHI3HI or off, got '" + text + "'");
    box.enabled = true;
    box.phi2 = range(text.substr(0, comma), "phi2");
    box.phi3 = range(text.substr(comma + 1), "phi3");
    try {
        validatePhaseBox(box);
    } catch (const std::invalid_argument& e) {
        throw UsageError("option " + option + ": " + e.what());
    }
    return box;
}

std::uint64_t parseUnsigned(const std::string& option, const std::string& text) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        throw UsageError("option " + option + " needs a non-negative integer, got '" + text + "'");
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
    if (errno == ERANGE)
        throw UsageError("option " + option + ": '" + text + "' is too large");
    return v;
}

// Options each experiment accepts (the shared ones are added below).
const std::map<std::string, std::set<std::string>>& experimentOptions() {
    static const std::map<std::string, std::set<std::string>> m = [] {
        const std::set<std::string> common{"--seed", "--out", "--quiet", "--sample", "--k", "--period"};
        std::map<std::string, std::set<std::string>> r{
            {"cpg", {"--gait", "--phases", "--duration", "--dt", "--phase-sign", "--output"}},
            {"gaits", {"--cycles", "--dt", "--robot", "--arena"}},
            {"walk", {"--gait", "--phases", "--duration", "--dt", "--robot", "--arena"}},
            {"learn", {"--gait", "--target", "--duration", "--dt", "--robot", "--arena", "--map", "--no-avoidance",
                       "--gate", "--explore", "--phase-box"}},
            {"landscape", {"--step", "--threads", "--dt", "--robot"}},
            {"generalize", {"--gait", "--target", "--duration", "--dt", "--robot", "--arena", "--map", "--no-avoidance",
                            "--phase-box"}},
            {"scenario", {}},
            {"paper", {"--threads"}},
            {"track", {"--gait", "--profile", "--duration", "--dt", "--robot", "--arena", "--map", "--no-avoidance",
                       "--phase-box"}},
        };
        for (auto& [name, opts] : r)
            opts.insert(common.begin(), common.end());
        return r;
    }();
    return m;
}

}  // namespace

const std::vector<std::string>& experimentNames() {
    static const std::vector<std::string> names{"cpg", "gaits", "walk", "learn", "track", "generalize", "landscape", "paper"};
    return names;
}

PhasePair parsePhases(const std::string& text) {
    const auto comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
        throw UsageError("option --phases needs two angles PHI2,PHI3 in degrees (e.g. 270,180), got '" + text + "'");
    const double p2 = parseNumber("--phases", text.substr(0, comma));
    const double p3 = parseNumber("--phases", text.substr(comma + 1));
    for (double p : {p2, p3})
        if (p < 0.0 || p >= 360.0)
            throw UsageError("option --phases: each angle must be in [0, 360) degrees, got '" + text + "'");
    return {p2, p3};
}

std::string helpText() {
    return R"(hexafly - a workbench for CNN-CPG hexapod locomotion

Usage:
  hexafly                          open the workbench (without a display: says so and
                                   runs the headless reproduction, --headless paper)
  hexafly --headless EXPERIMENT [options]
  hexafly --help | --version

Experiments:
  cpg        the CNN central pattern generator alone (no robot): every command cell's
             state, every leg's coxa/femur/tibia command, and each leg's measured lag
             behind L1. Writes DIR/summary.json and DIR/cpg.csv.
  gaits      the ODE robot walks G1, G2 and G3 from rest, each for N stepping cycles after
             one settling cycle: speed (BL/s), duty factors, stance agreement, upright.
             Writes DIR/summary.json and DIR/gaits.csv.
  walk       one long walk with a gait or phase pair: speed, distance, upright, timing.
             Writes DIR/summary.json and DIR/walk.csv.

  learn      the Motor Map learns the phase increments that make the robot walk at a
             reference speed (Figs. 5.4-5.7), in the 60 mm walled arena with the avoidance
             reflex. Writes summary.json, learn.csv (per iteration), learn_trajectory.csv
             and learn_map.json (the learned map, reusable with --map).
  landscape  the speed over a grid of (phi2, phi3) (Fig. 5.10), each point measured like a
             learning iteration (settle one cycle, measure two), in parallel threads.
             Writes summary.json, landscape.csv and landscape.png.
  generalize the learned map (frozen) started from another gait, G2 by default, with
             learn's target (Fig. 5.9); without --map it first learns one.
  paper      all of the above in one report folder (gaits/, learn/, track/, generalize/,
             landscape/) with index.html comparing each result with the paper's numbers.
             This is what scripts/run.sh runs when there is no display (~2 min).
  FILE.json  a scenario file (robot, arena and obstacles, controller, reference profile,
             learning schedule, duration, seed; resources/scenarios/ has the built-in ones,
             docs/FORMATS.md the format): hexafly --headless FILE.json [--out DIR]
  track      a frozen map follows a reference-speed profile (Fig. 5.8); without --map it
             first learns one (learn's defaults) and tracks with that.

Options (the experiments that take them in brackets):
  --gait G1|G2|G3      gait preset of Table 5.1 (default G1): G1 = 270,180,
                       G2 = 240,120, G3 (tripod) = 180,0  [cpg, walk, learn, track]
  --phases PHI2,PHI3   lags of L2 and L3 behind L1 in degrees, each in [0, 360);
                       R2 and R3 follow in antiphase. Overrides --gait. [cpg, walk]
  --duration S         simulated seconds, > 0 (default: cpg 30, walk 60, learn 1500,
                       track 450)                         [cpg, walk, learn, track]
  --cycles N           stepping cycles measured per gait, >= 1 (default 8) [gaits]
  --seed N             seed of the random initial states, integer >= 0 (default 1)
  --out DIR            output folder, created if missing
                       (default results/EXPERIMENT-YYYYmmdd-HHMMSS)
  --k K                coupling gain of the command network, > 0
                       (default 1.3 x k_min; a k below k_min runs with a warning)
  --period S           stepping period in seconds, > 0 (default 1.5)
  --dt S               time step in seconds: the controller tick for cpg, in (0, 0.05]
                       (default 0.001); the physics step for the robot experiments,
                       in (0, 0.02] (default 0.01)
  --sample S           interval between CSV rows in seconds, >= dt
                       (default: cpg 0.01, gaits 0.02, walk 0.05)
  --robot FILE         robot description (URDF; default resources/robots/drosophila.urdf)
                                                         [gaits, walk, learn, track]
  --arena SIZE         walled square arena of SIZE mm (default: open floor for gaits
                       and walk, 60 mm for learn and track)  [gaits, walk, learn, track]
  --target V           reference speed in BL/s, in (0, 5] (default 0.57) [learn, generalize]
  --profile V1,V2,...  reference speeds in BL/s, equal-length segments over the
                       duration (default 0.71,0.57,0.71)               [track]
  --map FILE           a saved Motor Map (JSON) to start from (learn) or to track
                       with (track)                                   [learn, track]
  --step DEG           grid spacing in degrees, dividing 360 (default 15) [landscape]
  --threads N          worker threads, 1-64 (default: the machine's cores) [landscape, paper]
  --explore SIGMA      standard deviation of the exploration noise lambda, deg (default 20,
                       clipped to +-40)                               [learn]
  --gate strict|paper  when the map learns from a trial: strict (default) only from
                       true improvements, DRF > max(b, 0); paper: Eq. 5.12 as printed,
                       DRF > b (b turns negative, so worse trials are learned) [learn]
  --phase-box P2LO:P2HI,P3LO:P3HI | off
                       confine the phases the map imposes to a box (degrees; HI may
                       pass 360 to wrap), or leave them free (default: see README,
                       "Speed learning")                  [learn, track, generalize]
  --no-avoidance       switch the wall-avoidance reflex off            [learn, track]
  --phase-sign lag|lead  read phases as lags behind L1 (default) or, as Eq. 5.6
                       literally does, as leads                       [cpg]
  --output tanh|pwl    cell output function (default tanh; pwl = original CNN) [cpg]
  --quiet              no progress lines on stderr

Exit status: 0 success, 1 run failed, 2 bad command line or input file,
3 the simulation blew up (its results up to that step are written).
)";
}

Invocation parse(const std::vector<std::string>& args) {
    Invocation inv;
    if (args.empty())
        return inv;
    std::size_t i = 0;
    auto value = [&](const std::string& opt) -> std::string {
        if (i + 1 >= args.size())
            throw UsageError("option " + opt + " needs a value");
        return args[++i];
    };
    for (; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            inv.mode = Mode::Help;
            return inv;
        }
        if (a == "--version") {
            inv.mode = Mode::Version;
            return inv;
        }
        if (a.rfind("--", 0) == 0 && a != "--headless")
            inv.given.insert(a);
        if (a == "--headless") {
            inv.mode = Mode::Headless;
            inv.experiment = value(a);
            if (inv.experiment.size() > 5 && inv.experiment.substr(inv.experiment.size() - 5) == ".json") {
                inv.scenarioFile = inv.experiment;
                inv.experiment = "scenario";
            }
            if (!experimentOptions().count(inv.experiment) || (inv.experiment == "scenario" && !inv.scenarioFile))
                throw UsageError("unknown experiment '" + inv.experiment +
                                 "' (known: cpg, gaits, walk, learn, track, generalize, landscape, paper, or a scenario FILE.json)");
        } else if (a == "--gait") {
            const std::string g = value(a);
            inv.gait = parseGait(g);
            if (!inv.gait)
                throw UsageError("unknown gait '" + g + "' (known: G1, G2, G3)");
        } else if (a == "--phases") {
            inv.phases = parsePhases(value(a));
        } else if (a == "--duration") {
            inv.durationS = parsePositive(a, value(a), 1e6);
        } else if (a == "--cycles") {
            const auto n = parseUnsigned(a, value(a));
            if (n < 1 || n > 100000)
                throw UsageError("option --cycles must be in [1, 100000], got " + std::to_string(n));
            inv.cycles = int(n);
        } else if (a == "--seed") {
            inv.seed = parseUnsigned(a, value(a));
        } else if (a == "--out") {
            inv.outDir = value(a);
            if (inv.outDir->empty())
                throw UsageError("option --out needs a folder name");
        } else if (a == "--k") {
            inv.k = parsePositive(a, value(a), 1e4);
        } else if (a == "--period") {
            inv.periodS = parsePositive(a, value(a), 1e3);
        } else if (a == "--dt") {
            inv.dtS = parsePositive(a, value(a), 0.05);
        } else if (a == "--sample") {
            inv.sampleS = parsePositive(a, value(a), 1e3);
        } else if (a == "--robot") {
            inv.robotFile = value(a);
        } else if (a == "--arena") {
            inv.arenaSize = parsePositive(a, value(a), 1e4);
        } else if (a == "--phase-sign") {
            const std::string s = value(a);
            if (s == "lag")
                inv.phaseSign = -1;
            else if (s == "lead")
                inv.phaseSign = +1;
            else
                throw UsageError("option --phase-sign must be 'lag' or 'lead', got '" + s + "'");
        } else if (a == "--output") {
            const std::string s = value(a);
            if (s == "tanh")
                inv.output = CellOutput::Tanh;
            else if (s == "pwl")
                inv.output = CellOutput::PiecewiseLinear;
            else
                throw UsageError("option --output must be 'tanh' or 'pwl', got '" + s + "'");
        } else if (a == "--target") {
            inv.targetBlS = parsePositive(a, value(a), 5.0);
        } else if (a == "--profile") {
            const std::string text = value(a);
            std::vector<double> v;
            std::size_t start = 0;
            while (true) {
                const auto comma = text.find(',', start);
                v.push_back(parsePositive(a, text.substr(start, comma - start), 5.0));
                if (comma == std::string::npos)
                    break;
                start = comma + 1;
            }
            if (v.size() > 100)
                throw UsageError("option --profile takes at most 100 speeds");
            inv.profileBlS = v;
        } else if (a == "--step") {
            inv.stepDeg = parsePositive(a, value(a), 180.0);
            if (std::fabs(std::remainder(360.0, *inv.stepDeg)) > 1e-9)
                throw UsageError("option --step must divide 360 degrees (e.g. 15, 30), got " + args[i]);
        } else if (a == "--threads") {
            const auto n = parseUnsigned(a, value(a));
            if (n < 1 || n > 64)
                throw UsageError("option --threads must be in [1, 64], got " + std::to_string(n));
            inv.threads = int(n);
        } else if (a == "--map") {
            inv.mapFile = value(a);
        } else if (a == "--explore") {
            inv.exploreSigmaDeg = parsePositive(a, value(a), 180.0);
        } else if (a == "--gate") {
            const std::string g = value(a);
            if (g != "strict" && g != "paper")
                throw UsageError("option --gate must be strict or paper, got '" + g + "'");
            inv.strictImprovement = g == "strict";
        } else if (a == "--phase-box") {
            inv.phaseBox = parsePhaseBox(a, value(a));
        } else if (a == "--no-avoidance") {
            inv.noAvoidance = true;
        } else if (a == "--quiet") {
            inv.quiet = true;
        } else {
            throw UsageError("unknown option '" + a + "'");
        }
    }
    if (inv.mode != Mode::Headless)
        throw UsageError("experiment options need --headless EXPERIMENT");
    const auto& allowed = experimentOptions().at(inv.experiment);
    for (const std::string& opt : inv.given)
        if (!allowed.count(opt))
            throw UsageError("option " + opt + " does not apply to experiment '" + inv.experiment + "'");
    if (inv.dtS && inv.experiment != "cpg" && *inv.dtS > 0.02)
        throw UsageError("option --dt must be at most 0.02 s for the physics experiments, got " +
                         std::to_string(*inv.dtS));
    if (inv.sampleS && inv.dtS && *inv.sampleS < *inv.dtS)
        throw UsageError("option --sample must be >= --dt");
    return inv;
}

namespace {
void applyController(const Invocation& inv, ControllerConfig& c) {
    if (inv.phases)
        c.phases = *inv.phases;
    else if (inv.gait)
        c.phases = gaitPhases(*inv.gait);
    if (inv.k)
        c.k = *inv.k;
    if (inv.periodS)
        c.stepPeriodS = *inv.periodS;
    c.phaseSign = inv.phaseSign;
    c.cell.output = inv.output;
}

std::optional<Gait> reportedGait(const Invocation& inv) {
    if (inv.phases)
        return std::nullopt;
    return inv.gait ? inv.gait : std::optional<Gait>(Gait::G1);
}

void applySimulation(const Invocation& inv, SimulationConfig& s) {
    applyController(inv, s.controller);
    if (inv.dtS)
        s.world.dt = *inv.dtS;
    if (inv.robotFile)
        s.robotFile = *inv.robotFile;
    if (inv.arenaSize) {
        s.arena.walls = true;
        s.arena.size = *inv.arenaSize;
    }
}
void requireSampleAtLeastStep(double sample, double dt) {
    if (sample < dt)
        throw UsageError("option --sample must be >= the physics step (" + std::to_string(dt) + " s)");
}
}  // namespace

CpgExperimentConfig cpgConfig(const Invocation& inv) {
    CpgExperimentConfig c;
    applyController(inv, c.controller);
    c.gait = reportedGait(inv);
    if (inv.durationS)
        c.durationS = *inv.durationS;
    if (inv.dtS)
        c.dtS = *inv.dtS;
    if (inv.sampleS)
        c.sampleDtS = *inv.sampleS;
    c.seed = inv.seed;
    if (c.sampleDtS < c.dtS)
        throw UsageError("option --sample must be >= --dt");
    return c;
}

GaitsExperimentConfig gaitsConfig(const Invocation& inv) {
    GaitsExperimentConfig c;
    applySimulation(inv, c.sim);
    if (inv.cycles)
        c.cycles = *inv.cycles;
    if (inv.sampleS)
        c.sampleDtS = *inv.sampleS;
    c.seed = inv.seed;
    requireSampleAtLeastStep(c.sampleDtS, c.sim.world.dt);
    return c;
}

WalkExperimentConfig walkConfig(const Invocation& inv) {
    WalkExperimentConfig c;
    applySimulation(inv, c.sim);
    c.gait = reportedGait(inv);
    if (inv.durationS)
        c.durationS = *inv.durationS;
    if (inv.sampleS)
        c.sampleDtS = *inv.sampleS;
    c.seed = inv.seed;
    requireSampleAtLeastStep(c.sampleDtS, c.sim.world.dt);
    return c;
}

}  // namespace hexafly::cli

namespace hexafly::cli {

LandscapeConfig landscapeConfig(const Invocation& inv) {
    LandscapeConfig c;
    applySimulation(inv, c.sim);
    c.seed = inv.seed;
    c.stepDeg = inv.stepDeg.value_or(15.0);
    c.threads = inv.threads.value_or(int(std::max(1u, std::thread::hardware_concurrency())));
    return c;
}

LearnExperimentConfig learnConfig(const Invocation& inv) {
    LearnExperimentConfig c;
    c.experiment = inv.experiment == "track" || inv.experiment == "generalize" ? inv.experiment : "learn";
    applySimulation(inv, c.sim);
    c.gait = reportedGait(inv);
    c.seed = inv.seed;
    if (inv.sampleS)
        c.sampleDtS = *inv.sampleS;
    if (inv.mapFile)
        c.mapFile = *inv.mapFile;
    c.avoidance.enabled = !inv.noAvoidance;
    c.map.strictImprovement = inv.strictImprovement;
    if (inv.phaseBox)
        c.phaseBox = *inv.phaseBox;
    if (inv.exploreSigmaDeg)
        c.map.lambdaSigmaDeg = *inv.exploreSigmaDeg;
    if (c.experiment == "learn") {
        c.durationS = inv.durationS.value_or(1500.0);
        c.profile = ReferenceProfile::constant(inv.targetBlS.value_or(0.57));
    } else if (c.experiment == "generalize") {
        c.durationS = inv.durationS.value_or(450.0);
        c.frozen = true;
        c.profile = ReferenceProfile::constant(inv.targetBlS.value_or(0.57));
        if (!inv.gait && !inv.phases) {
            c.gait = Gait::G2;
            c.sim.controller.phases = gaitPhases(Gait::G2);
        }
    } else {
        c.durationS = inv.durationS.value_or(450.0);
        c.frozen = true;
        const std::vector<double> v = inv.profileBlS.value_or(std::vector<double>{0.71, 0.57, 0.71});
        c.profile.startsS.clear();
        c.profile.speedsBlS = v;
        for (std::size_t k = 0; k < v.size(); ++k)
            c.profile.startsS.push_back(c.durationS * double(k) / double(v.size()));
    }
    requireSampleAtLeastStep(c.sampleDtS, c.sim.world.dt);
    return c;
}

}  // namespace hexafly::cli
