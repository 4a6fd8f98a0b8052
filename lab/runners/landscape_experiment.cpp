#include "lab/runners/landscape_experiment.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/part_file.h"
#include "core/io/state_archive.h"
#include "core/io/text_file.h"
#include "core/params/param.h"
#include "core/params/signals.h"
#include "lab/parallel_for.h"
#include "lab/registry/registry.h"
#include "physics/body_measures.h"

namespace hexafly {

void writeLandscapeShardFile(const ExperimentSpec& spec, const Shard& shard, const std::filesystem::path& dir) {
    nlohmann::ordered_json s{{"format", "hexafly-shard"}, {"version", 1},         {"what", "landscape"},
                             {"index", shard.index},      {"count", shard.count}, {"settings", settingsOf(spec)}};
    writeFileAtomically(dir / "shard.json", jsonText(s, 2) + "\n");
}

LandscapePoint measureLandscapePoint(const SimulationConfig& simCfg, const PhasePair& p, std::uint64_t seed) {
    SimulationConfig c = simCfg;
    c.controller.phases = p;
    Simulation sim(c, seed);
    const double period = sim.controller().stepPeriod();
    LandscapePoint pt{p.phi2, p.phi3, 0.0, true, false};
    try {
        while (sim.time() < period - 1e-9) {
            sim.step();
            pt.upright = pt.upright && sim.snapshot().upright;
        }
        const Eigen::Vector3d p0 = sim.snapshot().body.xyz;
        while (sim.time() < 3 * period - 1e-9) {
            sim.step();
            pt.upright = pt.upright && sim.snapshot().upright;
        }
        pt.speedBlS = planarSpeedBlS(p0, sim.snapshot().body.xyz, 2 * period, sim.bodyLength());
    } catch (const SimulationBlowUp&) {
        pt.upright = false;
        pt.blewUp = true;
        pt.speedBlS = std::nan("");
    }
    return pt;
}

void writeLandscapeCsv(const std::vector<LandscapePoint>& points, const std::filesystem::path& file) {
    AtomicFileWriter csv(file);
    csv.stream() << CsvColumns().add("phi2").add("phi3").add("speed_bl_s").add("upright").header();
    // Shortest texts that read back exactly: merged shards give the same statistics.
    for (const LandscapePoint& p : points)
        csv.stream() << formatExact(p.phi2) << ',' << formatExact(p.phi3) << ',' << formatExact(p.speedBlS) << ','
                     << (p.upright ? 1 : 0) << '\n';
    csv.commit();
}

void summariseLandscape(LandscapeResult& r, double stepDeg) {
    double best = -1, worst = 1e9, sum = 0;
    int fell = 0, blew = 0, upright = 0;
    for (const LandscapePoint& p : r.points) {
        if (p.upright && std::isfinite(p.speedBlS)) {  // a fallen point's speed is not its gait's
            best = std::max(best, p.speedBlS);
            worst = std::min(worst, p.speedBlS);
            sum += p.speedBlS;
            ++upright;
        }
        fell += p.upright ? 0 : 1;
        blew += p.blewUp ? 1 : 0;
    }
    const double nan = std::nan("");
    r.run.metrics.clear();
    r.run.metric("points_fallen", fell);
    r.run.metric("min_speed_bl_s", upright ? worst : nan);
    r.run.metric("max_speed_bl_s", upright ? best : nan);
    r.run.metric("mean_speed_bl_s", upright ? sum / upright : nan);
    auto& j = r.run.results;
    j["step_deg"] = stepDeg;
    j["points"] = r.points.size();
    j["max_speed_bl_s"] = upright ? nlohmann::ordered_json(best) : nullptr;
    j["min_speed_bl_s"] = upright ? nlohmann::ordered_json(worst) : nullptr;
    j["points_fallen"] = fell;
    j["points_blew_up"] = blew;
    j["files"] = {{"csv", "landscape.csv"}};
}

namespace {
// The points measured so far, "index,speed,upright,blew_up" per line (exact texts). A line
// a kill cut short is dropped (and cut off the file).
std::map<std::size_t, LandscapePoint> readMeasuredPoints(PartFile& part, std::size_t points, const Shard& shard) {
    const std::string file = part.partPath().string();
    const std::string text = readTextFileOr<CheckpointError>(file, "landscape points");
    std::map<std::size_t, LandscapePoint> out;
    std::size_t pos = 0;
    for (std::size_t end; (end = text.find('\n', pos)) != std::string::npos; pos = end + 1) {
        const std::string l = text.substr(pos, end - pos);
        std::istringstream line(l);
        std::size_t k = 0;
        std::string speed;
        int upright = 0, blew = 0;
        char c1 = 0, c3 = 0;
        LandscapePoint p;
        try {
            if (!(line >> k >> c1) || c1 != ',' || !std::getline(line, speed, ',') ||
                !(line >> upright >> c3 >> blew) || c3 != ',' || k >= points || !shard.owns(k))
                throw std::invalid_argument("fields");
            p.speedBlS = speed == "nan" ? std::nan("") : std::stod(speed);
        } catch (const std::exception&) {
            throw CheckpointError(file + ": not a line of measured points: " + l.substr(0, 80));
        }
        p.upright = upright != 0;
        p.blewUp = blew != 0;
        out[k] = p;
    }
    part.truncate(pos);
    return out;
}
}  // namespace

LandscapeResult runLandscapeExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress,
                                       int threads, const Shard& shard, bool resume) {
    spec.validate();
    if (threads < 1 || threads > 64)
        throw std::invalid_argument("threads must be in [1, 64]");
    validateSimulationConfig(spec.sim);
    LandscapeResult r;
    r.n = int(std::lround(360.0 / spec.landscapeStepDeg));
    std::vector<std::size_t> mine;
    for (std::size_t k = 0; k < std::size_t(r.n) * std::size_t(r.n); ++k)
        if (shard.owns(k))
            mine.push_back(k);
    r.points.resize(mine.size());
    const auto phasesOf = [&](std::size_t k) {
        return PhasePair{double(k / r.n) * spec.landscapeStepDeg, double(k % r.n) * spec.landscapeStepDeg};
    };
    PartFile measured(out.path() / "landscape_points.csv",
                      resume && std::filesystem::exists(PartFile::partPathFor(out.path() / "landscape_points.csv"))
                          ? PartFile::Open::Resume
                          : PartFile::Open::Fresh);
    out.file(measured.partPath().filename().string());  // a failed run's abandon() removes it
    std::vector<std::size_t> todo;
    const auto before = readMeasuredPoints(measured, std::size_t(r.n) * std::size_t(r.n), shard);
    for (std::size_t i = 0; i < mine.size(); ++i) {
        if (const auto it = before.find(mine[i]); it != before.end()) {
            r.points[i] = it->second;
            r.points[i].phi2 = phasesOf(mine[i]).phi2;
            r.points[i].phi3 = phasesOf(mine[i]).phi3;
        } else {
            todo.push_back(i);
        }
    }
    std::atomic<int> done{int(mine.size() - todo.size())};
    std::mutex lock;
    const auto wall0 = steadyNowNs();
    parallelFor(todo.size(), threads, [&](std::size_t n) {
        const std::size_t i = todo[n];
        r.points[i] = measureLandscapePoint(spec.sim, phasesOf(mine[i]), spec.seed);
        const LandscapePoint& pt = r.points[i];
        const int d = ++done;
        std::lock_guard<std::mutex> g(lock);
        measured.append(std::to_string(mine[i]) + "," + formatExact(pt.speedBlS) + "," + (pt.upright ? "1" : "0") +
                        "," + (pt.blewUp ? "1" : "0") + "\n");
        measured.flush();
        if (progress)
            progress(double(d) / double(mine.size()), 0.0);
    });
    r.run.wallTimeS = secondsSince(wall0);
    r.run.simTimeS = double(mine.size()) * 3 * spec.sim.controller.stepPeriodS;
    writeLandscapeCsv(r.points, out.file("landscape.csv"));
    summariseLandscape(r, spec.landscapeStepDeg);
    writeSummary(spec, r.run, out);
    if (!shard.whole())
        writeLandscapeShardFile(spec, shard, out.path());
    std::error_code ec;
    std::filesystem::remove(measured.partPath(), ec);
    return r;
}

}  // namespace hexafly
