// Running the hexafly program from a test (HEXAFLY_EXE, set by CMake): its exit status and what
// it printed on stdout and stderr together.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>

namespace hexafly::testing {

struct RunResult {
    int status = -1;
    std::string output;
};

inline RunResult runHexafly(const std::string& args) {
    RunResult r;
    const std::string cmd = std::string(HEXAFLY_EXE) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    char buf[4096];
    while (p && fgets(buf, sizeof buf, p))
        r.output += buf;
    const int st = p ? pclose(p) : -1;
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

inline std::string readFile(const std::filesystem::path& f) {
    std::ifstream in(f);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace hexafly::testing
