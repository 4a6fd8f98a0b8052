#include "app/dispatch.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "lab/console_progress.h"
#include "lab/registry/scenario.h"
#include "lab/report/paper_report.h"
#include "lab/runners/run_checkpoint.h"
#include "lab/runners/run_experiment.h"
#include "lab/result_folder.h"
#include "lab/studies/merge_results.h"
#include "lab/studies/study.h"
#include "physics/robot_description.h"
#include "widgets/figures/learn_figures.h"
#include "widgets/figures/report_painter.h"
#include "widgets/figures/study_figures.h"

namespace hexafly {

namespace {

int defaultThreads() {
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

void printRecord(const ExperimentSpec& spec, const ExperimentRun& run) {
    const RunSummary& r = run.summary;
    std::printf("hexafly: %s %s", experimentName(spec.kind), r.blewUp ? "stopped early" : "done");
    if (run.gaits)
        for (int g = 0; g < 3; ++g)
            std::printf("\n  %s: %.3f BL/s, stance agreement %.3f, %s", gaitName(Gait(g)), run.gaits->gaits[g].speedBlS,
                        run.gaits->gaits[g].stanceAgreement, run.gaits->gaits[g].upright ? "upright" : "FELL");
    if (run.walk)
        std::printf(": %.3f BL/s, %.1f BL, %s", run.walk->speedBlS, run.walk->distanceBl,
                    run.walk->upright ? "upright throughout" : "FELL at some point");
    if (run.cpg && run.cpg->lagsMeasured)
        std::printf("\n  worst lag error vs imposed phases: %.3f deg", run.cpg->maxLagErrorDeg);
    if (run.learn) {
        const LearnResult& l = *run.learn;
        std::printf(": %d iterations, final speed %.3f BL/s, mean |error| over the last 20 %.3f BL/s, %d avoidance "
                    "events, %d falls",
                    l.iterations, l.finalSpeedBlS, l.meanAbsErrorLast20, l.avoidanceEvents, l.falls);
        if (l.segments.size() > 1)
            for (const auto& s : l.segments)
                std::printf("\n  segment %.2f BL/s: mean speed over its last third %.3f BL/s, time to band %s",
                            s.targetBlS, s.meanSpeedLastThirdBlS,
                            s.timeToBandS ? (std::to_string(*s.timeToBandS) + " s").c_str() : "never");
    }
    if (run.landscape)
        std::printf(": %d points in %.1f s", int(run.landscape->points.size()), r.wallTimeS);
    if (run.preLearnRounds)
        std::printf("\n  map learned first in %d round%s; its check (learning.validation_speeds_bl_s) %s",
                    *run.preLearnRounds, *run.preLearnRounds == 1 ? "" : "s",
                    run.preLearnValidated.value_or(false) ? "passed" : "missed");
    std::printf("\n");
    if (r.blewUp)
        std::cerr << "hexafly: " << r.message << "\n  results up to that step: " << r.summaryFile << "\n";
    std::cout << "  summary: " << r.summaryFile << "\n";
}

void drawFigures(const ExperimentSpec& spec, const ExperimentRun& run, const std::filesystem::path& dir, bool print) {
    std::vector<std::string> files;
    if (run.preLearn)
        writeLearnFigures(*run.preLearn, *run.preLearnSpec, run.preLearnDir.value_or(dir).string());
    if (run.learn)
        files = writeLearnFigures(*run.learn, spec, dir.string());
    if (run.landscape &&
        run.landscape->points.size() == std::size_t(run.landscape->n) * std::size_t(run.landscape->n)) {
        // (a shard holds part of the grid: merge draws the figure)
        const auto png = dir / "landscape.png";
        writeLandscapeFigure(*run.landscape, spec.landscapeStepDeg,
                             "Speed over the phase space (Fig. 5.10); grey: the robot fell", png.string());
        files.push_back(png.string());
    }
    if (print)
        for (const std::string& f : files)
            std::cout << "  figure:  " << f << "\n";
}

int runOne(const cli::Invocation& inv, OutputDir& out) {
    if (inv.scenarioFile)
        std::cout << "hexafly: scenario " << inv.label << " (" << experimentName(inv.kind) << ") from "
                  << *inv.scenarioFile << "\n";
    ConsoleProgress progress(!inv.quiet);
    RunOptions opt;
    opt.threads = inv.threads.value_or(defaultThreads());
    opt.shard = inv.shard;
    const ExperimentRun run = runExperiment(inv.spec, out, progress, opt);
    drawFigures(inv.spec, run, out.path(), true);
    printRecord(inv.spec, run);
    if (run.learn && !run.learn->mapFile.empty())  // (the gait line's baseline learns no map)
        std::cout << "  map:     " << run.learn->mapFile << "\n";
    return run.summary.blewUp ? 3 : 0;
}

StudyDefinition studyOf(const cli::Invocation& inv) {
    StudyDefinition d;
    d.kind = inv.kind;
    d.base = inv.values;
    d.seeds = inv.seeds;
    for (const cli::Vary& v : inv.vary)
        d.factors.push_back({v.name, v.param, v.values, v.texts});
    if (!inv.ladder.empty())
        d.factors.push_back(ladderFactor(inv.ladder));
    if (inv.mapsFrom)
        d.mapsFrom = std::filesystem::absolute(*inv.mapsFrom).lexically_normal().string();
    return d;
}

// --resume DIR of a single run: its plan (run.json) says what it was.
int resumeRun(const cli::Invocation& inv, OutputDir& out) {
    const ExperimentSpec spec = readRunPlan(out.path());
    std::cout << "hexafly: resuming " << experimentName(spec.kind) << " in " << out.path().string() << "\n";
    ConsoleProgress progress(!inv.quiet);
    RunOptions opt;
    opt.threads = inv.threads.value_or(defaultThreads());
    opt.resume = true;
    const ExperimentRun run = runExperiment(spec, out, progress, opt);
    drawFigures(spec, run, out.path(), true);
    printRecord(spec, run);
    return run.summary.blewUp ? 3 : 0;
}

// --resume DIR of a paper report: its plan (report.json) says what it runs; finished studies stay.
int resumeReport(const cli::Invocation& inv, OutputDir& out) {
    PaperReportOptions opt = readReportPlan(out.path());
    std::cout << "hexafly: resuming the paper report in " << out.path().string() << "\n";
    opt.threads = inv.threads.value_or(defaultThreads());
    opt.showProgress = !inv.quiet;
    opt.resume = true;
    ReportPainter painter;
    opt.figures = &painter;
    return runPaperReport(out, opt);
}

int runStudyCommand(const cli::Invocation& inv, OutputDir& out) {
    StudyDefinition def;
    Shard shard = inv.shard;
    const bool resume = inv.command == cli::Command::Resume;
    if (resume) {
        const StudyPlan plan = readStudyPlan(out.path());
        def = plan.definition;
        shard = plan.shard;
    } else {
        def = studyOf(inv);
    }
    ConsoleProgress progress(!inv.quiet);
    const int threads = inv.threads.value_or(defaultThreads());
    const StudyResult r = runStudy(def, out.path(), threads, shard, progress, {}, resume);
    int ok = 0, blew = 0;
    for (const StudyRow& row : r.rows) {
        ok += row.status == "ok";
        blew += row.status == "blew_up";
    }
    std::printf("hexafly: study %s: %zu runs (%d ok, %d blew up, %zu failed) in %.1f s on %d threads\n",
                experimentName(def.kind), r.rows.size(), ok, blew, r.rows.size() - ok - blew, r.wallTimeS, threads);
    if (shard.whole())
        writeStudyFigures(def, out.path());
    std::cout << "  table:   " << (out.path() / "study.csv").string()
              << "\n  summary: " << (out.path() / "summary.json").string() << "\n";
    return r.rows.size() == std::size_t(ok) ? 0 : blew ? 3 : 1;
}

// bench: the run as the experiment runs it (its files written, no figures), then where its wall
// time went per simulated second, part by part, and the real-time factor.
int runBench(const cli::Invocation& inv, OutputDir& out) {
    ConsoleProgress progress(!inv.quiet);
    const ExperimentRun run = runExperiment(inv.spec, out, progress, RunOptions{});
    const RunSummary& r = run.summary;
    std::printf("hexafly: bench %s, %.0f s simulated in %.2f s (real-time factor %.1f), seed %llu\n",
                experimentName(inv.kind), r.simTimeS, r.wallTimeS, r.wallTimeS > 0 ? r.simTimeS / r.wallTimeS : 0.0,
                static_cast<unsigned long long>(inv.spec.seed));
    if (r.costSeconds.empty() || r.costSimS <= 0)
        return r.blewUp ? 3 : 0;
    double total = 0;
    for (const auto& part : r.costSeconds)
        total += part.second;
    std::printf("  %-22s %12s %8s\n", "part", "ms / sim s", "share");
    for (const auto& [part, s] : r.costSeconds)
        std::printf("  %-22s %12.2f %7.1f%%\n", part.c_str(), 1e3 * s / r.costSimS, total > 0 ? 100 * s / total : 0.0);
    std::printf("  %-22s %12.2f\n", "total", 1e3 * total / r.costSimS);
    if (r.worldStepsSolvedAgain > 0 || inv.spec.sim.world.servo.limitRows == ServoParams::LimitRows::WhenReached)
        std::printf("  world steps solved again with the torque limits: %lld of %lld\n",
                    static_cast<long long>(r.worldStepsSolvedAgain), static_cast<long long>(r.worldSteps));
    return r.blewUp ? 3 : 0;
}

int runMerge(const cli::Invocation& inv) {
    std::vector<std::filesystem::path> in(inv.mergeInputs.begin(), inv.mergeInputs.end());
    const MergeResult m = mergeShards(in, *inv.outDir);
    if (m.study) {
        writeStudyFigures(m.definition, *inv.outDir);
        std::cout << "hexafly: merged " << in.size() << " shards of a study of " << m.definition.runCount()
                  << " runs\n";
    } else {
        writeLandscapeFigure(*m.landscape, m.landscapeSpec->landscapeStepDeg,
                             "Speed over the phase space (Fig. 5.10); grey: the robot fell",
                             (std::filesystem::path(*inv.outDir) / "landscape.png").string());
        std::cout << "hexafly: merged " << in.size() << " shards of a landscape of " << m.landscape->points.size()
                  << " points\n";
    }
    return 0;
}

int run(const cli::Invocation& inv, OutputDir& out) {
    switch (inv.command) {
    case cli::Command::Experiment: return runOne(inv, out);
    case cli::Command::Study: return runStudyCommand(inv, out);
    case cli::Command::Resume:
        if (hasReportPlan(out.path()))
            return resumeReport(inv, out);
        return hasRunPlan(out.path()) ? resumeRun(inv, out) : runStudyCommand(inv, out);
    case cli::Command::Paper: {
        PaperReportOptions opt;
        opt.seed = inv.spec.seed;
        opt.seeds = inv.seeds;
        opt.models = inv.reportModels;
        opt.ladder = inv.reportLadder;
        opt.set = inv.values;
        opt.threads = inv.threads.value_or(defaultThreads());
        opt.showProgress = !inv.quiet;
        ReportPainter painter;
        opt.figures = &painter;
        return runPaperReport(out, opt);
    }
    case cli::Command::Merge: return runMerge(inv);
    case cli::Command::Bench: return runBench(inv, out);
    }
    return 1;
}

// merge refuses a shard folder that a process is still writing.
void refuseLockedInputs(const cli::Invocation& inv) {
    for (const std::string& in : inv.mergeInputs)
        if (const std::optional<long> pid = FolderLock::holder(in))
            throw ResultFolderError("cannot merge " + in + ": it is still being written" +
                                    (*pid > 0 ? " (pid " + std::to_string(*pid) + ")" : std::string()) +
                                    "; merge it when that run has finished");
}

int fail(OutputDir& out, const std::string& what, int status) {
    out.abandon();
    std::cerr << "hexafly: " << what << "\n";
    return status;
}

}  // namespace

int runHeadless(const cli::Invocation& inv) {
    OutputDir out;
    std::unique_ptr<FolderLock> lock;  // held until the command ends
    try {
        if (inv.command == cli::Command::Merge)
            refuseLockedInputs(inv);
        lock = claimResultFolder(inv.outDir ? std::filesystem::path(*inv.outDir) : OutputDir::defaultFor(inv.label),
                                 out, inv.overwrite, inv.command == cli::Command::Resume);
    } catch (const std::exception& e) {
        std::cerr << "hexafly: " << e.what() << "\n";
        return 2;
    }
    if (inv.command == cli::Command::Resume) {
        // What a resumed run writes continues an earlier process's folder: a failure must
        // not delete it. The files stay as the kill left them, ready for another --resume.
        try {
            const int status = run(inv, out);
            std::cout << "results are in " << out.path().string() << "\n";
            return status;
        } catch (const std::exception& e) {
            const bool bad = dynamic_cast<const std::invalid_argument*>(&e) ||
                             dynamic_cast<const StudyResumeError*>(&e) || dynamic_cast<const RunResumeError*>(&e) ||
                             dynamic_cast<const CheckpointError*>(&e);
            std::cerr << "hexafly: cannot resume: " << e.what() << "\n";
            return bad ? 2 : 1;
        }
    }
    try {
        const int status = run(inv, out);
        std::cout << "results are in " << out.path().string() << "\n";
        return status;
    } catch (const cli::UsageError& e) {
        return fail(out, std::string(e.what()) + "\n(see hexafly --help)", 2);
    } catch (const ScenarioError& e) {
        return fail(out, std::string("bad scenario file: ") + e.what(), 2);
    } catch (const RobotFileError& e) {
        return fail(out, std::string("bad robot file: ") + e.what(), 2);
    } catch (const MotorMapFileError& e) {
        return fail(out, std::string("bad Motor Map file: ") + e.what(), 2);
    } catch (const StudyResumeError& e) {
        return fail(out, std::string("cannot resume: ") + e.what(), 2);
    } catch (const MergeError& e) {
        return fail(out, std::string("cannot merge: ") + e.what(), 2);
    } catch (const std::invalid_argument& e) {
        return fail(out, e.what(), 2);
    } catch (const std::exception& e) {
        return fail(out, std::string("run failed: ") + e.what(), 1);
    }
}

}  // namespace hexafly
