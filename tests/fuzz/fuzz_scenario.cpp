// Fuzz target: the scenario reader (parseScenario, what `hexafly --headless FILE.json` and the
// workbench's File > Open scenario read), with every registered parameter's validation.
#include "lab/registry/scenario.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        hexafly::parseScenario(hexafly::fuzz::text(data, size), "/nonexistent/fuzz_scenario.json");
    } catch (const hexafly::ScenarioError&) {
    }
    return 0;
}
