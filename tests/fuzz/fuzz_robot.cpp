// Fuzz target: the robot description reader (parseRobotDescription). A robot that reads is
// then built: a Simulation on it (ODE bodies, joints, contacts) stepped 20 times, so that a
// number the reader lets through but ODE cannot take shows up here. A robot that reads may
// still blow up (SimulationBlowUp: a light leg on a heavy thorax, say; runs recover from it);
// an error from inside ODE (OdeError) is a finding: the reader should have refused the file.
// HEXAFLY_FUZZ_VERBOSE=1 prints each blow-up's message.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

#include "physics/robot_description.h"
#include "physics/simulation.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

std::string scratchFile() {
    static const std::string f = "/tmp/hexafly_fuzz_robot_" + std::to_string(::getpid()) + ".urdf";
    return f;
}

void simulate(const std::string& xml) {
    {
        std::ofstream out(scratchFile(), std::ios::binary | std::ios::trunc);
        out << xml;
    }
    hexafly::SimulationConfig config;
    config.robotFile = scratchFile();
    config.cpgWarmupS = 0.0;
    hexafly::Simulation sim(config, 1);
    for (int i = 0; i < 20 && !sim.stopped(); ++i)
        sim.step();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string xml = hexafly::fuzz::text(data, size);
    try {
        hexafly::parseRobotDescription(xml, "fuzz_robot.urdf", hexafly::jointChannelNames());
    } catch (const hexafly::RobotFileError&) {
        return 0;
    }
    try {
        simulate(xml);
    } catch (const hexafly::RobotFileError&) {  // what the builder checks (a foot per leg, ...)
    } catch (const hexafly::SimulationBlowUp& e) {
        if (std::getenv("HEXAFLY_FUZZ_VERBOSE"))
            std::fprintf(stderr, "fuzz_robot: %s\n", e.what());
    }
    return 0;
}
