#include "lab/runners/run_experiment.h"

#include <cmath>
#include <filesystem>

#include "lab/runners/run_checkpoint.h"

namespace hexafly {

namespace {

CpgExperimentConfig cpgConfigOf(const ExperimentSpec& s) {
    CpgExperimentConfig c;
    c.controller = s.sim.controller;
    c.durationS = s.durationS;
    c.dtS = s.sim.world.dt;
    c.sampleDtS = s.sampleDtS;
    c.seed = s.seed;
    return c;
}

void runCpg(const ExperimentSpec& spec, OutputDir& out, ProgressSink& p, ExperimentRun& run) {
    spec.validate();
    run.cpg = runCpgExperiment(cpgConfigOf(spec), out, beginStage(p, "cpg", spec.durationS));
    RunSummary& r = run.summary;
    r.simTimeS = run.cpg->simTimeS;
    r.wallTimeS = run.cpg->wallTimeS;
    r.results = run.cpg->results;
    r.metric("max_lag_error_deg", run.cpg->lagsMeasured ? run.cpg->maxLagErrorDeg : std::nan(""));
    writeSummary(spec, r, out);
}

}  // namespace

bool isResumableKind(ExperimentKind k) {
    return isLearningKind(k) || k == ExperimentKind::Landscape;
}

namespace {
void runLearning(const ExperimentSpec& spec, OutputDir& out, ProgressSink& p, const RunOptions& opt,
                 ExperimentRun& run) {
    ExperimentSpec s = spec;
    std::optional<PreLearning> pre;
    if (learnsMapFirst(s)) {
        pre = learnMapFirst(spec, out, p, opt.resume);
        run.preLearn = pre->last;
        run.preLearnSpec = pre->lastSpec;
        run.preLearnDir = pre->lastDir;
        if (!pre->checks.empty()) {
            run.preLearnRounds = pre->rounds;
            run.preLearnValidated = pre->checks.back();
        }
        if (pre->blewUp) {  // the test's summary says which round or check blew up
            run.summary = blownUpPreLearning(*pre, out.path());
            writeSummary(spec, run.summary, out);
            return;
        }
        s.mapFile = pre->mapFile;
    }
    std::function<void(RunSummary&)> note;  // the rounds' record, in the test's one summary
    if (pre)
        note = [&](RunSummary& r) { notePreLearning(*pre, r, out.path()); };
    run.learn = runLearnExperiment(s, out, beginStage(p, experimentName(spec.kind), s.durationS), opt.resume, note);
    run.summary = run.learn->run;
}
}  // namespace

ExperimentRun runExperiment(const ExperimentSpec& spec, OutputDir& out, ProgressSink& p, const RunOptions& opt) {
    ExperimentRun run;
    const std::string name = experimentName(spec.kind);
    const bool resumable = isResumableKind(spec.kind);
    if (resumable && !opt.resume) {
        out.file("run.json");  // registered: a run that fails on bad input leaves nothing
        writeRunPlan(spec, out.path());
    }
    switch (spec.kind) {
    case ExperimentKind::Cpg: runCpg(spec, out, p, run); break;
    case ExperimentKind::Gaits:
        run.gaits =
            runGaitsExperiment(spec, out, beginStage(p, name, 3 * (spec.cycles + 1) * spec.sim.controller.stepPeriodS));
        run.summary = run.gaits->run;
        break;
    case ExperimentKind::Walk:
        run.walk = runWalkExperiment(spec, out, beginStage(p, name, spec.durationS));
        run.summary = run.walk->run;
        break;
    case ExperimentKind::Landscape: {
        const double points = std::pow(360.0 / spec.landscapeStepDeg, 2) / opt.shard.count;
        run.landscape = runLandscapeExperiment(spec, out, beginStage(p, name, points, "points"), opt.threads, opt.shard,
                                               opt.resume);
        run.summary = run.landscape->run;
        break;
    }
    case ExperimentKind::Learn:
    case ExperimentKind::Track:
    case ExperimentKind::Generalize: runLearning(spec, out, p, opt, run); break;
    }
    p.end();
    if (resumable) {  // finished (or blown up with everything written): nothing left to resume
        std::error_code ec;
        std::filesystem::remove(out.path() / "run.json", ec);
    }
    return run;
}

}  // namespace hexafly
