// The entry point every fuzz target defines (libFuzzer's), and what the replay driver calls.
// A target returns 0 for every input. It catches only the typed errors that the program
// reports as bad input (exit status 2); anything else it lets escape, so that an input which
// makes the program fail in any other way (another exception, an abort inside ODE, a sanitizer
// report, a hang) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace hexafly::fuzz {
inline std::string text(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}
}  // namespace hexafly::fuzz
