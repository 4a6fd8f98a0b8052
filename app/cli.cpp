#include "app/cli.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "app/cli_parsers.h"
#include "core/io/utf8.h"
#include "lab/registry/models.h"
#include "lab/registry/registry.h"
#include "lab/registry/scenario.h"

namespace hexafly::cli {

using nlohmann::json;

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The state of one parse: where each parameter's value came from (for messages).
struct Parser {
    Invocation inv;
    std::map<std::string, json> given;        // parameters from options, by dotted name
    std::map<std::string, std::string> from;  // dotted name -> the option that set it
    std::vector<std::string> runOptions;      // non-parameter options seen (for applicability)

    std::string originOf(const std::string& param) const {
        const auto it = from.find(param);
        return it == from.end() ? "parameter " + param : "option " + it->second;
    }

    void setParam(const ExperimentParam& p, const std::string& option, const std::string& text) {
        try {
            given[p.info.name] = parseParamText(p.info, text);
        } catch (const ParamError& e) {
            throw UsageError("option " + option + ": " + e.what());
        }
        from[p.info.name] = option;
    }

    // --target V: the single-speed short form of --profile.
    void setTarget(const std::string& text) {
        if (text.find(',') != std::string::npos)
            throw UsageError("option --target takes one speed (several: --profile V1,V2,...), got '" + text + "'");
        setParam(*findExperimentParam("reference.speeds_bl_s"), "--target", text);
    }

    // paper --model A,B,...: the report's models, each named once.
    void setReportModels(const std::string& text) {
        std::size_t start = 0;
        while (true) {
            const auto cut = text.find(',', start);
            const std::string m = text.substr(start, cut - start);
            if (!findModel(m))
                throw UsageError("option --model: unknown model '" + m + "' (known: " + modelNameList() + ")");
            if (std::find(inv.reportModels.begin(), inv.reportModels.end(), m) != inv.reportModels.end())
                throw UsageError("option --model: " + m + " is named twice");
            inv.reportModels.push_back(m);
            if (cut == std::string::npos)
                break;
            start = cut + 1;
        }
    }

    void setAssignment(const std::string& text) {
        const auto eq = text.find('=');
        if (eq == std::string::npos || eq == 0)
            throw UsageError("option --set needs NAME=VALUE, got '" + text + "'");
        const std::string name = text.substr(0, eq);
        const ExperimentParam* p = findExperimentParam(name);
        if (!p)
            throw UsageError("option --set: unknown parameter '" + name + "' (hexafly --help lists them)");
        setParam(*p, "--set " + p->info.name, text.substr(eq + 1));
    }

    void option(const std::vector<std::string>& args, std::size_t& i);
    void headless(const std::vector<std::string>& args, std::size_t& i);
    void finish();
    void finishPaper();
};

void Parser::headless(const std::vector<std::string>& args, std::size_t& i) {
    if (i + 1 >= args.size())
        throw UsageError("option --headless needs an experiment (" + experimentNameList() +
                         ", paper, study, merge, models), FILE.json or --resume DIR");
    inv.mode = Mode::Headless;
    std::string what = args[++i];
    if (what == "models") {
        inv.mode = Mode::Models;
        return;
    }
    if (what == "paper") {
        inv.command = Command::Paper;
        inv.label = what;
        return;
    }
    if (what == "merge") {
        inv.command = Command::Merge;
        inv.label = what;
        return;
    }
    if (what == "--resume") {
        if (i + 1 >= args.size())
            throw UsageError("option --resume needs a run or study folder");
        inv.command = Command::Resume;
        inv.label = "resume";
        inv.outDir = args[++i];
        if (!std::filesystem::is_directory(*inv.outDir))
            throw UsageError("option --resume: " + *inv.outDir + " is not a folder");
        return;
    }
    if (what == "study") {
        inv.command = Command::Study;
        if (i + 1 >= args.size())
            throw UsageError("study needs an experiment or FILE.json: hexafly --headless study EXPERIMENT --seeds A-B");
        what = args[++i];
    } else if (what == "bench") {
        inv.command = Command::Bench;
        if (i + 1 >= args.size())
            throw UsageError("bench needs an experiment (walk, learn, track, generalize) or FILE.json: "
                             "hexafly --headless bench learn --duration 60");
        what = args[++i];
    }
    if (endsWith(what, ".json")) {
        Scenario s;
        try {
            s = loadScenario(what);
        } catch (const ScenarioError& e) {
            throw UsageError(std::string("bad scenario file: ") + e.what());
        }
        inv.scenarioFile = what;
        inv.kind = s.kind;
        inv.values = s.values;
        inv.label = std::filesystem::path(what).stem().string();
    } else {
        const auto kind = parseExperimentKind(what);
        if (!kind)
            throw UsageError("unknown experiment '" + what + "' (known: " + experimentNameList() +
                             ", paper, study, merge, or a scenario FILE.json)");
        inv.kind = *kind;
        inv.label = what;
    }
    if (inv.command == Command::Study)
        inv.label = "study-" + inv.label;
    if (inv.command == Command::Bench) {
        if (inv.kind != ExperimentKind::Walk && !isLearningKind(inv.kind))
            throw UsageError("bench measures walk, learn, track or generalize, not " +
                             std::string(experimentName(inv.kind)));
        inv.label = "bench-" + inv.label;
    }
}

void Parser::option(const std::vector<std::string>& args, std::size_t& i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
        if (i + 1 >= args.size())
            throw UsageError("option " + a + " needs a value");
        return args[++i];
    };
    if (a == "--out") {
        inv.outDir = value();
        if (inv.outDir->empty())
            throw UsageError("option --out needs a folder name");
    } else if (a == "--quiet") {
        inv.quiet = true;
    } else if (a == "--overwrite") {
        inv.overwrite = true;
    } else if (a == "--threads") {
        inv.threads = int(parseCount(a, value(), 1, 64));
    } else if (a == "--seeds") {
        inv.seeds = parseSeeds(value());
    } else if (a == "--vary") {
        Vary v = parseVary(value());
        for (const Vary& other : inv.vary)
            if (other.param == v.param)
                throw UsageError("option --vary: " + v.name + " is varied twice");
        inv.vary.push_back(std::move(v));
    } else if (a == "--ladder" && inv.command == Command::Paper) {
        inv.reportLadder = true;
    } else if (a == "--model" && inv.command == Command::Paper) {
        setReportModels(value());
        return;
    } else if (a == "--ladder") {
        if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0)
            throw UsageError("option --ladder needs NAME=VALUE changes: --ladder NAME=V NAME=V ...");
        while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) {
            for (LadderChange& c : parseLadderChange(args[++i]))
                inv.ladder.push_back(std::move(c));
        }
        runOptions.push_back(a);
        return;
    } else if (a == "--maps-from") {
        inv.mapsFrom = value();
    } else if (a == "--shard") {
        inv.shard = parseShard(value());
    } else if (a == "--set") {
        setAssignment(value());
        return;
    } else if (a == "--target") {
        setTarget(value());
        return;
    } else {
        const std::string name = a.substr(2);
        for (const ExperimentParam& p : experimentParams()) {
            if (!p.info.cliOff.empty() && name == p.info.cliOff) {
                given[p.info.name] = false;
                from[p.info.name] = a;
                return;
            }
            if (!p.info.cli.empty() && name == p.info.cli) {
                setParam(p, a, value());
                return;
            }
        }
        throw UsageError("unknown option '" + a + "' (see hexafly --help)");
    }
    runOptions.push_back(a);
}

// The report's --set values: each must apply to one of its parts and fit there.
void Parser::finishPaper() {
    if (given.count("model"))
        throw UsageError(originOf("model") + ": the report's models are --model A,B,... (it runs every model by "
                                             "default)");
    inv.spec.seed = given.count("seed") ? given["seed"].get<std::uint64_t>() : inv.spec.seed;
    given.erase("seed");
    for (const auto& [name, v] : given) {
        const ExperimentParam* p = findExperimentParam(name);
        bool applies = false;
        for (ExperimentKind k : {ExperimentKind::Gaits, ExperimentKind::Learn, ExperimentKind::Track,
                                 ExperimentKind::Generalize, ExperimentKind::Landscape}) {
            if (!paramAppliesTo(*p, k))
                continue;
            applies = true;
            try {
                ExperimentSpec s = ExperimentSpec::forKind(k);
                applyParams(s, {{name, v}});
            } catch (const ParamError& e) {
                throw UsageError(originOf(name) + ": " + e.what());
            }
        }
        if (!applies)
            throw UsageError(originOf(name) + " does not apply to any part of the paper report");
    }
    inv.values = given;
}

void Parser::finish() {
    auto refuse = [&](const std::string& opt, const std::string& where) {
        throw UsageError("option " + opt + " does not apply to " + where);
    };
    const bool study = inv.command == Command::Study;
    if (inv.overwrite && !inv.outDir && inv.command != Command::Resume)
        throw UsageError("option --overwrite needs --out DIR (a default output folder is always a new one)");
    for (const std::string& o : runOptions) {
        if (((o == "--seeds" || o == "--ladder") && inv.command == Command::Paper))
            continue;
        if ((o == "--seeds" || o == "--vary" || o == "--ladder" || o == "--maps-from") && !study)
            refuse(o, "a single run (use: hexafly --headless study EXPERIMENT " + o + " ...)");
        if (o == "--shard" && !study && !(inv.command == Command::Experiment && inv.kind == ExperimentKind::Landscape))
            refuse(o, "this command (studies and landscape take it)");
        if (o == "--threads" && (inv.command == Command::Experiment || inv.command == Command::Bench) &&
            inv.kind != ExperimentKind::Landscape)
            refuse(o,
                   std::string("experiment '") + experimentName(inv.kind) + "' (landscape, study and paper take it)");
    }
    if (inv.command == Command::Resume) {
        if (!given.empty())
            throw UsageError(originOf(given.begin()->first) +
                             " does not apply to --resume (the run keeps its own settings)");
        for (const std::string& o : runOptions)
            if (o != "--threads" && o != "--quiet")
                refuse(o, "--resume (it takes --threads and --quiet)");
        return;
    }
    if (inv.command == Command::Merge) {
        if (!given.empty())
            throw UsageError(originOf(given.begin()->first) + " does not apply to merge");
        if (inv.mergeInputs.empty() || !inv.outDir)
            throw UsageError("merge needs shard folders and --out: hexafly --headless merge DIR... --out DIR");
        return;
    }
    if (inv.command == Command::Paper) {
        finishPaper();
        return;
    }
    if (study && inv.seeds.empty())
        throw UsageError("study needs --seeds A-B (e.g. --seeds 1-10)");
    if (inv.mapsFrom) {
        if (given.count("learning.map"))
            throw UsageError("option --maps-from: each run takes its map from " + *inv.mapsFrom + " (no " +
                             originOf("learning.map") + " with it)");
        if (inv.kind != ExperimentKind::Track && inv.kind != ExperimentKind::Generalize)
            throw UsageError("option --maps-from: the maps are tested by track or generalize studies");
        try {
            readStudyPlan(*inv.mapsFrom);
        } catch (const StudyResumeError& e) {  // (a folder that holds no study plan)
            throw UsageError(std::string("option --maps-from: ") + e.what());
        }
    }
    for (const Vary& v : inv.vary)
        if (v.param == "seed")
            throw UsageError("option --vary: vary the seed with --seeds");
    // (a frozen map's changes in the built-in ladder do not change a learn run)
    inv.ladder.erase(std::remove_if(inv.ladder.begin(), inv.ladder.end(),
                                    [&](const LadderChange& c) { return !(c.kinds & kindBit(inv.kind)); }),
                     inv.ladder.end());
    if (!inv.ladder.empty() && !inv.vary.empty())
        throw UsageError("option --ladder: a ladder is the study's only factor (no --vary with it)");
    for (const LadderChange& c : inv.ladder)
        if (c.param == "seed")
            throw UsageError("option --ladder: vary the seed with --seeds");
    inv.values = overlayParams(inv.values, given);
    inv.spec = ExperimentSpec::forKind(inv.kind);
    try {
        applyParams(inv.spec, inv.values);
        for (const Vary& v : inv.vary)  // every varied value must fit this experiment
            for (const json& value : v.values) {
                ExperimentSpec s = ExperimentSpec::forKind(inv.kind);
                applyParams(s, overlayParams(inv.values, {{v.param, value}}));
            }
        const StudyFactor ladder = ladderFactor(inv.ladder);  // and every rung of a ladder
        for (std::size_t l = 1; l < ladder.values.size(); ++l) {
            ExperimentSpec s = ExperimentSpec::forKind(inv.kind);
            applyParams(s, overlayParams(inv.values, ladder.valuesAt(l)));
        }
    } catch (const ParamError& e) {
        throw UsageError(originOf(e.field) + ": " + e.what());
    }
}

}  // namespace

Invocation parse(const std::vector<std::string>& args) {
    for (std::size_t i = 0; i < args.size(); ++i)
        if (!isValidUtf8(args[i]) || args[i].find('\0') != std::string::npos)
            throw UsageError("argument " + std::to_string(i + 1) + " is not valid UTF-8 text");
    Parser p;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            p.inv.mode = Mode::Help;
            return p.inv;
        }
        if (a == "--version") {
            p.inv.mode = Mode::Version;
            return p.inv;
        }
        if (a == "--headless") {
            if (p.inv.mode == Mode::Headless)
                throw UsageError("option --headless is given twice");
            p.headless(args, i);
        } else if (a == "--at" && p.inv.mode != Mode::Headless) {
            if (i + 1 >= args.size())
                throw UsageError("option --at needs a time in seconds");
            const std::string& v = args[++i];
            char* end = nullptr;
            const double t = std::strtod(v.c_str(), &end);
            if (v.empty() || *end != '\0' || !std::isfinite(t) || t < 0)
                throw UsageError("option --at: '" + v + "' is not a time >= 0 in seconds");
            p.inv.atS = t;
        } else if (p.inv.mode != Mode::Headless && a.rfind("--", 0) != 0) {
            if (p.inv.openPath)
                p.inv.comparePaths.push_back(a);  // (compared with the first: hexafly FILE OTHER...)
            else
                p.inv.openPath = a;
        } else if (a.rfind("--", 0) == 0) {
            p.option(args, i);
        } else if (p.inv.command == Command::Merge) {
            p.inv.mergeInputs.push_back(a);
        } else {
            throw UsageError("unexpected argument '" + a + "'");
        }
    }
    if (args.empty())
        return p.inv;
    if (p.inv.mode == Mode::Models) {
        if (args.size() != 2)
            throw UsageError("models takes no options: hexafly --headless models");
        return p.inv;
    }
    if (p.inv.mode == Mode::Headless && p.inv.openPath)
        throw UsageError("unexpected argument '" + *p.inv.openPath + "'");
    if (p.inv.mode == Mode::Headless && p.inv.atS)
        throw UsageError("option --at is the workbench's (hexafly FILE.hxrec --at T)");
    if (p.inv.mode != Mode::Headless && p.inv.atS && !p.inv.openPath)
        throw UsageError("option --at needs a recording to open: hexafly FILE.hxrec --at T");
    if (p.inv.mode != Mode::Headless && p.inv.openPath &&
        args.size() == (p.inv.atS ? 3u : 1u) + p.inv.comparePaths.size()) {
        if (!p.inv.comparePaths.empty() && p.inv.openPath->size() > 5 &&
            p.inv.openPath->compare(p.inv.openPath->size() - 5, 5, ".json") == 0)
            throw UsageError("runs are compared with a recording, not a scenario ('" + *p.inv.openPath + "')");
        return p.inv;
    }
    if (p.inv.mode != Mode::Headless && p.inv.openPath)
        throw UsageError("the workbench takes a file to open and --at T only (experiment options need --headless)");
    if (p.inv.mode != Mode::Headless)
        throw UsageError("experiment options need --headless EXPERIMENT");
    p.finish();
    return p.inv;
}

}  // namespace hexafly::cli
