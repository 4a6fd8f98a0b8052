#include "lab/runners/walking_experiments.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>

#include "core/cnn/rotation.h"
#include "core/io/atomic_file.h"
#include "core/io/state_archive.h"
#include "core/params/param.h"
#include "core/params/signals.h"
#include "lab/registry/registry.h"
#include "lab/runners/blow_up_recovery.h"
#include "physics/body_measures.h"
#include "physics/recording/run_recorder.h"

namespace hexafly {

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

nlohmann::ordered_json derivedSummary(const Simulation& sim) {
    const SimulationConfig& c = sim.config();
    return {{"body_length_mm", sim.bodyLength()},
            {"stepper", c.world.stepper == Stepper::Exact ? "dWorldStep" : "dWorldQuickStep"},
            {"k", sim.controller().couplingGain()},
            {"k_min", sim.controller().bound().kMin}};
}

namespace {

std::string csvHeader(bool withGait) {
    CsvColumns c;
    if (withGait)
        c.add("gait");
    for (const char* n :
         {"t", "x", "y", "z", "heading_deg", "roll_deg", "pitch_deg", "com_x", "com_y", "stability_margin_mm"})
        c.add(n);
    c.perLeg("LEG.contact").perLeg("LEG.stance_cmd");
    for (const std::string& ch : jointChannelNames())
        c.add(ch);
    c.perLeg("LEG.foot_x").perLeg("LEG.foot_y").perLeg("LEG.foot_z");
    return c.header();
}

void writeCsvRow(std::ostream& os, const SimSnapshot& s, const char* gait) {
    if (gait)
        os << gait << ',';
    os << s.time << ',' << s.body.xyz.x() << ',' << s.body.xyz.y() << ',' << s.body.xyz.z() << ',' << s.headingDeg
       << ',' << s.rollDeg << ',' << s.pitchDeg << ',' << s.centreOfMass.x() << ',' << s.centreOfMass.y() << ','
       << s.stabilityMarginMm;
    for (bool c : s.footContact)
        os << ',' << (c ? 1 : 0);
    for (bool c : s.stanceCommanded)
        os << ',' << (c ? 1 : 0);
    for (double q : s.jointAngleDeg)
        os << ',' << q;
    std::array<Eigen::Vector3d, kLegCount> inBody;
    for (int j = 0; j < kLegCount; ++j)
        inBody[j] = s.body.rot.transpose() * (s.footPosition[j] - s.body.xyz);
    for (int axis = 0; axis < 3; ++axis)
        for (const Eigen::Vector3d& f : inBody)
            os << ',' << f(axis);
    os << '\n';
}

nlohmann::ordered_json legObject(const std::array<double, kLegCount>& v) {
    nlohmann::ordered_json j;
    for (LegId leg : kAllLegs)
        j[legName(leg)] = v[legIndex(leg)];
    return j;
}

// One gait from rest: settle one cycle, measure `cycles`. A blow-up propagates.
GaitMeasurement measureGait(const ExperimentSpec& spec, Gait gait, std::ostream& csv,
                            const std::function<void(double, double)>& tick) {
    SimulationConfig sc = spec.sim;
    sc.controller.phases = gaitPhases(gait);
    Simulation sim(sc, spec.seed);
    const double period = sim.controller().stepPeriod(), dt = sc.world.dt;
    const auto sampleEvery = std::max<std::int64_t>(1, std::llround(spec.sampleDtS / dt));
    const std::int64_t settle = std::llround(period / dt), total = settle + std::llround(spec.cycles * period / dt);
    GaitMeasurement m;
    TrajectoryHash hash;
    Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
    double heading0 = 0, t0 = 0, agree = 0;
    std::array<double, kLegCount> contactSteps{};
    std::array<Eigen::Vector3d, kLegCount> lastFoot{};
    std::array<bool, kLegCount> lastContact{};
    for (std::int64_t i = 1; i <= total; ++i) {
        sim.step();
        const SimSnapshot& s = sim.snapshot();
        hash.add(s);
        if (i % sampleEvery == 0)
            writeCsvRow(csv, s, gaitName(gait));
        if (i == settle) {
            p0 = s.body.xyz;
            heading0 = s.headingDeg;
            t0 = s.time;
        } else if (i > settle) {
            for (int j = 0; j < kLegCount; ++j) {
                contactSteps[j] += s.footContact[j] ? 1 : 0;
                agree += s.footContact[j] == s.stanceCommanded[j] ? 1 : 0;
                if (s.footContact[j] && lastContact[j])  // a foot on the ground that moved slid
                    (s.footHeld[j] ? m.slipHeldMm : m.slipReleasedMm) +=
                        (s.footPosition[j] - lastFoot[j]).head<2>().norm();
            }
            m.upright = m.upright && s.upright;
            m.minMarginMm = std::min(m.minMarginMm, s.stabilityMarginMm);
            m.meanMarginMm += s.stabilityMarginMm / double(total - settle);
            m.maxAbsPitchDeg = std::max(m.maxAbsPitchDeg, std::fabs(s.pitchDeg));
            m.maxAbsRollDeg = std::max(m.maxAbsRollDeg, std::fabs(s.rollDeg));
        }
        for (int j = 0; j < kLegCount; ++j) {
            lastFoot[j] = s.footPosition[j];
            lastContact[j] = s.footContact[j];
        }
        if (tick && i % 50 == 0)
            tick(double(i) / double(total), s.time);
    }
    const SimSnapshot& s = sim.snapshot();
    m.speedBlS = planarSpeedBlS(p0, s.body.xyz, s.time - t0, sim.bodyLength());
    for (int j = 0; j < kLegCount; ++j)
        m.dutyFactor[j] = contactSteps[j] / double(total - settle);
    m.stanceAgreement = agree / double(kLegCount * (total - settle));
    m.slipHeldMm /= spec.cycles;
    m.slipReleasedMm /= spec.cycles;
    m.headingChangeDeg = wrapDeg180(s.headingDeg - heading0);
    m.trajectoryHash = hash.hex();
    return m;
}

nlohmann::ordered_json gaitJson(const GaitMeasurement& m, Gait gait) {
    const PhasePair p = gaitPhases(gait);
    return {{"phases_deg", {{"phi2", p.phi2}, {"phi3", p.phi3}}},
            {"speed_bl_s", m.speedBlS},
            {"duty_factor", legObject(m.dutyFactor)},
            {"stance_agreement", m.stanceAgreement},
            {"upright", m.upright},
            {"heading_change_deg", m.headingChangeDeg},
            {"max_abs_pitch_deg", m.maxAbsPitchDeg},
            {"max_abs_roll_deg", m.maxAbsRollDeg},
            {"stability_margin_min_mm", m.minMarginMm},
            {"stability_margin_mean_mm", m.meanMarginMm},
            {"slip_held_mm_per_cycle", m.slipHeldMm},
            {"slip_released_mm_per_cycle", m.slipReleasedMm},
            {"trajectory_hash", m.trajectoryHash}};
}

void gaitMetrics(RunSummary& r, const GaitMeasurement& m, const std::string& g) {
    const auto& d = m.dutyFactor;
    double mean = 0;
    for (double v : d)
        mean += v / kLegCount;
    r.metric(g + ".speed_bl_s", m.speedBlS);
    r.metric(g + ".duty_factor", mean);
    r.metric(g + ".duty_front", 0.5 * (d[legIndex(LegId::L1)] + d[legIndex(LegId::R1)]));
    r.metric(g + ".duty_middle", 0.5 * (d[legIndex(LegId::L2)] + d[legIndex(LegId::R2)]));
    r.metric(g + ".duty_hind", 0.5 * (d[legIndex(LegId::L3)] + d[legIndex(LegId::R3)]));
    r.metric(g + ".stance_agreement", m.stanceAgreement);
    r.metric(g + ".stability_margin_min_mm", m.minMarginMm);
    r.metric(g + ".stability_margin_mean_mm", m.meanMarginMm);
    r.metric(g + ".slip_held_mm_per_cycle", m.slipHeldMm);
    r.metric(g + ".slip_released_mm_per_cycle", m.slipReleasedMm);
    r.metric(g + ".upright", m.upright ? 1 : 0);
}

}  // namespace

GaitsResult runGaitsExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress) {
    validateSimulationConfig(spec.sim);
    spec.validate();
    AtomicFileWriter csv(out.file("gaits.csv"));
    csv.stream().precision(9);
    csv.stream() << csvHeader(true);
    GaitsResult result;
    RunSummary& r = result.run;
    const auto wall0 = steadyNowNs();
    nlohmann::ordered_json gaitsJ = nlohmann::ordered_json::object();
    int gi = 0;
    bool upright = true;
    for (; gi < 3 && !r.blewUp; ++gi) {
        const Gait gait = static_cast<Gait>(gi);
        double lastT = 0;
        auto tick = [&](double f, double t) {
            lastT = t;
            if (progress)
                progress((gi + f) / 3.0, r.simTimeS + t);
        };
        try {
            result.gaits[gi] = measureGait(spec, gait, csv.stream(), tick);
        } catch (const SimulationBlowUp& e) {
            r.markBlowUp(e, lastT);
            break;
        }
        r.simTimeS += (spec.cycles + 1) * spec.sim.controller.stepPeriodS;
        gaitsJ[gaitName(gait)] = gaitJson(result.gaits[gi], gait);
        upright = upright && result.gaits[gi].upright;
    }
    csv.commit();
    r.wallTimeS = secondsSince(wall0);
    GaitMeasurement unmeasured;  // the gaits a blow-up left out
    unmeasured.speedBlS = unmeasured.stanceAgreement = std::nan("");
    unmeasured.dutyFactor.fill(std::nan(""));
    unmeasured.upright = false;
    unmeasured.minMarginMm = unmeasured.meanMarginMm = std::nan("");
    unmeasured.slipHeldMm = unmeasured.slipReleasedMm = std::nan("");
    for (int k = 0; k < 3; ++k)
        gaitMetrics(r, k < gi ? result.gaits[k] : unmeasured, gaitName(Gait(k)));
    r.metric("upright", upright && !r.blewUp ? 1 : 0);
    const auto& g = result.gaits;
    r.results["gaits"] = gaitsJ;
    r.results["speed_order"] =
        g[0].speedBlS < g[1].speedBlS && g[1].speedBlS < g[2].speedBlS ? "G1 < G2 < G3" : "not G1 < G2 < G3";
    r.results["paper_speeds_bl_s"] = {{"G1", 0.60}, {"G2", 0.73}, {"G3", 0.77}};
    r.results["files"] = {{"csv", "gaits.csv"}};
    writeSummary(spec, r, out);
    return result;
}

WalkResult runWalkExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress) {
    spec.validate();
    Simulation sim(spec.sim, spec.seed);
    const double dt = spec.sim.world.dt;
    AtomicFileWriter csv(out.file("walk.csv"));
    csv.stream().precision(9);
    csv.stream() << csvHeader(false);
    writeCsvRow(csv.stream(), sim.snapshot(), nullptr);

    WalkResult w;
    RunSummary& r = w.run;
    TrajectoryHash hash;
    const auto sampleEvery = std::max<std::int64_t>(1, std::llround(spec.sampleDtS / dt));
    const std::int64_t steps = std::llround(spec.durationS / dt);
    const std::int64_t settleSteps = std::min<std::int64_t>(steps, std::llround(sim.controller().stepPeriod() / dt));
    const Eigen::Vector3d start = sim.snapshot().body.xyz;
    Eigen::Vector3d p0 = start, prev = start;
    double t0 = 0, path = 0;
    const auto progressEvery = std::max<std::int64_t>(1, steps / 200);
    // Rollback: every spec.checkpointS the simulation and the walk's own tallies are kept;
    // CSV rows since wait in memory. A blow-up goes back there and replays with substeps.
    const std::int64_t every =
        spec.checkpointS > 0 ? std::max<std::int64_t>(1, std::llround(spec.checkpointS / dt)) : 0;
    struct Tallies {
        TrajectoryHash hash;
        double path = 0, t0 = 0;
        Eigen::Vector3d prev, p0;
        bool upright = true;
    };
    Tallies tal{hash, path, t0, prev, p0, w.upright}, saved = tal;
    std::string simSaved, recSaved, rows;
    std::unique_ptr<RunRecorder> rec;  // --record
    if (spec.recordHz > 0) {
        const auto file = out.file("walk.hxrec");
        out.file(PartFile::partPathFor(file).filename().string());
        rec = std::make_unique<RunRecorder>(
            file, sim, nlohmann::json{{"experiment", "walk"}, {"seed", spec.seed}, {"settings", settingsOf(spec)}},
            spec.recordHz, PartFile::Open::Fresh);
    }
    auto rollback = [&](const SimulationBlowUp& e) -> std::optional<std::string> {
        if (simSaved.empty() || sim.substeps() > 1)
            return std::nullopt;
        StateReader in(simSaved);
        sim.loadState(in);
        tal = saved;
        rows.clear();
        if (rec) {
            StateReader recIn(recSaved);
            rec->state(recIn);
        }
        sim.setSubsteps(4, e.step + std::llround(1.0 / dt));
        return "rolled back to t = " + formatExact(sim.time()) + " s and replayed with 4 physics substeps per step";
    };
    const auto wall0 = steadyNowNs();
    std::int64_t done = 0;  // the last step recorded
    while (sim.stepCount() < steps) {
        const std::size_t recovered = r.recoveries.size();
        const auto outcome = stepRecovering(r, sim, done, rollback);
        for (std::size_t k = recovered; rec && k < r.recoveries.size(); ++k)
            rec->note(r.recoveries[k].timeS, "recovery", r.recoveries[k].reason + "; " + r.recoveries[k].action);
        if (outcome == RunStep::Stop)
            break;
        if (outcome == RunStep::Skip)
            continue;
        const std::int64_t i = done = sim.stepCount();
        const SimSnapshot& s = sim.snapshot();
        if (rec)
            rec->step(sim, sampleOf(sim, 0.0, 0));
        tal.hash.add(s);
        tal.path += (s.body.xyz - tal.prev).head<2>().norm();
        tal.prev = s.body.xyz;
        tal.upright = tal.upright && s.upright;
        if (i == settleSteps) {
            tal.p0 = s.body.xyz;
            tal.t0 = s.time;
        }
        if (i % sampleEvery == 0) {
            std::ostringstream row;
            row.precision(9);
            writeCsvRow(row, s, nullptr);
            rows += row.str();
        }
        if (every && i % every == 0) {
            csv.stream() << rows;
            rows.clear();
            StateWriter state;
            sim.saveState(state);
            simSaved = state.data();
            saved = tal;
            if (rec) {
                StateWriter recOut;
                rec->state(recOut);
                recSaved = recOut.data();
            }
        }
        if (progress && i % progressEvery == 0)
            progress(double(i) / double(steps), s.time);
    }
    csv.stream() << rows;
    if (rec)
        rec->commit();
    hash = tal.hash;
    path = tal.path;
    t0 = tal.t0;
    p0 = tal.p0;
    w.upright = tal.upright;
    r.wallTimeS = secondsSince(wall0);
    setRunCosts(r, sim.profile(), {}, spec.sim.world.dt);  // (the rest: hash, CSV rows, recording)
    csv.commit();
    const SimSnapshot& s = sim.snapshot();
    const double bl = sim.bodyLength();
    r.simTimeS = s.time;
    w.distanceBl = (s.body.xyz - start).head<2>().norm() / bl;
    w.speedBlS = s.time > t0 ? planarSpeedBlS(p0, s.body.xyz, s.time - t0, bl) : 0.0;
    w.trajectoryHash = hash.hex();
    r.metric("speed_bl_s", w.speedBlS);
    r.metric("distance_bl", w.distanceBl);
    r.metric("upright", w.upright ? 1 : 0);
    auto& j = r.results;
    j["derived"] = derivedSummary(sim);
    j["phases_deg"] = {{"phi2", sim.controller().phases().phi2}, {"phi3", sim.controller().phases().phi3}};
    j["speed_bl_s"] = w.speedBlS;
    j["speed_window"] = "planar displacement from the end of the first stepping cycle to the end of the run";
    j["distance_bl"] = w.distanceBl;
    j["path_length_bl"] = path / bl;
    j["upright"] = w.upright;
    j["final_position_mm"] = {s.body.xyz.x(), s.body.xyz.y(), s.body.xyz.z()};
    j["final_heading_deg"] = s.headingDeg;
    j["steps"] = sim.stepCount();
    j["trajectory_hash"] = w.trajectoryHash;
    j["files"] = {{"csv", "walk.csv"}};
    if (rec)
        j["files"]["recording"] = "walk.hxrec";
    writeSummary(spec, r, out);
    return w;
}

}  // namespace hexafly
