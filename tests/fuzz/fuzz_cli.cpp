// Fuzz target: the command-line parser (cli::parse). The input is the argument list, one
// argument per line.
#include <string>
#include <vector>

#include "app/cli.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args;
    std::string arg;
    for (const char c : hexafly::fuzz::text(data, size)) {
        if (c == '\n') {
            args.push_back(arg);
            arg.clear();
        } else {
            arg += c;
        }
    }
    if (!arg.empty())
        args.push_back(arg);
    try {
        hexafly::cli::parse(args);
    } catch (const hexafly::cli::UsageError&) {
    }
    return 0;
}
