#include "experiments/landscape_experiment.h"

#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "derived.h"
#include "experiments/merge_results.h"
#include "io/atomic_file.h"
#include "params/param.h"
#include "params/signals.h"

namespace hexafly {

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

LandscapeResult runLandscapeExperiment(const ExperimentSpec& spec, OutputDir& out, const ProgressFn& progress,
                                       int threads, const Shard& shard) {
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
    std::atomic<std::size_t> next{0};
    std::atomic<int> done{0};
    std::mutex progressMutex;
    const auto wall0 = steadyNowNs();
    auto worker = [&]() {
        for (std::size_t i = next++; i < mine.size(); i = next++) {
            const std::size_t k = mine[i];
            const PhasePair p{double(k / r.n) * spec.landscapeStepDeg, double(k % r.n) * spec.landscapeStepDeg};
            r.points[i] = measureLandscapePoint(spec.sim, p, spec.seed);
            const int d = ++done;
            if (progress) {
                std::lock_guard<std::mutex> lock(progressMutex);
                progress(double(d) / double(mine.size()), 0.0);
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(worker);
    worker();
    for (auto& t : pool)
        t.join();
    r.run.wallTimeS = secondsSince(wall0);
    r.run.simTimeS = double(mine.size()) * 3 * spec.sim.controller.stepPeriodS;
    writeLandscapeCsv(r.points, out.file("landscape.csv"));
    summariseLandscape(r, spec.landscapeStepDeg);
    writeSummary(spec, r.run, out);
    if (!shard.whole())
        writeLandscapeShardFile(spec, shard, out.path());
    return r;
}

}  // namespace hexafly
