#include "core/io/resource_dir.h"

#include <cstdlib>
#include <system_error>

namespace hexafly {

namespace fs = std::filesystem;

namespace {

fs::path programDir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::current_path(ec) : exe.parent_path();
}

fs::path resolved(const fs::path& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(p, ec);
    return ec ? p : c;
}

}  // namespace

std::vector<fs::path> resourceDirCandidates() {
    if (const char* env = std::getenv("HEXAFLY_RESOURCES"); env && *env)
        return {fs::path(env)};
    std::vector<fs::path> out;
    fs::path dir = programDir();
    for (int up = 0; up <= 3; ++up) {
        out.push_back(dir / "share" / "hexafly" / "resources");
        if (!dir.has_relative_path())  // the root
            break;
        dir = dir.parent_path();
    }
    return out;
}

fs::path resourceDir() {
    if (const char* env = std::getenv("HEXAFLY_RESOURCES"); env && *env)
        return fs::path(env);  // as given
    const std::vector<fs::path> candidates = resourceDirCandidates();
    for (const fs::path& c : candidates) {
        std::error_code ec;
        if (fs::is_directory(c / "robots", ec))
            return resolved(c);
    }
    // None: the installed layout's (PREFIX/bin/hexafly -> PREFIX/share/hexafly/resources).
    return candidates.size() > 1 ? candidates[1] : candidates.front();
}

}  // namespace hexafly
