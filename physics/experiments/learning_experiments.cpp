#include "experiments/learning_experiments.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "experiments/learning_session.h"
#include "io/atomic_file.h"

namespace hexafly {

SimulationConfig LearnExperimentConfig::learningSimulationConfig() {
    SimulationConfig c = defaultSimulationConfig();
    c.arena.walls = true;
    c.arena.size = 60.0;
    return c;
}

PhaseBox LearnExperimentConfig::defaultPhaseBox() {
    // Around G1, where the measured landscape (landscape.csv, 15-degree grid) falls monotonically
    // from ~0.85 to ~0.4 BL/s with phi3 and holds no fall point; G2's neighbourhood, where the
    // robot falls, lies outside. Measured in README "Speed learning".
    PhaseBox b;
    b.enabled = true;
    b.phi2 = {225.0, 345.0};
    b.phi3 = {135.0, 285.0};
    return b;
}


LearnResult runLearnExperiment(const LearnExperimentConfig& cfg, OutputDir& out, const ProgressFn& progress) {
    if (!std::isfinite(cfg.durationS) || cfg.durationS <= 0)
        throw std::invalid_argument("duration must be a finite number of seconds > 0");
    for (double v : cfg.profile.speedsBlS)
        if (!std::isfinite(v) || v <= 0 || v > 5)
            throw std::invalid_argument("reference speeds must be in (0, 5] BL/s");
    Simulation sim(cfg.sim, cfg.seed);
    MotorMap initial = cfg.mapFile ? MotorMap::load(*cfg.mapFile) : MotorMap(cfg.map, cfg.seed ^ 0x9e3779b97f4a7c15ull);
    initial.setFrozen(cfg.frozen);
    LearningSession session(sim, std::move(initial), cfg.profile, cfg.avoidance, cfg.rightingDelayS);
    session.setPhaseBox(cfg.phaseBox);
    const MotorMap& map = session.map();
    const SpeedLearner& learner = session.learner();

    const std::string name = cfg.experiment;
    AtomicFileWriter traj(out.file(name + "_trajectory.csv"));
    std::ostream& ts = traj.stream();
    ts.precision(9);
    ts << "t,x,y,z,heading_deg,roll_deg,pitch_deg,upright,phi2,phi3,v_ref,reflex";
    for (LegId leg : kAllLegs)
        ts << ',' << legName(leg) << ".contact";
    for (LegId leg : kAllLegs)
        ts << ',' << legName(leg) << ".stance_cmd";
    ts << '\n';

    const double dt = cfg.sim.world.dt;
    const std::int64_t steps = std::llround(cfg.durationS / dt);
    const auto sampleEvery = std::max<std::int64_t>(1, std::llround(cfg.sampleDtS / dt));
    const auto progressEvery = std::max<std::int64_t>(1, steps / 200);
    LearnHistory hist;
    const std::int64_t windowStart = steps - std::llround(cfg.steppingWindowS / dt);
    hist.steppingDt = dt;
    std::vector<std::pair<double, PhasePair>> phaseLog;  // phases after each iteration
    const auto wall0 = std::chrono::steady_clock::now();
    std::optional<std::string> blowUp;
    for (std::int64_t i = 1; i <= steps; ++i) {
        try {
            sim.step();
        } catch (const SimulationBlowUp& e) {
            blowUp = e.what();
            break;
        }
        if (session.afterStep()) {
            phaseLog.emplace_back(sim.time(), sim.controller().phases());
            std::vector<double> wi, w2, w3;
            for (int n = 0; n < map.neurons(); ++n) {
                wi.push_back(map.wIn(n)(0));
                w2.push_back(map.wOut(n)(0));
                w3.push_back(map.wOut(n).size() > 1 ? map.wOut(n)(1) : 0.0);
            }
            hist.wIn.push_back(wi);
            hist.wOut2.push_back(w2);
            hist.wOut3.push_back(w3);
            hist.phi2.push_back(sim.controller().phases().phi2);
            hist.phi3.push_back(sim.controller().phases().phi3);
        }
        const SimSnapshot& s = sim.snapshot();
        const int side = session.turningSide();
        if (i > windowStart) {
            if (hist.steppingContact.empty())
                hist.steppingT0 = s.time;
            hist.steppingContact.push_back(s.footContact);
            hist.steppingCommanded.push_back(s.stanceCommanded);
        }
        if (i % sampleEvery == 0) {
            ts << s.time << ',' << s.body.xyz.x() << ',' << s.body.xyz.y() << ',' << s.body.xyz.z() << ','
               << s.headingDeg << ',' << s.rollDeg << ',' << s.pitchDeg << ',' << (s.upright ? 1 : 0) << ','
               << sim.controller().phases().phi2 << ',' << sim.controller().phases().phi3 << ','
               << cfg.profile.at(s.time) << ',' << side;
            for (bool c : s.footContact)
                ts << ',' << (c ? 1 : 0);
            for (bool c : s.stanceCommanded)
                ts << ',' << (c ? 1 : 0);
            ts << '\n';
        }
        if (progress && i % progressEvery == 0)
            progress(double(i) / double(steps), s.time);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    traj.commit();

    // Per-iteration log with the map's weights (Figs. 5.4-5.5: input and output weights over time).
    const auto& its = learner.iterations();
    AtomicFileWriter csv(out.file(name + ".csv"));
    std::ostream& os = csv.stream();
    os.precision(9);
    os << "iteration,t,speed_bl_s,v_ref,error,reward,drf,winner,dphi2,dphi3,improved,phi2,phi3\n";
    for (std::size_t k = 0; k < its.size(); ++k) {
        const LearnIteration& it = its[k];
        os << it.index << ',' << it.tS << ',' << it.speedBlS << ',' << it.refBlS << ',' << it.error << ','
           << it.reward << ',' << it.drf << ',' << it.winner << ',' << it.dphi2 << ',' << it.dphi3 << ','
           << (it.improved ? 1 : 0) << ',' << phaseLog[k].second.phi2 << ',' << phaseLog[k].second.phi3 << '\n';
    }
    csv.commit();

    LearnResult res;
    res.iterations = int(its.size());
    res.avoidanceEvents = session.reflex().events();
    res.reflexEscapes = session.reflex().escapes();
    res.wallTimeS = wall;
    res.rescues = session.rescues();
    res.falls = session.falls();
    res.discardedWindows = learner.discardedWindows();
    const std::size_t n = its.size();
    auto meanOver = [&](std::size_t count, auto f) {
        const std::size_t c = std::min(count, n);
        double sum = 0;
        for (std::size_t k = n - c; k < n; ++k)
            sum += f(its[k]);
        return c ? sum / double(c) : 0.0;
    };
    res.finalSpeedBlS = meanOver(5, [](const LearnIteration& it) { return it.speedBlS; });
    res.meanAbsErrorLast20 = meanOver(20, [](const LearnIteration& it) { return std::fabs(it.error); });

    // Reference segments (track): mean speed over each segment's last third, time to the band.
    for (std::size_t k = 0; k < cfg.profile.startsS.size(); ++k) {
        SegmentResult seg;
        seg.targetBlS = cfg.profile.speedsBlS[k];
        seg.startS = cfg.profile.startsS[k];
        seg.endS = k + 1 < cfg.profile.startsS.size() ? cfg.profile.startsS[k + 1] : cfg.durationS;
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
        res.segments.push_back(seg);
    }

    const auto mapPath = out.file(name + "_map.json");
    map.save(mapPath.string());
    res.mapFile = mapPath.string();

    nlohmann::ordered_json j;
    j["experiment"] = name;
    j["status"] = blowUp ? "blew_up" : "ok";
    if (blowUp) {
        j["blow_up_step"] = sim.stepCount();
        j["message"] = *blowUp;
    }
    j["seed"] = cfg.seed;
    j["sim_time_s"] = sim.time();
    j["wall_time_s"] = wall;
    j["real_time_factor"] = wall > 0 ? sim.time() / wall : 0.0;
    if (cfg.gait)
        j["start_gait"] = gaitName(*cfg.gait);
    j["learning"] = cfg.frozen ? "frozen" : "on";
    if (cfg.profile.speedsBlS.size() == 1)
        j["target_bl_s"] = cfg.profile.speedsBlS[0];
    j["iterations"] = res.iterations;
    j["final_speed_bl_s"] = res.finalSpeedBlS;
    j["mean_abs_error_last_20"] = res.meanAbsErrorLast20;
    j["within_band_0_05"] = std::fabs(res.finalSpeedBlS - cfg.profile.at(sim.time())) <= 0.05;
    j["avoidance_events"] = res.avoidanceEvents;
    j["reflex_escapes"] = res.reflexEscapes;
    j["rescues"] = res.rescues;
    j["discarded_windows"] = res.discardedWindows;
    j["falls"] = session.falls();
    j["final_phases_deg"] = {{"phi2", sim.controller().phases().phi2}, {"phi3", sim.controller().phases().phi3}};
    j["upright_at_end"] = sim.snapshot().upright;
    auto& segs = j["segments"] = nlohmann::ordered_json::array();
    for (const SegmentResult& s : res.segments) {
        nlohmann::ordered_json sj{{"target_bl_s", s.targetBlS}, {"start_s", s.startS}, {"end_s", s.endS}};
        if (std::isfinite(s.meanSpeedLastThirdBlS))
            sj["mean_speed_bl_s"] = s.meanSpeedLastThirdBlS;
        else
            sj["mean_speed_bl_s"] = nullptr;
        if (s.timeToBandS)
            sj["time_to_band_s"] = *s.timeToBandS;
        else
            sj["time_to_band_s"] = nullptr;
        segs.push_back(sj);
    }
    j["map_file"] = name + "_map.json";
    j["files"] = {{"iterations_csv", name + ".csv"}, {"trajectory_csv", name + "_trajectory.csv"}};
    const auto path = out.file("summary.json");
    writeFileAtomically(path, j.dump(2) + "\n");
    res.summaryFile = path.string();
    res.map = map;
    hist.iterations = its;
    res.history = std::move(hist);
    if (blowUp) {
        res.blewUp = true;
        res.message = *blowUp;
    }
    return res;
}

}  // namespace hexafly
