// Fuzz target: the Motor Map reader (MotorMap::parse, what --map and learning.map read).
// A map that loads is also used: its winner for a few inputs, one explored action, one
// learning step, both frozen and learning.
#include <Eigen/Core>

#include "core/learning/motor_map.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using hexafly::MotorMap;
    try {
        MotorMap map = MotorMap::parse(hexafly::fuzz::text(data, size), "fuzz_map.json");
        const int dim = map.params().inputDim;
        for (const double e : {-0.3, 0.0, 0.05, 1.0}) {
            const MotorMap::Vec input = MotorMap::Vec::Constant(dim, e);
            const MotorMap::Action a = map.propose(input, e);
            map.learn(a, input, 0.01);
            map.setFrozen(true);
            map.propose(input, e);
            map.setFrozen(false);
        }
    } catch (const hexafly::MotorMapFileError&) {
    }
    return 0;
}
