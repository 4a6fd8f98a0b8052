// Benchmarks of the walking simulation: one full step (sensors, controller, servos,
// collision, world step, health check, snapshot) and the share of it that is ODE's.
// The ODE share is measured inside the same steps (Simulation::profile), so both numbers
// come from one trajectory; BM_BareOdeStep steps the world alone from a walking state.
#include <benchmark/benchmark.h>

#include "lab/runners/walking_experiments.h"

using namespace hexafly;

namespace {
SimulationConfig benchConfig(double dtMs) {
    SimulationConfig c = defaultSimulationConfig();
    c.world.dt = dtMs * 1e-3;
    c.controller.phases = gaitPhases(Gait::G2);
    return c;
}
}  // namespace

static void BM_FullStep(benchmark::State& state) {
    const double dtMs = double(state.range(0));
    Simulation s(benchConfig(dtMs), 1);
    s.runUntil(3.0);  // walking, not standing
    const StepProfile before = s.profile();
    for (auto _ : state)
        s.step();
    const StepProfile& p = s.profile();
    const double ode = p.odeSeconds - before.odeSeconds, total = p.totalSeconds - before.totalSeconds;
    state.counters["ode_us"] = 1e6 * ode / double(p.steps - before.steps);
    state.counters["overhead_pct"] = 100.0 * (total - ode) / ode;
    state.counters["us_per_sim_ms"] = 1e6 * total / double(p.steps - before.steps) / dtMs;
}
BENCHMARK(BM_FullStep)->Arg(10)->Arg(5)->Unit(benchmark::kMicrosecond);

static void BM_BareOdeStep(benchmark::State& state) {
    Simulation s(benchConfig(double(state.range(0))), 1);
    s.runUntil(3.0);
    for (auto _ : state)
        s.stepPhysicsOnly();
}
BENCHMARK(BM_BareOdeStep)->Arg(10)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
