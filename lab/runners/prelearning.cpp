#include "lab/runners/prelearning.h"

#include <cmath>

#include "lab/registry/registry.h"
#include "lab/runners/run_checkpoint.h"

namespace hexafly {

namespace fs = std::filesystem;

ExperimentSpec preLearningSpec(const ExperimentSpec& frozen) {
    ExperimentSpec l = ExperimentSpec::forKind(ExperimentKind::Learn);
    l.sim = frozen.sim;
    l.sim.controller.phases = gaitPhases(Gait::G1);
    l.seed = frozen.seed;
    l.model = frozen.model;  // (a label: its values are in the fields copied here)
    l.map = frozen.map;
    l.avoidance = frozen.avoidance;
    l.phaseBox = frozen.phaseBox;
    l.sampleDtS = frozen.sampleDtS;
    l.durationS = frozen.preLearnDurationS;
    l.profile = {{}, frozen.preLearnSpeedsBlS};  // equal segments over the learning's duration
    l.segmentStarts = frozen.segmentStarts;
    l.righting = frozen.righting;  // the test's recovery switches hold while its map is learned too
    l.rightingDelayS = frozen.rightingDelayS;
    l.checkpointS = frozen.checkpointS;
    return l;
}

bool learnsTheMapOf(const ExperimentSpec& learn, const ExperimentSpec& test) {
    if (learn.kind != ExperimentKind::Learn || learn.frozen || !learnsMapFirst(test))
        return false;
    nlohmann::ordered_json a = settingsOf(learn), b = settingsOf(preLearningSpec(test));
    for (const char* unused : {"record_hz", "learning.frozen_error_scale_bl_s"}) {  // (no learning uses the latter)
        a.erase(unused);
        b.erase(unused);
    }
    return a == b;
}

bool learnsMapFirst(const ExperimentSpec& spec) {
    return (spec.frozen || spec.kind != ExperimentKind::Learn) && !spec.mapFile &&
           spec.control == SpeedControl::MotorMap;
}

namespace {

// A seed for stream k of a test's seed (splitmix64), inside the registry's seed range.
std::uint64_t derivedSeed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return z % 9000000000000000ull;
}

// A learning or a check finished in `dir`: its files are there and its checkpoint is gone.
bool finishedIn(const fs::path& dir, const std::string& file, ExperimentKind kind) {
    return fs::exists(dir / file) && !fs::exists(checkpointPath(dir, kind));
}

}  // namespace

ExperimentSpec preLearningRoundSpec(const ExperimentSpec& frozen, int round, const std::string& mapFile) {
    ExperimentSpec l = preLearningSpec(frozen);
    l.mapFile = mapFile;
    l.seed = derivedSeed(frozen.seed, 2 * std::uint64_t(round));
    return l;
}

ExperimentSpec validationSpec(const ExperimentSpec& frozen, int round, const std::string& mapFile) {
    ExperimentSpec v = ExperimentSpec::forKind(ExperimentKind::Track);
    v.sim = frozen.sim;
    v.sim.controller.phases = gaitPhases(Gait::G1);
    v.seed = derivedSeed(frozen.seed, 2 * std::uint64_t(round) + 1);
    v.map = frozen.map;
    v.mapFile = mapFile;
    v.avoidance = frozen.avoidance;
    v.phaseBox = frozen.phaseBox;
    v.sampleDtS = frozen.sampleDtS;
    v.recordHz = 0;  // a check keeps its summary and curves, not a recording
    v.profile = {{}, frozen.validationSpeedsBlS};
    v.durationS = frozen.validationSegmentS * double(frozen.validationSpeedsBlS.size());
    v.righting = frozen.righting;
    v.rightingDelayS = frozen.rightingDelayS;
    v.checkpointS = frozen.checkpointS;
    return v;
}

bool holdsEverySegment(const std::vector<SegmentResult>& segments) {
    for (const SegmentResult& s : segments)
        if (!std::isfinite(s.meanSpeedLastThirdBlS) ||
            std::fabs(s.meanSpeedLastThirdBlS - s.targetBlS) > kValidationBandBlS)
            return false;
    return !segments.empty();
}

namespace {

// One round of learning into dir (resumed or taken as finished); false: it blew up.
bool learnRound(const ExperimentSpec& l, OutputDir& dir, const std::string& label, ProgressSink& p, bool resume,
                PreLearning& pre) {
    if (resume && finishedIn(dir.path(), "learn_map.json", ExperimentKind::Learn)) {
        pre.mapFile = (dir.path() / "learn_map.json").string();
        pre.last.reset();
    } else {
        pre.last = runLearnExperiment(l, dir, beginStage(p, label, l.durationS), resume);
        p.end();
        if (pre.last->run.blewUp) {
            pre.blewUp = pre.last->run;
            return false;
        }
        pre.mapFile = pre.last->mapFile;
    }
    pre.lastSpec = l;
    pre.lastDir = dir.path();
    return true;
}

// The check after a round (run again on resume: it is short and deterministic); false: it blew up.
bool checkRound(const ExperimentSpec& v, OutputDir& dir, const std::string& label, ProgressSink& p, PreLearning& pre) {
    const LearnResult r = runLearnExperiment(v, dir, beginStage(p, label, v.durationS));
    p.end();
    if (r.run.blewUp) {
        pre.blewUp = r.run;
        return false;
    }
    pre.checks.push_back(holdsEverySegment(r.segments));
    return true;
}

}  // namespace

PreLearning learnMapFirst(const ExperimentSpec& frozen, OutputDir& out, ProgressSink& p, bool resume, bool record) {
    PreLearning pre;
    const std::string name = std::string(experimentName(frozen.kind)) + ": learning a map first";
    for (int k = 1; k <= frozen.preLearnRounds; ++k) {
        const bool first = k == 1;
        OutputDir sub;
        if (!first)
            sub.prepare(out.path() / ("prelearn-" + std::to_string(k)));
        OutputDir& dir = first ? out : sub;
        ExperimentSpec l = first ? preLearningSpec(frozen) : preLearningRoundSpec(frozen, k, pre.mapFile);
        if (!record)
            l.recordHz = 0;
        const std::string round = frozen.preLearnRounds > 1 ? " (round " + std::to_string(k) + ")" : "";
        if (!learnRound(l, dir, name + round, p, resume, pre))
            return pre;
        pre.rounds = k;
        if (frozen.preLearnRounds == 1)
            break;
        OutputDir check;
        check.prepare(out.path() / ("validation-" + std::to_string(k)));
        const std::string label = std::string(experimentName(frozen.kind)) + ": checking the map" + round;
        if (!checkRound(validationSpec(frozen, k, pre.mapFile), check, label, p, pre))
            return pre;
        if (pre.checks.back())
            break;
    }
    return pre;
}

RunSummary blownUpPreLearning(const PreLearning& pre, const fs::path& testDir) {
    RunSummary r = pre.blewUp.value_or(RunSummary{});
    r.blewUp = true;
    const fs::path stage = fs::path(r.summaryFile).parent_path();
    r.results["blew_up_in"] = r.summaryFile.empty() ? std::string(".") : fs::relative(stage, testDir).string();
    return r;
}

void notePreLearning(const PreLearning& pre, RunSummary& r, const fs::path& testDir) {
    if (pre.checks.empty())
        return;  // one round, as the paper learns: the summary stays as it was
    r.metric("prelearn_rounds", pre.rounds);
    r.results["prelearn_rounds"] = pre.rounds;
    r.metric("prelearn_validated", pre.checks.back() ? 1.0 : 0.0);
    r.results["prelearn_validated"] = bool(pre.checks.back());
    r.results["prelearn_map"] = fs::relative(fs::path(pre.mapFile), testDir).string();
}

}  // namespace hexafly
