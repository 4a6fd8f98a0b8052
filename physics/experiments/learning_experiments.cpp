#include "experiments/learning_experiments.h"

#include <cmath>

#include "experiments/learning_session.h"
#include "io/atomic_file.h"
#include "params/signals.h"

namespace hexafly {

namespace {

// Per-step recording of a learning run: the trajectory CSV, the map's weights after each
// iteration and the last stretch of per-step contacts (the stepping diagram).
class LearnRecorder {
public:
    LearnRecorder(const ExperimentSpec& spec, OutputDir& out, const std::string& name, std::int64_t steps)
        : m_traj(out.file(name + "_trajectory.csv")), m_profile(spec.referenceProfile()),
          m_sampleEvery(std::max<std::int64_t>(1, std::llround(spec.sampleDtS / spec.sim.world.dt))),
          m_windowStart(steps - std::llround(spec.steppingWindowS / spec.sim.world.dt)) {
        m_traj.stream().precision(9);
        CsvColumns c;
        for (const char* n :
             {"t", "x", "y", "z", "heading_deg", "roll_deg", "pitch_deg", "upright", "phi2", "phi3", "v_ref", "reflex"})
            c.add(n);
        m_traj.stream() << c.perLeg("LEG.contact").perLeg("LEG.stance_cmd").header();
        m_hist.steppingDt = spec.sim.world.dt;
    }

    void iteration(const Simulation& sim, const MotorMap& map) {
        const PhasePair p = sim.controller().phases();
        std::vector<double> wi, w2, w3;
        for (int n = 0; n < map.neurons(); ++n) {
            wi.push_back(map.wIn(n)(0));
            w2.push_back(map.wOut(n)(0));
            w3.push_back(map.wOut(n).size() > 1 ? map.wOut(n)(1) : 0.0);
        }
        m_hist.wIn.push_back(wi);
        m_hist.wOut2.push_back(w2);
        m_hist.wOut3.push_back(w3);
        m_hist.phi2.push_back(p.phi2);
        m_hist.phi3.push_back(p.phi3);
    }

    void step(std::int64_t i, const Simulation& sim, int reflexSide) {
        const SimSnapshot& s = sim.snapshot();
        if (i > m_windowStart) {
            if (m_hist.steppingContact.empty())
                m_hist.steppingT0 = s.time;
            m_hist.steppingContact.push_back(s.footContact);
            m_hist.steppingCommanded.push_back(s.stanceCommanded);
        }
        if (i % m_sampleEvery != 0)
            return;
        std::ostream& ts = m_traj.stream();
        const PhasePair p = sim.controller().phases();
        ts << s.time << ',' << s.body.xyz.x() << ',' << s.body.xyz.y() << ',' << s.body.xyz.z() << ',' << s.headingDeg
           << ',' << s.rollDeg << ',' << s.pitchDeg << ',' << (s.upright ? 1 : 0) << ',' << p.phi2 << ',' << p.phi3
           << ',' << m_profile.at(s.time) << ',' << reflexSide;
        for (bool c : s.footContact)
            ts << ',' << (c ? 1 : 0);
        for (bool c : s.stanceCommanded)
            ts << ',' << (c ? 1 : 0);
        ts << '\n';
    }

    LearnHistory finish() {
        m_traj.commit();
        return std::move(m_hist);
    }

private:
    AtomicFileWriter m_traj;
    ReferenceProfile m_profile;
    std::int64_t m_sampleEvery, m_windowStart;
    LearnHistory m_hist;
};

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

void fillLearnRecord(LearnResult& res, const ExperimentSpec& spec, const Simulation& sim, const std::string& name) {
    RunRecord& r = res.run;
    r.metric("final_speed_bl_s", res.finalSpeedBlS);
    r.metric("mean_abs_error_last_20", res.meanAbsErrorLast20);
    r.metric("iterations", res.iterations);
    r.metric("falls", res.falls);
    r.metric("avoidance_events", res.avoidanceEvents);
    r.metric("reflex_escapes", res.reflexEscapes);
    r.metric("rescues", res.rescues);
    r.metric("recoveries", double(r.recoveries.size()));
    r.metric("neurons_won_5", neuronsWinning(res.map, 5));
    r.metric("final_phi2_deg", sim.controller().phases().phi2);
    r.metric("final_phi3_deg", sim.controller().phases().phi3);
    for (std::size_t k = 0; k < res.segments.size(); ++k) {
        const std::string p = "segment" + std::to_string(k + 1) + ".";
        r.metric(p + "mean_speed_bl_s", res.segments[k].meanSpeedLastThirdBlS);
        r.metric(p + "time_to_band_s", res.segments[k].timeToBandS.value_or(std::nan("")));
    }
    auto& j = r.results;
    j["model"] = modelSummary(sim);
    j["iterations"] = res.iterations;
    j["final_speed_bl_s"] = res.finalSpeedBlS;
    j["mean_abs_error_last_20"] = res.meanAbsErrorLast20;
    j["within_band_0_05"] = std::fabs(res.finalSpeedBlS - spec.referenceProfile().at(sim.time())) <= 0.05;
    j["avoidance_events"] = res.avoidanceEvents;
    j["reflex_escapes"] = res.reflexEscapes;
    j["rescues"] = res.rescues;
    j["discarded_windows"] = res.discardedWindows;
    j["falls"] = res.falls;
    j["neurons_won_5"] = neuronsWinning(res.map, 5);
    j["final_phases_deg"] = {{"phi2", sim.controller().phases().phi2}, {"phi3", sim.controller().phases().phi3}};
    j["upright_at_end"] = sim.snapshot().upright;
    auto& segs = j["segments"] = nlohmann::ordered_json::array();
    for (const SegmentResult& s : res.segments)
        segs.push_back({{"target_bl_s", s.targetBlS},
                        {"start_s", s.startS},
                        {"end_s", s.endS},
                        {"mean_speed_bl_s", orNull(s.meanSpeedLastThirdBlS)},
                        {"time_to_band_s", orNull(s.timeToBandS)}});
    j["map_file"] = name + "_map.json";
    j["files"] = {{"iterations_csv", name + ".csv"}, {"trajectory_csv", name + "_trajectory.csv"}};
}

}  // namespace

int neuronsWinning(const MotorMap& map, int times) {
    int n = 0;
    for (int i = 0; i < map.neurons(); ++i)
        n += map.wins(i) >= times ? 1 : 0;
    return n;
}

LearnResult runLearnExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress) {
    if (!isLearningKind(spec.kind))
        throw std::invalid_argument("runLearnExperiment needs learn, track or generalize");
    spec.validate();
    const ReferenceProfile profile = spec.referenceProfile();
    Simulation sim(spec.sim, spec.seed);
    MotorMap initial =
        spec.mapFile ? MotorMap::load(*spec.mapFile) : MotorMap(spec.map, spec.seed ^ 0x9e3779b97f4a7c15ull);
    initial.setFrozen(spec.frozen);
    initial.setSearchWhenFrozen(spec.frozenSearch);
    LearningSession session(sim, std::move(initial), profile, spec.avoidance, spec.rightingDelayS);
    session.setPhaseBox(spec.phaseBox);

    const std::string name = experimentName(spec.kind);
    const std::int64_t steps = std::llround(spec.durationS / spec.sim.world.dt);
    const auto progressEvery = std::max<std::int64_t>(1, steps / 200);
    LearnRecorder rec(spec, out, name, steps);
    LearnResult res;
    const auto wall0 = steadyNowNs();
    for (std::int64_t i = 1; i <= steps; ++i) {
        try {
            sim.step();
        } catch (const SimulationBlowUp& e) {
            if (!res.run.recover(sim, e))
                break;
        }
        if (session.afterStep())
            rec.iteration(sim, session.map());
        rec.step(i, sim, session.turningSide());
        if (progress && i % progressEvery == 0)
            progress(double(i) / double(steps), sim.time());
    }
    res.run.wallTimeS = secondsSince(wall0);
    res.run.simTimeS = sim.time();
    res.history = rec.finish();
    const auto& its = session.learner().iterations();
    res.history.iterations = its;
    writeIterationsCsv(its, res.history, out.file(name + ".csv"));

    res.iterations = int(its.size());
    res.avoidanceEvents = session.reflex().events();
    res.reflexEscapes = session.reflex().escapes();
    res.rescues = session.rescues();
    res.falls = session.falls();
    res.discardedWindows = session.learner().discardedWindows();
    res.finalSpeedBlS = meanOfLast(its, 5, [](const LearnIteration& it) { return it.speedBlS; });
    res.meanAbsErrorLast20 = meanOfLast(its, 20, [](const LearnIteration& it) { return std::fabs(it.error); });
    res.segments = segmentResults(profile, spec.durationS, its);
    res.map = session.map();
    const auto mapPath = out.file(name + "_map.json");
    res.map.save(mapPath.string());
    res.mapFile = mapPath.string();
    fillLearnRecord(res, spec, sim, name);
    writeSummary(spec, res.run, out);
    return res;
}

}  // namespace hexafly
