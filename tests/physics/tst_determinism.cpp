// The golden determinism test: the trajectory hash of a fixed short walk (every body pose and
// joint angle of every step, bit for bit) is compared with a stored value. It changes only
// when the physics, the controller or the robot changes; then update kGolden deliberately and
// say why in the commit. A change here that nobody intended means lost reproducibility.
#include <filesystem>

#include <gtest/gtest.h>

#include "lab/registry/experiment_spec.h"
#include "lab/runners/walking_experiments.h"
#include "tests/scratch_dir.h"

using namespace hexafly;
namespace fs = std::filesystem;

namespace {
struct Golden {
    Gait gait;
    const char* hash;
};
// 3 s from rest (after the 12 s CPG warm-up), seed 1, dt 0.01 s, open floor, default robot.
// (The motors' torque bounds reach ODE only in the steps that need them,
// physics.torque_limit_rows=when_reached: the same solution pivoted in another order, other
// rounding. With always: f885c8b826e36264 and 3a93bc111c6ab0cb.)
constexpr Golden kGolden[] = {{Gait::G1, "d3a99da0b77a1eea"}, {Gait::G3, "37dec84c0c3d3a17"}};

std::string walkHash(Gait g) {
    ExperimentSpec spec = ExperimentSpec::forKind(ExperimentKind::Walk);
    spec.durationS = 3.0;
    spec.seed = 1;
    spec.gait = g;
    spec.sim.controller.phases = gaitPhases(g);
    const hexafly::testing::ScratchDir tmp("golden");
    const fs::path d = tmp / "walk";
    OutputDir out;
    out.prepare(d);
    const WalkResult r = runWalkExperiment(spec, out);
    return r.trajectoryHash;
}
}  // namespace

TEST(Determinism, AFixedWalkHasTheGoldenTrajectoryHash) {
    for (const Golden& g : kGolden)
        EXPECT_EQ(walkHash(g.gait), g.hash)
            << gaitName(g.gait) << ": the trajectory changed; if intended, update kGolden and say why";
}
