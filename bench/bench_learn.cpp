// Wall time of the `learn` experiment (1500 s simulated, G1 start, target 0.57 BL/s), on one
// thread: the target is <= 30 s. Runs the same seed several times, so the spread shows
// the machine's noise rather than differences between trajectories, then one run per extra
// seed. Usage: hexafly_bench_learn [RUNS_OF_SEED_1 (3)] [EXTRA_SEEDS (0)] [NAME=VALUE ...]
// (registry settings, e.g. physics.torque_limit_rows=when_reached; VALUE as the CLI's --set).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "lab/registry/registry.h"
#include "lab/runners/learning_experiments.h"

using namespace hexafly;

namespace {
std::map<std::string, nlohmann::json> g_settings;

double runOnce(std::uint64_t seed, int* iterations) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("hexafly-bench-learn-" + std::to_string(seed));
    std::filesystem::remove_all(dir);
    OutputDir out;
    out.prepare(dir);
    ExperimentSpec cfg = ExperimentSpec::forKind(ExperimentKind::Learn);
    applyParams(cfg, g_settings);
    cfg.seed = seed;
    const LearnResult r = runLearnExperiment(cfg, out);
    std::filesystem::remove_all(dir);
    *iterations = r.iterations;
    // runLearnExperiment measures the stepping loop; summary.json holds it too.
    return r.run.wallTimeS;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
    const int seeds = argc > 2 ? std::max(0, std::atoi(argv[2])) : 0;
    for (int k = 3; k < argc; ++k) {
        const std::string a = argv[k];
        const std::size_t eq = a.find('=');
        const ExperimentParam* p = eq == std::string::npos ? nullptr : findExperimentParam(a.substr(0, eq));
        if (!p) {
            std::fprintf(stderr, "hexafly_bench_learn: %s is not NAME=VALUE of a registered parameter\n", a.c_str());
            return 2;
        }
        try {
            g_settings[a.substr(0, eq)] = parseParamText(p->info, a.substr(eq + 1));
            ExperimentSpec check = ExperimentSpec::forKind(ExperimentKind::Learn);
            applyParams(check, g_settings);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "hexafly_bench_learn: %s\n", e.what());
            return 2;
        }
    }
    std::vector<double> same, all;
    for (int k = 0; k < runs; ++k) {
        int its = 0;
        const double w = runOnce(1, &its);
        same.push_back(w);
        all.push_back(w);
        std::printf("seed 1, run %d: %.1f s wall for 1500 s simulated (%d iterations)\n", k + 1, w, its);
        std::fflush(stdout);
    }
    for (int s = 2; s < 2 + seeds; ++s) {
        int its = 0;
        const double w = runOnce(std::uint64_t(s), &its);
        all.push_back(w);
        std::printf("seed %d: %.1f s wall (%d iterations)\n", s, w, its);
        std::fflush(stdout);
    }
    std::printf(
        "learn 1500 s: seed 1 median %.1f s (min %.1f, max %.1f) over %d runs; all runs median %.1f s, max %.1f s; "
        "target <= 30 s\n",
        median(same), *std::min_element(same.begin(), same.end()), *std::max_element(same.begin(), same.end()), runs,
        median(all), *std::max_element(all.begin(), all.end()));
    return 0;
}
