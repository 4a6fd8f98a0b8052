#include "experiments/walking_experiments.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "cnn/rotation.h"
#include "io/atomic_file.h"

namespace hexafly {

std::string defaultRobotFile() {
    if (const char* env = std::getenv("HEXAFLY_RESOURCES"))
        return std::string(env) + "/robots/drosophila.urdf";
    return std::string(HEXAFLY_RESOURCE_DIR) + "/robots/drosophila.urdf";
}

SimulationConfig defaultSimulationConfig() {
    SimulationConfig c;
    c.robotFile = defaultRobotFile();
    // Long headless walks run on an open floor: obstacle avoidance is not part of them.
    c.arena.walls = false;
    c.arena.size = 10000.0;
    return c;
}

void TrajectoryHash::add(const SimSnapshot& s) {
    auto mix = [&](double v) {
        unsigned char b[sizeof(double)];
        std::memcpy(b, &v, sizeof v);
        for (unsigned char c : b) {
            m_hash ^= c;
            m_hash *= 1099511628211ull;
        }
    };
    for (int i = 0; i < 3; ++i)
        mix(s.body.xyz(i));
    for (int i = 0; i < 9; ++i)
        mix(s.body.rot(i / 3, i % 3));
    for (double q : s.jointAngleDeg)
        mix(q);
}

std::string TrajectoryHash::hex() const {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(m_hash));
    return buf;
}

namespace {

void writeCsvHeader(std::ostream& os, bool withGait) {
    if (withGait)
        os << "gait,";
    os << "t,x,y,z,heading_deg,roll_deg,pitch_deg";
    for (LegId leg : kAllLegs)
        os << ',' << legName(leg) << ".contact";
    for (LegId leg : kAllLegs)
        os << ',' << legName(leg) << ".stance_cmd";
    for (const std::string& ch : jointChannelNames())
        os << ',' << ch;
    os << '\n';
}

void writeCsvRow(std::ostream& os, const SimSnapshot& s, const char* gait) {
    if (gait)
        os << gait << ',';
    os << s.time << ',' << s.body.xyz.x() << ',' << s.body.xyz.y() << ',' << s.body.xyz.z() << ',' << s.headingDeg
       << ',' << s.rollDeg << ',' << s.pitchDeg;
    for (bool c : s.footContact)
        os << ',' << (c ? 1 : 0);
    for (bool c : s.stanceCommanded)
        os << ',' << (c ? 1 : 0);
    for (double q : s.jointAngleDeg)
        os << ',' << q;
    os << '\n';
}

nlohmann::ordered_json legObject(const std::array<double, kLegCount>& v) {
    nlohmann::ordered_json j;
    for (LegId leg : kAllLegs)
        j[legName(leg)] = v[legIndex(leg)];
    return j;
}

void addTiming(nlohmann::ordered_json& j, double simTime, double wall) {
    j["sim_time_s"] = simTime;
    j["wall_time_s"] = wall;
    if (wall > 0)
        j["real_time_factor"] = simTime / wall;
    else
        j["real_time_factor"] = nullptr;
}

nlohmann::ordered_json simulationSettings(const Simulation& sim) {
    const SimulationConfig& c = sim.config();
    nlohmann::ordered_json j;
    j["robot_file"] = c.robotFile;
    j["body_length_mm"] = sim.bodyLength();
    j["dt_s"] = c.world.dt;
    j["stepper"] = c.world.stepper == Stepper::Exact ? "dWorldStep" : "dWorldQuickStep";
    j["step_period_s"] = sim.controller().stepPeriod();
    j["k"] = sim.controller().couplingGain();
    j["k_min"] = sim.controller().bound().kMin;
    j["friction"] = c.world.contact.friction;
    j["adhesion_nN"] = c.world.adhesion.enabled ? c.world.adhesion.force : 0.0;
    j["arena"] = c.arena.walls ? nlohmann::ordered_json{{"size_mm", c.arena.size}, {"walls", true}}
                               : nlohmann::ordered_json{{"walls", false}};
    return j;
}

}  // namespace

GaitsResult runGaitsExperiment(const GaitsExperimentConfig& cfg, OutputDir& out, const ProgressFn& progress) {
    if (cfg.cycles < 1 || cfg.cycles > 100000)
        throw std::invalid_argument("cycles must be in [1, 100000]");
    validateSimulationConfig(cfg.sim);
    AtomicFileWriter csv(out.file("gaits.csv"));
    csv.stream().precision(9);
    writeCsvHeader(csv.stream(), true);

    GaitsResult result;
    nlohmann::ordered_json summary, gaitsJ;
    summary["experiment"] = "gaits";
    summary["seed"] = cfg.seed;
    summary["cycles"] = cfg.cycles;
    double simTotal = 0;
    const auto wall0 = std::chrono::steady_clock::now();
    std::string hashes;
    for (int gi = 0; gi < 3; ++gi) {
        const Gait gait = static_cast<Gait>(gi);
        SimulationConfig sc = cfg.sim;
        sc.controller.phases = gaitPhases(gait);
        Simulation sim(sc, cfg.seed);
        const double period = sim.controller().stepPeriod();
        const auto sampleEvery = std::max<std::int64_t>(1, std::llround(cfg.sampleDtS / sc.world.dt));
        const std::int64_t settleSteps = std::llround(period / sc.world.dt);
        const std::int64_t measureSteps = std::llround(cfg.cycles * period / sc.world.dt);
        GaitMeasurement m;
        TrajectoryHash hash;
        Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
        double heading0 = 0, t0 = 0;
        std::array<double, kLegCount> contactSteps{};
        double agree = 0;
        for (std::int64_t i = 1; i <= settleSteps + measureSteps; ++i) {
            sim.step();
            const SimSnapshot& s = sim.snapshot();
            hash.add(s);
            if (i % sampleEvery == 0)
                writeCsvRow(csv.stream(), s, gaitName(gait));
            if (i == settleSteps) {
                p0 = s.body.xyz;
                heading0 = s.headingDeg;
                t0 = s.time;
            } else if (i > settleSteps) {
                for (int j = 0; j < kLegCount; ++j) {
                    contactSteps[j] += s.footContact[j] ? 1 : 0;
                    agree += s.footContact[j] == s.stanceCommanded[j] ? 1 : 0;
                }
                m.upright = m.upright && s.upright;
                m.maxAbsPitchDeg = std::max(m.maxAbsPitchDeg, std::fabs(s.pitchDeg));
                m.maxAbsRollDeg = std::max(m.maxAbsRollDeg, std::fabs(s.rollDeg));
            }
            if (progress && i % 50 == 0)
                progress((gi + double(i) / double(settleSteps + measureSteps)) / 3.0, simTotal + s.time);
        }
        const SimSnapshot& s = sim.snapshot();
        m.speedBlS = (s.body.xyz - p0).head<2>().norm() / (s.time - t0) / sim.bodyLength();
        for (int j = 0; j < kLegCount; ++j)
            m.dutyFactor[j] = contactSteps[j] / double(measureSteps);
        m.stanceAgreement = agree / double(kLegCount * measureSteps);
        m.headingChangeDeg = wrapDeg180(s.headingDeg - heading0);
        simTotal += s.time;
        result.gaits[gi] = m;

        nlohmann::ordered_json g;
        g["phases_deg"] = {{"phi2", sc.controller.phases.phi2}, {"phi3", sc.controller.phases.phi3}};
        g["speed_bl_s"] = m.speedBlS;
        g["duty_factor"] = legObject(m.dutyFactor);
        g["stance_agreement"] = m.stanceAgreement;
        g["upright"] = m.upright;
        g["heading_change_deg"] = m.headingChangeDeg;
        g["max_abs_pitch_deg"] = m.maxAbsPitchDeg;
        g["max_abs_roll_deg"] = m.maxAbsRollDeg;
        g["trajectory_hash"] = hash.hex();
        gaitsJ[gaitName(gait)] = g;
        if (gi == 2)
            summary["settings"] = simulationSettings(sim);
    }
    csv.commit();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    addTiming(summary, simTotal, wall);
    summary["gaits"] = gaitsJ;
    const auto& g = result.gaits;
    summary["speed_order"] = g[0].speedBlS < g[1].speedBlS && g[1].speedBlS < g[2].speedBlS ? "G1 < G2 < G3"
                                                                                              : "not G1 < G2 < G3";
    summary["paper_speeds_bl_s"] = {{"G1", 0.60}, {"G2", 0.73}, {"G3", 0.77}};
    summary["files"] = {{"csv", "gaits.csv"}};
    const auto path = out.file("summary.json");
    writeFileAtomically(path, summary.dump(2) + "\n");
    result.summaryFile = path.string();
    return result;
}

WalkResult runWalkExperiment(const WalkExperimentConfig& cfg, OutputDir& out, const ProgressFn& progress) {
    if (!std::isfinite(cfg.durationS) || cfg.durationS <= 0)
        throw std::invalid_argument("duration must be a finite number of seconds > 0");
    Simulation sim(cfg.sim, cfg.seed);
    const double dt = cfg.sim.world.dt;
    AtomicFileWriter csv(out.file("walk.csv"));
    csv.stream().precision(9);
    writeCsvHeader(csv.stream(), false);
    writeCsvRow(csv.stream(), sim.snapshot(), nullptr);

    WalkResult r;
    TrajectoryHash hash;
    const auto sampleEvery = std::max<std::int64_t>(1, std::llround(cfg.sampleDtS / dt));
    const std::int64_t steps = std::llround(cfg.durationS / dt);
    const std::int64_t settleSteps = std::min<std::int64_t>(steps, std::llround(sim.controller().stepPeriod() / dt));
    const Eigen::Vector3d start = sim.snapshot().body.xyz;
    Eigen::Vector3d p0 = start, prev = start;
    double t0 = 0, path = 0;
    const auto progressEvery = std::max<std::int64_t>(1, steps / 200);
    const auto wall0 = std::chrono::steady_clock::now();
    try {
        for (std::int64_t i = 1; i <= steps; ++i) {
            sim.step();
            const SimSnapshot& s = sim.snapshot();
            hash.add(s);
            path += (s.body.xyz - prev).head<2>().norm();
            prev = s.body.xyz;
            r.upright = r.upright && s.upright;
            if (i == settleSteps) {
                p0 = s.body.xyz;
                t0 = s.time;
            }
            if (i % sampleEvery == 0)
                writeCsvRow(csv.stream(), s, nullptr);
            if (progress && i % progressEvery == 0)
                progress(double(i) / double(steps), s.time);
        }
    } catch (const SimulationBlowUp& e) {
        r.blewUp = true;
        r.message = e.what();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    csv.commit();
    const SimSnapshot& s = sim.snapshot();
    const double bl = sim.bodyLength();
    r.distanceBl = (s.body.xyz - start).head<2>().norm() / bl;
    r.speedBlS = s.time > t0 ? (s.body.xyz - p0).head<2>().norm() / (s.time - t0) / bl : 0.0;

    nlohmann::ordered_json j;
    j["experiment"] = "walk";
    j["status"] = r.blewUp ? "blew_up" : "ok";
    if (r.blewUp) {
        j["blow_up_step"] = sim.stepCount();
        j["message"] = r.message;
    }
    j["seed"] = cfg.seed;
    addTiming(j, s.time, wall);
    if (cfg.gait)
        j["gait"] = gaitName(*cfg.gait);
    j["phases_deg"] = {{"phi2", sim.controller().phases().phi2}, {"phi3", sim.controller().phases().phi3}};
    j["speed_bl_s"] = r.speedBlS;
    j["speed_window"] = "planar displacement from the end of the first stepping cycle to the end of the run";
    j["distance_bl"] = r.distanceBl;
    j["path_length_bl"] = path / bl;
    j["upright"] = r.upright;
    j["final_position_mm"] = {s.body.xyz.x(), s.body.xyz.y(), s.body.xyz.z()};
    j["final_heading_deg"] = s.headingDeg;
    j["steps"] = sim.stepCount();
    j["trajectory_hash"] = hash.hex();
    j["settings"] = simulationSettings(sim);
    j["files"] = {{"csv", "walk.csv"}};
    const auto path2 = out.file("summary.json");
    writeFileAtomically(path2, j.dump(2) + "\n");
    r.summaryFile = path2.string();
    return r;
}

}  // namespace hexafly
