// --help, generated: the experiments, then every registered parameter with its range,
// defaults and the experiments that take it, then the run options.
#include <algorithm>
#include <sstream>

#include "app/cli.h"
#include "lab/registry/models.h"
#include "lab/registry/registry.h"

namespace hexafly::cli {

namespace {

const char* kHead = R"(hexafly - a workbench for CNN-CPG hexapod locomotion

Usage:
  hexafly                          open the workbench (without a display: says so and
                                   runs the headless report, --headless paper)
  hexafly FILE [OTHER...] [--at T] open FILE in the workbench: a recording (.hxrec) or a
                                   result folder holding one, replayed from time T (default
                                   the end) and compared with the OTHER runs or study
                                   folders (a study folder alone: its first run and its
                                   bands); or a scenario (.json)
  hexafly --headless EXPERIMENT [options]
  hexafly --headless FILE.json [options]      a scenario file; options override it
  hexafly --headless study EXPERIMENT|FILE.json --seeds A-B [--vary NAME=V1,V2,...]...
  hexafly --headless study EXPERIMENT|FILE.json --seeds A-B --ladder NAME=V NAME=V ...
  hexafly --headless paper [--seeds A-B] [--model A,B,...] [--ladder] [--set NAME=V]...
  hexafly --headless merge DIR... --out DIR
  hexafly --headless bench EXPERIMENT|FILE.json [options]   run it, then where the time went
                                   per simulated second (sensors, controller, collision,
                                   world step, Motor Map and reflex, log and recording,
                                   checkpoints)
  hexafly --headless --resume DIR [--threads N]   finish a run, study or report that was stopped
  hexafly --headless models        the named models (--model NAME) and their values
  hexafly --help | --version

Experiments:
  cpg        the CNN central pattern generator alone (no robot): every command cell's
             state, every leg's joint commands, each leg's measured lag behind L1.
             Writes summary.json and cpg.csv.
  gaits      the ODE robot walks G1, G2 and G3 from rest, each for N stepping cycles after
             one settling cycle: speed (BL/s), duty factors, stance agreement, upright.
             Writes summary.json and gaits.csv.
  walk       one long walk with a gait or phase pair. Writes summary.json and walk.csv.
  learn      the Motor Map learns the phase increments that make the robot walk at a
             reference speed (Figs. 5.4-5.7), in the 60 mm walled arena with the avoidance
             reflex. Writes summary.json, learn.csv (per iteration), learn_trajectory.csv,
             learn_map.json (reusable with --map), learn.hxrec (the recording: hexafly
             learn.hxrec replays it) and figures.
  track      a frozen map follows a reference-speed profile (Fig. 5.8); without --map it
             first learns one as learn does (1500 s at 0.57 BL/s from G1, the paper's
             protocol; learning.prelearn_rounds > 1 learns again until a check passes) and
             tracks with that (--set learning.mode=on: the map goes on learning in the test,
             not the paper's).
  generalize the frozen map started from another gait, G2 by default (Fig. 5.9); without
             --map it first learns one, as track does.
             learn, track and generalize with --set learning.controller=gait_line: the
             baseline that needs no learning (an integral law along the line through the
             gaits G3, G2, G1) sets the phases instead of a map; no map is learned.
  landscape  the speed over a grid of (phi2, phi3) (Fig. 5.10), each point measured like a
             learning iteration (settle one cycle, measure two), in parallel threads.
             Writes summary.json, landscape.csv and landscape.png.
  paper      the paper's experiments (learn 0.57 BL/s from G1, G2 and the fastest point;
             track 0.71/0.57/0.71; generalize from G2 and G3; Fig. 5.10) each as a study
             over seeds 1-5 (--seeds) under every model (--model A,B,...: paper, hexafly,
             gait_line), side by side with the paper's figures: in-band counts with 95%
             intervals, McNemar's test against the paper's model on the same seeds; the
             ladder from paper to hexafly (listed; --ladder measures it), what runs where
             the paper is silent, gait speeds, Fig. 5.2 and the landscape's shape. One
             learning per model and seed serves track, generalize and Fig. 5.10. Writes
             index.html, experiments.csv and a study_* folder per experiment. --set values
             go to every part they apply to. What scripts/run.sh runs without a display.
  study      runs an experiment for every seed x combination of varied values; writes
             study.csv (a row per run), summary.json (mean, sd, se, median, quartiles and
             95% CI per condition), figures, and every run's folder under runs/.
  merge      joins the folders of a study's (or landscape's) --shard runs into what one
             process writes.
  --resume DIR  a run or study that was killed or stopped goes on in its folder, to the
             results of one never interrupted (bit for bit). learn, track and generalize
             go on from their last checkpoint (every --checkpoint s of simulated time),
             landscape from the points it had measured; a study keeps its finished runs
             (each leaves a row.json) and resumes the others the same way.

Parameters (--NAME VALUE, or --set NAME=VALUE for any of them; experiments in brackets):
)";

const char* kTail = R"(
Run options:
  --target V           short for --profile V: one reference speed in BL/s  [learn, track, generalize]
  --out DIR            output folder, created if missing
                       (default results/EXPERIMENT-YYYYmmdd-HHMMSS). A folder that holds a
                       run's, study's, landscape's or report's results is refused (exit 2,
                       naming them); one process writes a folder at a time
  --overwrite          with --out: remove the results the folder holds first (hexafly's own
                       files only: a folder that holds anything else is refused even then)
  --threads N          worker threads, 1-64 (default: the machine's cores); results do not
                       depend on it                            [landscape, study, paper]
  --seeds A-B[,C...]   study and the paper report: the seeds, e.g. 1-10 or 1,4,7
  --vary NAME=V1,V2    study: values of a parameter (dotted or short name, or target);
                       list-valued parameters separate their values with ';'. Repeat
                       --vary for a factorial design (every combination).
  --ladder NAME=V ...  study: a ladder of changes, each rung adding one to the rung below
                       (rung 0: the base), on the same seeds; writes ladder.csv beside
                       study.csv: each rung's in-band count (95% Clopper-Pearson interval)
                       and, paired by seed against the rung below, the runs it brought into
                       the band and lost, with McNemar's exact p (learn, track, generalize).
                       --ladder paper-to-hexafly: from --model paper to hexafly's defaults,
                       one departure at a time (hexafly --headless models lists them)
  --maps-from DIR      track, generalize study: each run acts with the map that the finished
                       study DIR's run of the same seed (and the same values of the factors
                       both vary; a ladder's rung: DIR's rung of the same values, less the
                       changes no learning uses) learned, instead of learning its own first
  --ladder             paper report: also measure the ladder from paper to hexafly
  --model A,B,...      paper report: the models compared (default every model)
  --shard I/N          run only the I-th of N disjoint slices of a study's runs or of a
                       landscape's points; join the folders with merge
  --quiet              no progress lines on stderr

Exit status: 0 success, 1 run failed, 2 bad command line or input file,
3 the simulation blew up (its results up to that step are written).
)";

std::string shownDefault(const nlohmann::json& v) {
    std::string s = formatParamValue(v);
    const auto res = s.find("/resources/");
    if (res != std::string::npos)
        s = s.substr(res + 1);
    return s;
}

// "default 1.5", or the most common default with the exceptions: "default 0.01 (cpg 0.001)".
std::string defaults(const ExperimentParam& p) {
    std::vector<std::pair<std::string, std::string>> per;
    for (ExperimentKind k : allExperimentKinds())
        if (paramAppliesTo(p, k))
            per.emplace_back(experimentName(k), shownDefault(p.get(ExperimentSpec::forKind(k))));
    std::string common;
    std::size_t best = 0;
    for (const auto& d : per) {
        const auto n =
            std::size_t(std::count_if(per.begin(), per.end(), [&](const auto& e) { return e.second == d.second; }));
        if (n > best) {
            best = n;
            common = d.second;
        }
    }
    // null's meaning is given with the range, just before
    std::string s = "default " + common, others;
    for (const auto& [kind, v] : per)
        if (v != common)
            others += (others.empty() ? "" : ", ") + kind + " " + v;
    return others.empty() ? s : s + " (" + others + ")";
}

std::string metavar(const ParamInfo& p) {
    switch (p.type) {
    case ParamType::Integer: return "N";
    case ParamType::Choice: return p.rangeText();
    case ParamType::Text: return "FILE";
    case ParamType::Reals: return p.count == 2 ? "A,B" : "V1,V2,...";
    default: return "V";
    }
}

std::string kinds(const ExperimentParam& p) {
    if (p.appliesTo == kAllKinds)
        return "";
    std::string s;
    for (ExperimentKind k : allExperimentKinds())
        if (paramAppliesTo(p, k))
            s += (s.empty() ? "" : ", ") + std::string(experimentName(k));
    return "  [" + s + "]";
}

std::string optionText(const ExperimentParam& p) {
    std::string s = "  ";
    if (!p.info.cli.empty())
        s += "--" + p.info.cli + " " + metavar(p.info) + ", ";
    if (!p.info.cliOff.empty())
        s += "--" + p.info.cliOff + ", ";
    return s + p.info.name;
}

}  // namespace

std::string modelsText() {
    std::ostringstream h;
    for (const Model& m : models()) {
        h << m.name << ": " << m.description << (m.values.empty() ? " (no values of its own)" : "") << "\n";
        for (const ModelValue& v : m.values)
            h << "  " << v.param << " = " << formatParamValue(v.value) << "\n      " << v.source << "\n";
        if (!m.silent.empty())
            h << "  where the paper is silent:\n";
        for (const ModelChoice& c : m.silent)
            h << "    " << c.topic << ": " << c.choice << "\n";
    }
    h << "\nstudy --ladder " << kPaperToHexaflyLadder << " (with --model paper): from paper to hexafly, one departure "
      << "a rung:\n";
    int rung = 0;
    for (const ModelValue& v : paperToHexaflyLadder())
        h << "  " << ++rung << ". " << v.param << " = " << formatParamValue(v.value) << "\n      " << v.source
          << (v.kinds == kAllKinds ? "" : " (track and generalize only)") << "\n      " << v.role << ": " << v.answers
          << "\n";
    return h.str();
}

std::string helpText() {
    std::ostringstream h;
    h << kHead;
    for (const ExperimentParam& p : experimentParams()) {
        h << optionText(p) << "\n      " << p.info.description << ".\n      " << p.info.rangeText();
        if (p.info.nullable)
            h << " or null (" << p.info.nullMeaning << ")";
        h << "; " << defaults(p) << kinds(p) << "\n";
    }
    h << "\nModels (--model NAME; hexafly --headless models says where each value comes from):\n";
    for (const Model& m : models()) {
        h << "  " << m.name << "  " << m.description << "\n";
        for (const ModelValue& v : m.values)
            h << "      " << v.param << " = " << formatParamValue(v.value) << "\n";
    }
    h << kTail;
    return h.str();
}

}  // namespace hexafly::cli
