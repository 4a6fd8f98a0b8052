// Benchmarks of the controller: one tick at the physics step (1 ms) and its parts.
#include <benchmark/benchmark.h>

#include "core/cpg/cpg_controller.h"

using namespace hexafly;

static void BM_ControllerTick1ms(benchmark::State& state) {
    CpgController c(ControllerConfig{}, 1);
    for (int i = 0; i < 5000; ++i)
        c.tick(0.001);
    for (auto _ : state) {
        c.tick(0.001);
        benchmark::DoNotOptimize(c.output());
    }
}
BENCHMARK(BM_ControllerTick1ms);

static void BM_ControllerTick5ms(benchmark::State& state) {
    CpgController c(ControllerConfig{}, 1);
    for (auto _ : state) {
        c.tick(0.005);
        benchmark::DoNotOptimize(c.output());
    }
}
BENCHMARK(BM_ControllerTick5ms);

static void BM_CommandNetworkDerivative(benchmark::State& state) {
    CommandNetwork net(CellParams{});
    CommandNetwork::State x = CommandNetwork::State::Constant(0.3), dx;
    for (auto _ : state) {
        net.derivative(x, 2.0, &dx);
        benchmark::DoNotOptimize(dx);
    }
}
BENCHMARK(BM_CommandNetworkDerivative);

static void BM_SetPhasesRebuildsLaplacian(benchmark::State& state) {
    CommandNetwork net(CellParams{});
    double p = 0;
    for (auto _ : state) {
        net.setPhases({p, 2 * p});
        p += 1.0;
        benchmark::DoNotOptimize(net.laplacian());
    }
}
BENCHMARK(BM_SetPhasesRebuildsLaplacian);
