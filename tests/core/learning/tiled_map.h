// Shared by the Motor Map tests: a map whose lattice tiles the phase torus (input e and the
// phases, fixed input weights so that it stays a tiling, signed error-scaled steps), and its input
// at given phases.
#pragma once

#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/state_archive.h"
#include "core/learning/motor_map.h"

namespace hexafly::maptest {

inline MotorMapParams tiledMapParams() {
    MotorMapParams p;
    p.inputDim = 5;
    p.tiledAngleRadius = 0.1;
    p.inputFixed = true;
    p.errorScaledSteps = true;
    p.signedSteps = true;
    p.errorScaleBlS = 0.25;
    return p;
}

/// The map's input at phases (phi2, phi3) deg, error e (BL/s).
inline MotorMap::Vec at(double phi2, double phi3, double e = 0.25) {
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    MotorMap::Vec v(5);
    v << e, 0.1 * std::cos(phi2 * kDeg), 0.1 * std::sin(phi2 * kDeg), 0.1 * std::cos(phi3 * kDeg),
        0.1 * std::sin(phi3 * kDeg);
    return v;
}

/// Sets neuron `neuron`'s field `field` of the map file `file` to `value`, then expects
/// loading it to fail with a MotorMapFileError that names the file, the neuron and the field.
inline void expectBadNeuronField(const std::string& file, int neuron, const std::string& field,
                                 const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(std::ifstream(file));
    j["neurons"][neuron][field] = value;
    std::ofstream(file) << j.dump();
    try {
        MotorMap::load(file);
        ADD_FAILURE() << field << " = " << value.dump() << " was accepted";
    } catch (const MotorMapFileError& e) {
        const std::string what = e.what(), named = "neuron " + std::to_string(neuron) + ": '" + field + "'";
        EXPECT_NE(what.find(named), std::string::npos) << what;
        EXPECT_NE(what.find(file), std::string::npos) << what;
    }
}

/// Restores `from`'s checkpoint state into `into`; true when the state was read to its end.
inline bool restoreState(MotorMap& from, MotorMap& into) {
    StateWriter w;
    from.state(w);
    StateReader r(w.data());
    into.state(r);
    return r.atEnd();
}

}  // namespace hexafly::maptest
