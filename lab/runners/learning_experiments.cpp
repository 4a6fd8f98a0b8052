#include "lab/runners/learning_experiments.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/learning/map_order.h"
#include "core/params/signals.h"
#include "lab/registry/registry.h"
#include "lab/runners/blow_up_recovery.h"
#include "lab/runners/learning_log.h"
#include "lab/runners/run_checkpoint.h"
#include "physics/learning_session.h"

namespace hexafly {

namespace {

// Per-iteration log with the phases after each iteration (Figs. 5.4-5.5).
void writeIterationsCsv(const std::vector<LearnIteration>& its, const LearnHistory& h,
                        const std::filesystem::path& file) {
    AtomicFileWriter csv(file);
    std::ostream& os = csv.stream();
    os.precision(9);
    CsvColumns c;
    for (const char* n : {"iteration", "t", "speed_bl_s", "v_ref", "error", "reward", "drf", "winner", "dphi2", "dphi3",
                          "improved", "phi2", "phi3"})
        c.add(n);
    os << c.header();
    for (std::size_t k = 0; k < its.size(); ++k) {
        const LearnIteration& it = its[k];
        os << it.index << ',' << it.tS << ',' << it.speedBlS << ',' << it.refBlS << ',' << it.error << ',' << it.reward
           << ',' << it.drf << ',' << it.winner << ',' << it.dphi2 << ',' << it.dphi3 << ',' << (it.improved ? 1 : 0)
           << ',' << h.phi2[k] << ',' << h.phi3[k] << '\n';
    }
    csv.commit();
}

// Each reference segment: mean speed over its last third, time to the +-0.05 band.
std::vector<SegmentResult> segmentResults(const ReferenceProfile& profile, double durationS,
                                          const std::vector<LearnIteration>& its) {
    std::vector<SegmentResult> out;
    for (std::size_t k = 0; k < profile.startsS.size(); ++k) {
        SegmentResult seg;
        seg.targetBlS = profile.speedsBlS[k];
        seg.startS = profile.startsS[k];
        seg.endS = k + 1 < profile.startsS.size() ? profile.startsS[k + 1] : durationS;
        const double third = seg.endS - (seg.endS - seg.startS) / 3.0;
        double sum = 0;
        int count = 0;
        for (const LearnIteration& it : its) {
            if (it.tS < seg.startS || it.tS >= seg.endS)
                continue;
            if (!seg.timeToBandS && std::fabs(it.speedBlS - seg.targetBlS) <= 0.05)
                seg.timeToBandS = it.tS - seg.startS;
            if (it.tS >= third) {
                sum += it.speedBlS;
                ++count;
            }
        }
        seg.meanSpeedLastThirdBlS = count ? sum / count : std::nan("");
        out.push_back(seg);
    }
    return out;
}

double meanOfLast(const std::vector<LearnIteration>& its, std::size_t count, double (*f)(const LearnIteration&)) {
    const std::size_t n = its.size(), c = std::min(count, n);
    double sum = 0;
    for (std::size_t k = n - c; k < n; ++k)
        sum += f(its[k]);
    return c ? sum / double(c) : std::nan("");
}

nlohmann::ordered_json orNull(const std::optional<double>& v) {
    return v && std::isfinite(*v) ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

/// The reflex's turn counts, each once: its study.csv metric, its key in summary.json's
/// "turns" block, its value (NaN where there was no such step).
struct TurnCount {
    const char* metric;
    const char* key;
    double value;
};

std::vector<TurnCount> turnCounts(const LearningSession::TurnStats& t) {
    const double nan = std::nan("");
    auto share = [&](std::int64_t part, std::int64_t all) { return all ? double(part) / double(all) : nan; };
    auto mean = [&](double sum, std::int64_t n) { return n ? sum / double(n) : nan; };
    auto ratio = [&](double a, double b) { return b > 0 ? a / b : nan; };
    return {
        {"turning_s", "turning_s", t.turningS},
        {"turn_rate_deg_s", "rate_deg_s", t.turnSteps ? t.turnRateDegS() : nan},
        {"turn_margin_mm", "margin_mean_mm", mean(t.turnMarginSumMm, t.turnMarginSteps)},
        {"turn_margin_min_mm", "margin_min_mm", t.turnMarginSteps ? t.turnMarginMinMm : nan},
        {"turn_unstable_share", "unstable_share", share(t.turnStepsOutside, t.turnSteps)},
        {"walk_margin_mm", "walk_margin_mean_mm", mean(t.walkMarginSumMm, t.walkMarginSteps)},
        {"walk_unstable_share", "walk_unstable_share", share(t.walkStepsOutside, t.walkSteps)},
        {"turn_sideways_force_ratio", "sideways_force_ratio", ratio(t.turnSidewaysForce, t.turnVerticalForce)},
        {"walk_sideways_force_ratio", "walk_sideways_force_ratio", ratio(t.walkSidewaysForce, t.walkVerticalForce)}};
}

void fillLearnRecord(LearnResult& res, const ExperimentSpec& spec, const Simulation& sim, const std::string& name) {
    RunSummary& r = res.run;
    r.metric("final_speed_bl_s", res.finalSpeedBlS);
    r.metric("mean_abs_error_last_20", res.meanAbsErrorLast20);
    r.metric("iterations", res.iterations);
    r.metric("falls", res.falls);
    r.metric("falls_turning", res.fallsTurning);
    r.metric("avoidance_events", res.avoidanceEvents);
    r.metric("reflex_escapes", res.reflexEscapes);
    r.metric("rescues", res.rescues);
    r.metric("recoveries", double(r.recoveries.size()));
    const std::vector<TurnCount> turns = turnCounts(res.turns);
    for (const TurnCount& c : turns)
        r.metric(c.metric, c.value);
    r.metric("in_band", runInBand(res, spec.kind) ? 1.0 : 0.0);
    const bool learnsMap = spec.control == SpeedControl::MotorMap;  // (the gait line's baseline learns none)
    const double nan = std::nan("");
    r.metric("neurons_won_5", learnsMap ? neuronsWinning(res.map, 5) : nan);
    const MapOrder order = learnsMap ? mapOrder(res.map) : MapOrder{nan, nan};
    r.metric("map_topographic_rho", order.topographicRho);
    r.metric("map_error_span_bl_s", order.errorSpanBlS);
    const ContactGaitTally& cg = res.contactGaits;
    auto share = [&](double seconds) { return cg.readS > 0 ? seconds / cg.readS : nan; };
    r.metric("contact_g1_share", share(cg.namedS[0]));
    r.metric("contact_g2_share", share(cg.namedS[1]));
    r.metric("contact_g3_share", share(cg.namedS[2]));
    r.metric("contact_free_share", share(cg.freeS));
    r.metric("contact_command_gap_deg", cg.meanCommandGapDeg());
    r.metric("final_phi2_deg", sim.controller().phases().phi2);
    r.metric("final_phi3_deg", sim.controller().phases().phi3);
    for (std::size_t k = 0; k < res.segments.size(); ++k) {
        const std::string p = "segment" + std::to_string(k + 1) + ".";
        r.metric(p + "mean_speed_bl_s", res.segments[k].meanSpeedLastThirdBlS);
        r.metric(p + "time_to_band_s", res.segments[k].timeToBandS.value_or(std::nan("")));
    }
    auto& j = r.results;
    j["derived"] = derivedSummary(sim);
    j["iterations"] = res.iterations;
    j["final_speed_bl_s"] = res.finalSpeedBlS;
    j["mean_abs_error_last_20"] = res.meanAbsErrorLast20;
    j["within_band_0_05"] = std::fabs(res.finalSpeedBlS - spec.referenceProfile().at(sim.time())) <= 0.05;
    j["avoidance_events"] = res.avoidanceEvents;
    j["reflex_escapes"] = res.reflexEscapes;
    j["rescues"] = res.rescues;
    j["discarded_windows"] = res.discardedWindows;
    j["falls"] = res.falls;
    auto& turnsJson = j["turns"] = {{"falls_turning", res.fallsTurning}};
    for (const TurnCount& c : turns)
        turnsJson[c.key] = orNull(c.value);
    if (res.map.params().fallFailsTrial)  // (only then: the paper's protocol's summaries stay as they were)
        j["failed_trials"] = res.failedTrials;
    j["in_band"] = runInBand(res, spec.kind);
    if (learnsMap) {
        j["neurons_won_5"] = neuronsWinning(res.map, 5);
        j["map_order"] = {{"topographic_rho", orNull(order.topographicRho)}, {"error_span_bl_s", order.errorSpanBlS}};
    } else {
        j["gait_line_u"] = res.gaitLineU;
    }
    j["final_phases_deg"] = {{"phi2", sim.controller().phases().phi2}, {"phi3", sim.controller().phases().phi3}};
    j["upright_at_end"] = sim.snapshot().upright;
    j["contact_gaits"] = {{"G1_s", cg.namedS[0]},   {"G2_s", cg.namedS[1]},
                          {"G3_s", cg.namedS[2]},   {"free_s", cg.freeS},
                          {"unread_s", cg.unreadS}, {"mean_gap_to_command_deg", orNull(cg.meanCommandGapDeg())}};
    auto& segs = j["segments"] = nlohmann::ordered_json::array();
    for (const SegmentResult& s : res.segments)
        segs.push_back({{"target_bl_s", s.targetBlS},
                        {"start_s", s.startS},
                        {"end_s", s.endS},
                        {"mean_speed_bl_s", orNull(s.meanSpeedLastThirdBlS)},
                        {"time_to_band_s", orNull(s.timeToBandS)}});
    if (learnsMap)
        j["map_file"] = name + "_map.json";
    j["files"] = {{"iterations_csv", name + ".csv"}, {"trajectory_csv", name + "_trajectory.csv"}};
    if (spec.recordHz > 0)
        j["files"]["recording"] = name + ".hxrec";
}

}  // namespace

bool runInBand(const LearnResult& r, ExperimentKind kind) {
    if (kind == ExperimentKind::Learn)
        return r.meanAbsErrorLast20 <= kInBandBlS;
    return !r.segments.empty() && std::all_of(r.segments.begin(), r.segments.end(), [](const SegmentResult& s) {
        return std::fabs(s.meanSpeedLastThirdBlS - s.targetBlS) <= kInBandBlS;
    });
}

int neuronsWinning(const MotorMap& map, int times) {
    int n = 0;
    for (int i = 0; i < map.neurons(); ++i)
        n += map.wins(i) >= times ? 1 : 0;
    return n;
}

namespace {
// After a blow-up the run goes back to its last checkpoint and replays from there with the
// physics split into this many substeps, until this long after the step that failed.
constexpr int kReplaySubsteps = 4;
constexpr double kReplayS = 1.0;

// The stepping loop of a learning run with its checkpoints: every spec.checkpointS the
// whole state (simulation, session, recorder) is kept in memory (a blow-up rolls back to
// it) and written to checkpoint_<experiment>.bin (a killed run resumes from it).
class LearnLoop {
public:
    LearnLoop(const ExperimentSpec& spec, Simulation& sim, LearningSession& session, LearningLog& rec, RunSummary& run,
              std::filesystem::path file)
        : m_spec(spec), m_sim(sim), m_session(session), m_rec(rec), m_run(run), m_file(std::move(file)),
          m_every(spec.checkpointS > 0 ? std::max<std::int64_t>(1, std::llround(spec.checkpointS / spec.sim.world.dt))
                                       : 0) {}

    /// Continues from a checkpoint file (CheckpointError when it is not this run's).
    void resume(const Checkpoint& c) {
        if (c.header.value("experiment", "") != experimentName(m_spec.kind) ||
            c.header.value("settings", nlohmann::json()) != nlohmann::json(settingsOf(m_spec)))
            throw CheckpointError(m_file.string() + ": the checkpoint is of another run (experiment or settings)");
        restore(c.state);
        m_run.recoveries = recoveriesFromJson(c.header.value("recoveries", nlohmann::json::array()));
        m_lastGood = c.state;
    }

    void run(std::int64_t steps, const ProgressFn& progress) {
        const auto progressEvery = std::max<std::int64_t>(1, steps / 200);
        std::int64_t done = m_sim.stepCount();  // the last step recorded
        while (m_sim.stepCount() < steps) {
            const std::size_t recovered = m_run.recoveries.size();
            const auto outcome =
                stepRecovering(m_run, m_sim, done, [&](const SimulationBlowUp& e) { return rollback(e); });
            for (std::size_t k = recovered; k < m_run.recoveries.size(); ++k)
                m_rec.note(m_run.recoveries[k].timeS, "recovery",
                           m_run.recoveries[k].reason + "; " + m_run.recoveries[k].action);
            if (outcome == RunStep::Stop)
                break;
            if (outcome == RunStep::Skip)
                continue;
            const std::int64_t i = done = m_sim.stepCount();
            const std::int64_t t0 = steadyNowNs();
            const bool iterated = m_session.afterStep();
            const std::int64_t t1 = steadyNowNs();
            if (iterated)
                m_rec.iteration(m_sim, m_session.map(), m_session.learner().iterations().back());
            m_rec.step(i, m_sim, m_session.turningSide());
            m_sessionNs += t1 - t0;
            m_logNs += steadyNowNs() - t1;
            if (m_every && i % m_every == 0 && i < steps) {
                const std::int64_t c0 = steadyNowNs();
                checkpoint();
                m_checkpointNs += steadyNowNs() - c0;
            }
            if (progress && i % progressEvery == 0)
                progress(double(i) / double(steps), m_sim.time());
        }
    }

    /// Wall time in the learning session (reflex, learner, Motor Map) and in the log and
    /// recording, seconds (this process's share of the run, not a resumed run's before).
    double sessionSeconds() const { return 1e-9 * double(m_sessionNs); }
    double logSeconds() const { return 1e-9 * double(m_logNs); }
    /// ... and in the checkpoints (with the log and recording flushed to disk for each).
    double checkpointSeconds() const { return 1e-9 * double(m_checkpointNs); }

    /// The run has finished: its checkpoint is no longer needed.
    void finish() {
        std::error_code ec;
        std::filesystem::remove(m_file, ec);
    }

private:
    std::string capture() {
        m_rec.flush();
        StateWriter w;
        m_sim.saveState(w);
        w(m_session, m_rec);
        return w.data();
    }

    void restore(const std::string& state) {
        StateReader r(state);
        m_sim.loadState(r);
        r(m_session, m_rec);
        if (!r.atEnd() || m_session.learner().iterations().size() != m_rec.iterations())
            throw CheckpointError(m_file.string() + ": the saved state does not fit this run");
    }

    void checkpoint() {
        m_lastGood = capture();
        nlohmann::ordered_json h{{"experiment", experimentName(m_spec.kind)},
                                 {"seed", m_spec.seed},
                                 {"step", m_sim.stepCount()},
                                 {"time_s", m_sim.time()},
                                 {"recoveries", recoveriesJson(m_run.recoveries)},
                                 {"layout", stateLayoutSignature()},
                                 {"settings", settingsOf(m_spec)}};
        writeCheckpoint(m_file, h, m_lastGood);
    }

    // A blow-up outside a replay goes back to the last checkpoint and replays with substeps;
    // one inside a replay (or before any checkpoint) is left to the robot's rebuild.
    std::optional<std::string> rollback(const SimulationBlowUp& e) {
        if (m_lastGood.empty() || m_sim.substeps() > 1)
            return std::nullopt;
        restore(m_lastGood);
        const double dt = m_spec.sim.world.dt;
        m_sim.setSubsteps(kReplaySubsteps, e.step + std::llround(kReplayS / dt));
        std::ostringstream what;
        what << "rolled back to the checkpoint at t = " << m_sim.time() << " s and replayed with " << kReplaySubsteps
             << " physics substeps per step until " << kReplayS << " s after the blow-up";
        return what.str();
    }

    const ExperimentSpec& m_spec;
    Simulation& m_sim;
    LearningSession& m_session;
    LearningLog& m_rec;
    RunSummary& m_run;
    std::filesystem::path m_file;
    std::int64_t m_every;
    std::string m_lastGood;
    std::int64_t m_sessionNs = 0, m_logNs = 0, m_checkpointNs = 0;
};
}  // namespace

MotorMap initialMotorMap(const ExperimentSpec& spec) {
    MotorMap initial =
        spec.mapFile ? MotorMap::load(*spec.mapFile) : MotorMap(spec.map, spec.seed ^ 0x9e3779b97f4a7c15ull);
    initial.setFrozen(spec.frozen);
    initial.setSearchWhenFrozen(spec.frozenSearch);
    initial.setFrozenErrorScale(spec.frozenErrorScaleBlS);
    return initial;
}

std::unique_ptr<LearningSession> makeLearningSession(const ExperimentSpec& spec, Simulation& sim) {
    const ReferenceProfile profile = spec.referenceProfile();
    auto session = std::make_unique<LearningSession>(sim, initialMotorMap(spec), profile, spec.avoidance,
                                                     spec.rightingDelayS, spec.righting);
    session->setPhaseBox(spec.phaseBox);
    if (spec.control == SpeedControl::GaitLine)
        session->useGaitLine(spec.gaitLine);
    if (spec.kind == ExperimentKind::Learn && spec.segmentStarts == SegmentStarts::Tiles)
        session->setSegmentStarts(tileSegmentStarts(spec, profile, session->map().params()));
    return session;
}

std::vector<PhasePair> tileSegmentStarts(const ExperimentSpec& spec, const ReferenceProfile& profile,
                                         const MotorMapParams& map) {
    std::vector<PhasePair> starts{spec.sim.controller.phases};
    const int n = map.rows * map.cols;
    for (std::size_t k = 1; k < profile.speedsBlS.size(); ++k) {
        const Eigen::Vector2d c = torusTileCentreDeg(int(k - 1) % n, map.rows, map.cols);
        starts.push_back({c(0), c(1)});
    }
    return starts;
}

LearnResult runLearnExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress, bool resume,
                               const std::function<void(RunSummary&)>& annotate) {
    if (!isLearningKind(spec.kind))
        throw std::invalid_argument("runLearnExperiment needs learn, track or generalize");
    spec.validate();
    const ReferenceProfile profile = spec.referenceProfile();
    Simulation sim(spec.sim, spec.seed);
    const std::unique_ptr<LearningSession> owned = makeLearningSession(spec, sim);
    LearningSession& session = *owned;

    const std::string name = experimentName(spec.kind);
    const std::int64_t steps = std::llround(spec.durationS / spec.sim.world.dt);
    const auto cpFile = out.file(checkpointPath(out.path(), spec.kind).filename().string());
    std::optional<Checkpoint> cp;
    if (resume && std::filesystem::exists(cpFile))
        cp = readCheckpoint(cpFile);
    LearningLog rec(spec, out, name, steps, cp ? PartFile::Open::Resume : PartFile::Open::Fresh, sim);
    LearnResult res;
    LearnLoop loop(spec, sim, session, rec, res.run, cpFile);
    if (cp)
        loop.resume(*cp);
    const auto wall0 = steadyNowNs();
    loop.run(steps, progress);
    res.run.wallTimeS = secondsSince(wall0);
    res.run.simTimeS = sim.time();
    setRunCosts(res.run, sim.profile(),
                {{"motor_map_and_reflex", loop.sessionSeconds()},
                 {"log_and_recording", loop.logSeconds()},
                 {"checkpoints", loop.checkpointSeconds()}},
                spec.sim.world.dt);
    res.history = rec.finish();
    const auto& its = session.learner().iterations();
    res.history.iterations = its;
    writeIterationsCsv(its, res.history, out.file(name + ".csv"));

    res.iterations = int(its.size());
    res.avoidanceEvents = session.reflex().events();
    res.reflexEscapes = session.reflex().escapes();
    res.rescues = session.rescues();
    res.falls = session.falls();
    res.fallsTurning = session.fallsTurning();
    res.turns = session.turnStats();
    res.contactGaits = session.contactGaits();
    res.discardedWindows = session.learner().discardedWindows();
    res.failedTrials = session.learner().failedTrials();
    res.finalSpeedBlS = meanOfLast(its, 5, [](const LearnIteration& it) { return it.speedBlS; });
    res.meanAbsErrorLast20 = meanOfLast(its, 20, [](const LearnIteration& it) { return std::fabs(it.error); });
    res.segments = segmentResults(profile, spec.durationS, its);
    res.map = session.map();
    if (const GaitLineController* line = session.learner().gaitLine()) {
        res.gaitLineU = line->u();
    } else {
        const auto mapPath = out.file(name + "_map.json");
        res.map.save(mapPath.string());
        res.mapFile = mapPath.string();
    }
    fillLearnRecord(res, spec, sim, name);
    if (annotate)
        annotate(res.run);
    writeSummary(spec, res.run, out);
    loop.finish();
    return res;
}

}  // namespace hexafly
