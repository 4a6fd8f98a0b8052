// A fresh, uniquely named folder under the temp directory that a test owns: removed with all it
// holds when the ScratchDir goes out of scope, so a failed ASSERT_* (which returns) leaves nothing.
#pragma once

#include <cerrno>
#include <cstdlib>  // mkdtemp (POSIX; glibc declares it in stdlib.h)
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace hexafly::testing {

/// Creates <temp>/hexafly-<prefix>-XXXXXX (mkdtemp: a new, unique folder) on construction and
/// removes it recursively on destruction (never throws there). Movable, not copyable; converts
/// to its path, and `dir / "name"` is a path inside it.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& prefix) {
        const std::string pattern =
            (std::filesystem::temp_directory_path() / ("hexafly-" + prefix + "-XXXXXX")).string();
        std::vector<char> buffer(pattern.begin(), pattern.end());
        buffer.push_back('\0');
        if (::mkdtemp(buffer.data()) == nullptr) {
            const int err = errno;
            throw std::runtime_error("ScratchDir: cannot create the folder " + pattern + ": " + std::strerror(err));
        }
        m_path = std::filesystem::path(buffer.data());
    }
    ScratchDir(ScratchDir&& other) noexcept : m_path(std::move(other.m_path)) { other.m_path.clear(); }
    ScratchDir& operator=(ScratchDir&& other) noexcept {
        if (this != &other) {
            removeNow();
            m_path = std::move(other.m_path);
            other.m_path.clear();
        }
        return *this;
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    ~ScratchDir() { removeNow(); }

    const std::filesystem::path& path() const { return m_path; }
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }
    // (Also for a literal and for a path: with only the std::string overload, `dir / somePath`
    // would be ambiguous with std::filesystem's path / path through the conversion below.)
    std::filesystem::path operator/(const char* name) const { return m_path / name; }
    std::filesystem::path operator/(const std::filesystem::path& name) const { return m_path / name; }
    operator const std::filesystem::path&() const { return m_path; }

private:
    void removeNow() noexcept {
        if (m_path.empty())
            return;
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
        m_path.clear();
    }

    std::filesystem::path m_path;
};

}  // namespace hexafly::testing
