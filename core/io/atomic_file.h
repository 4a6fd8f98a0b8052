// Atomic result files: content goes to a hidden temporary file beside the target, which is
// renamed over the target only on commit(). A crash or an exception never leaves a
// half-written result; an uncommitted writer removes its temporary file.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace hexafly {

class AtomicFileWriter {
public:
    /// Opens the temporary file; throws std::runtime_error naming the path if it cannot.
    explicit AtomicFileWriter(std::filesystem::path target);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    std::ostream& stream() { return m_out; }
    /// Flushes, checks for write errors and renames into place; throws on failure.
    void commit();
    const std::filesystem::path& target() const { return m_target; }

private:
    std::filesystem::path m_target;
    std::filesystem::path m_temp;
    std::ofstream m_out;
    bool m_committed = false;
};

/// Writes a whole file atomically.
void writeFileAtomically(const std::filesystem::path& target, const std::string& content);

}  // namespace hexafly
