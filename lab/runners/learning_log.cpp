#include "lab/runners/learning_log.h"

#include <sstream>

#include "core/params/signals.h"
#include "lab/registry/registry.h"

namespace hexafly {

LearningLog::LearningLog(const ExperimentSpec& spec, OutputDir& out, const std::string& name, std::int64_t steps,
                         PartFile::Open how, const Simulation& sim)
    : m_traj(out.file(name + "_trajectory.csv"), how), m_profile(spec.referenceProfile()),
      m_sampleEvery(std::max<std::int64_t>(1, std::llround(spec.sampleDtS / spec.sim.world.dt))),
      m_windowStart(steps - std::llround(spec.steppingWindowS / spec.sim.world.dt)) {
    m_hist.steppingDt = spec.sim.world.dt;
    out.file(m_traj.partPath().filename().string());  // a failed run's abandon() removes it
    if (spec.recordHz > 0) {
        const auto file = out.file(name + ".hxrec");
        out.file(PartFile::partPathFor(file).filename().string());
        m_recording = std::make_unique<RunRecorder>(
            file, sim,
            nlohmann::json{{"experiment", name}, {"seed", spec.seed}, {"settings", nlohmann::json(settingsOf(spec))}},
            spec.recordHz, how);
    }
    if (how == PartFile::Open::Resume)
        return;
    CsvColumns c;
    for (const char* n :
         {"t", "x", "y", "z", "heading_deg", "roll_deg", "pitch_deg", "upright", "phi2", "phi3", "v_ref", "reflex"})
        c.add(n);
    m_pending = c.perLeg("LEG.contact").perLeg("LEG.stance_cmd").header();
}

void LearningLog::note(double t, const std::string& kind, const std::string& text) {
    if (m_recording)
        m_recording->note(t, kind, text);
}

void LearningLog::iteration(const Simulation& sim, const MotorMap& map, const LearnIteration& it) {
    if (m_recording)
        m_recording->iteration(learnSampleOf(it, map));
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

void LearningLog::step(std::int64_t i, const Simulation& sim, int reflexSide) {
    const SimSnapshot& s = sim.snapshot();
    if (m_recording)
        m_recording->step(sim, sampleOf(sim, m_profile.at(s.time), reflexSide));
    if (i > m_windowStart) {
        if (m_hist.steppingContact.empty())
            m_hist.steppingT0 = s.time;
        m_hist.steppingContact.push_back(s.footContact);
        m_hist.steppingCommanded.push_back(s.stanceCommanded);
    }
    if (i % m_sampleEvery != 0)
        return;
    std::ostringstream ts;
    ts.precision(9);
    const PhasePair p = sim.controller().phases();
    ts << s.time << ',' << s.body.xyz.x() << ',' << s.body.xyz.y() << ',' << s.body.xyz.z() << ',' << s.headingDeg
       << ',' << s.rollDeg << ',' << s.pitchDeg << ',' << (s.upright ? 1 : 0) << ',' << p.phi2 << ',' << p.phi3 << ','
       << m_profile.at(s.time) << ',' << reflexSide;
    for (bool c : s.footContact)
        ts << ',' << (c ? 1 : 0);
    for (bool c : s.stanceCommanded)
        ts << ',' << (c ? 1 : 0);
    ts << '\n';
    m_pending += ts.str();
}

void LearningLog::flush() {
    m_traj.append(m_pending);
    m_pending.clear();
    m_written = m_traj.flush();
}

LearnHistory LearningLog::finish() {
    flush();
    m_traj.commit();
    if (m_recording)
        m_recording->commit();
    return std::move(m_hist);
}

}  // namespace hexafly
