#include "physics/recording/run_recorder.h"

#include <cmath>

#include "core/io/text_file.h"
#include "physics/arena_obstacles.h"
#include "physics/simulation.h"

namespace hexafly {

namespace {

std::vector<std::string> linkNames(const Simulation& sim) {
    std::vector<std::string> n;
    for (const LinkDescription& l : sim.robot().description().links)
        n.push_back(l.name);
    return n;
}

nlohmann::json arenaJson(const ArenaConfig& a) {
    return {{"size_mm", a.size},
            {"walls", a.walls},
            {"wall_height_mm", a.wallHeight},
            {"wall_thickness_mm", a.wallThickness},
            {"obstacles", obstaclesJson(a.obstacles)}};
}

}  // namespace

std::int64_t framesEverySteps(double dt, double rateHz) {
    if (!(rateHz > 0) || !(dt > 0))
        return 1;
    return std::max<std::int64_t>(1, std::llround(1.0 / (rateHz * dt)));
}

nlohmann::json recordingHeader(const Simulation& sim, nlohmann::json meta, std::int64_t everySteps) {
    const RobotDescription& d = sim.robot().description();
    meta["robot_file"] = d.file;
    meta["robot_urdf"] = readTextFile(d.file, "robot description");
    meta["arena"] = arenaJson(sim.config().arena);
    meta["sensors"] = {{"ray_angles_deg", sim.config().sensors.rayAnglesDeg},
                       {"ray_length_mm", sim.config().sensors.rayLength},
                       {"ray_origin_forward_mm", sim.config().sensors.rayOriginForward}};
    meta["dt_s"] = sim.config().world.dt;
    meta["body_length_mm"] = sim.snapshot().bodyLengthMm;
    meta["step_period_s"] = sim.config().controller.stepPeriodS;
    meta["frame_every_steps"] = everySteps;
    return meta;
}

RunRecorder::RunRecorder(const std::filesystem::path& file, const Simulation& sim, nlohmann::json meta, double rateHz,
                         PartFile::Open how)
    : m_layout(linkNames(sim), sim.snapshot().rayDistance.size()),
      m_writer(file, recordingHeader(sim, std::move(meta), framesEverySteps(sim.config().world.dt, rateHz)),
               m_layout.channels(), how, m_layout.quanta()),
      m_every(framesEverySteps(sim.config().world.dt, rateHz)) {}

void RunRecorder::step(const Simulation& sim, const SimSample& sample) {
    const SimSnapshot& s = sim.snapshot();
    if (sample.vRef != m_lastRef) {
        m_writer.event({{"t", s.time}, {"kind", "segment"}, {"v_ref", sample.vRef}});
        m_lastRef = sample.vRef;
    }
    if (sample.turning != 0 && m_lastTurning == 0)
        m_writer.event({{"t", s.time}, {"kind", "reflex"}, {"side", sample.turning}});
    m_lastTurning = sample.turning;
    if (!s.upright && m_wasUpright)
        m_writer.event({{"t", s.time}, {"kind", "fall"}});
    m_wasUpright = s.upright;
    if (s.step % m_every == 0)
        m_writer.frame(m_layout.encode(s, sample, m_iterations));
}

void RunRecorder::iteration(const LearnSample& s) {
    ++m_iterations;
    const LearnIteration& it = s.it;
    nlohmann::json e = {
        {"t", it.tS},          {"kind", "iteration"}, {"index", it.index},   {"speed_bl_s", it.speedBlS},
        {"v_ref", it.refBlS},  {"error", it.error},   {"reward", it.reward}, {"drf", it.drf},
        {"winner", it.winner}, {"dphi2", it.dphi2},   {"dphi3", it.dphi3},   {"improved", it.improved},
        {"w_in", s.wIn},       {"w_out2", s.wOut2},   {"w_out3", s.wOut3}};
    if (s.tileRows > 0)  // (written only for a tiled map: other recordings stay as they were)
        e["tiles"] = {s.tileRows, s.tileCols};
    m_writer.event(e);
}

void RunRecorder::note(double t, const std::string& kind, const std::string& text) {
    m_writer.event({{"t", t}, {"kind", kind}, {"text", text}});
}

}  // namespace hexafly
