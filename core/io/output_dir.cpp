#include "core/io/output_dir.h"

#include <ctime>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace hexafly {

namespace fs = std::filesystem;

void OutputDir::prepare(const fs::path& dir) {
    m_dir = dir;
    std::error_code ec;
    if (fs::exists(dir, ec)) {
        if (!fs::is_directory(dir, ec))
            throw std::runtime_error("output folder " + dir.string() + " exists and is not a folder");
    } else {
        // Create missing parents too, remembering only the top-most folder we made.
        fs::path first = dir;
        while (first.has_parent_path() && !first.parent_path().empty() && !fs::exists(first.parent_path(), ec))
            first = first.parent_path();
        if (!fs::create_directories(dir, ec) || ec)
            throw std::runtime_error("cannot create output folder " + dir.string() + ": " +
                                     (ec ? ec.message() : std::string("unknown error")));
        m_created = true;
        m_dir = dir;
        m_createdRoot = first;
    }
    const fs::path probe = dir / (".hexafly-write-probe-" + std::to_string(::getpid()));
    {
        std::ofstream p(probe);
        if (!p) {
            abandon();
            throw std::runtime_error("output folder " + dir.string() + " is not writable");
        }
    }
    fs::remove(probe, ec);
}

fs::path OutputDir::file(const std::string& name) {
    fs::path p = m_dir / name;
    m_files.push_back(p);
    return p;
}

void OutputDir::abandon() {
    std::error_code ec;
    for (const fs::path& f : m_files)
        fs::remove(f, ec);
    if (m_created)
        fs::remove_all(m_createdRoot, ec);
    m_files.clear();
    m_created = false;
}

fs::path OutputDir::defaultFor(const std::string& experiment, const fs::path& base) {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
    fs::path p = base / (experiment + "-" + stamp);
    for (int n = 2; fs::exists(p); ++n)
        p = base / (experiment + "-" + stamp + "-" + std::to_string(n));
    return p;
}

}  // namespace hexafly
