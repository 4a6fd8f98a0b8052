#include "experiments/landscape_experiment.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "io/atomic_file.h"

namespace hexafly {

LandscapePoint measureLandscapePoint(const SimulationConfig& simCfg, const PhasePair& p, std::uint64_t seed) {
    SimulationConfig c = simCfg;
    c.controller.phases = p;
    Simulation sim(c, seed);
    const double period = sim.controller().stepPeriod();
    LandscapePoint pt{p.phi2, p.phi3, 0.0, true};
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
        pt.speedBlS = (sim.snapshot().body.xyz - p0).head<2>().norm() / (2 * period) / sim.bodyLength();
    } catch (const SimulationBlowUp&) {
        pt.upright = false;
        pt.speedBlS = std::nan("");
    }
    return pt;
}

LandscapeResult runLandscapeExperiment(const LandscapeConfig& cfg, OutputDir& out, const ProgressFn& progress) {
    if (!(cfg.stepDeg > 0) || std::fabs(std::remainder(360.0, cfg.stepDeg)) > 1e-9)
        throw std::invalid_argument("landscape step must divide 360 degrees");
    if (cfg.threads < 1 || cfg.threads > 64)
        throw std::invalid_argument("threads must be in [1, 64]");
    validateSimulationConfig(cfg.sim);
    LandscapeResult r;
    r.n = int(std::lround(360.0 / cfg.stepDeg));
    r.points.resize(std::size_t(r.n) * r.n);
    std::atomic<int> next{0}, done{0};
    std::mutex progressMutex;
    const int total = r.n * r.n;
    const auto wall0 = std::chrono::steady_clock::now();
    auto worker = [&]() {
        for (int k = next++; k < total; k = next++) {
            const PhasePair p{(k / r.n) * cfg.stepDeg, (k % r.n) * cfg.stepDeg};
            r.points[k] = measureLandscapePoint(cfg.sim, p, cfg.seed);
            const int d = ++done;
            if (progress) {
                std::lock_guard<std::mutex> lock(progressMutex);
                progress(double(d) / total, 0.0);
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < cfg.threads; ++t)
        pool.emplace_back(worker);
    worker();
    for (auto& t : pool)
        t.join();
    r.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

    AtomicFileWriter csv(out.file("landscape.csv"));
    csv.stream() << "phi2,phi3,speed_bl_s,upright\n";
    csv.stream().precision(9);
    double best = -1, worst = 1e9;
    int fell = 0;
    for (const LandscapePoint& p : r.points) {
        csv.stream() << p.phi2 << ',' << p.phi3 << ',' << p.speedBlS << ',' << (p.upright ? 1 : 0) << '\n';
        if (p.upright && std::isfinite(p.speedBlS)) {  // a fallen point's speed is not its gait's
            best = std::max(best, p.speedBlS);
            worst = std::min(worst, p.speedBlS);
        }
        fell += p.upright ? 0 : 1;
    }
    csv.commit();
    nlohmann::ordered_json j;
    j["experiment"] = "landscape";
    j["seed"] = cfg.seed;
    j["step_deg"] = cfg.stepDeg;
    j["points"] = total;
    j["threads"] = cfg.threads;
    j["wall_time_s"] = r.wallS;
    j["sim_time_s"] = total * 3 * cfg.sim.controller.stepPeriodS;
    j["real_time_factor"] = r.wallS > 0 ? total * 3 * cfg.sim.controller.stepPeriodS / r.wallS : 0.0;
    j["max_speed_bl_s"] = best;
    j["min_speed_bl_s"] = worst;
    j["points_fallen"] = fell;
    j["files"] = {{"csv", "landscape.csv"}};
    const auto path = out.file("summary.json");
    writeFileAtomically(path, j.dump(2) + "\n");
    r.summaryFile = path.string();
    return r;
}

}  // namespace hexafly
