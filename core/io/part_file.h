// A result file written piece by piece over a long run that may be killed: appended to a
// hidden ".NAME.part" beside the target and renamed into place by commit(). A checkpoint
// records size() after flush(); a resumed run reopens the part, cut back to that size, and
// appends, so that the finished file has the bytes of a run that was never interrupted.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>

namespace hexafly {

class PartFile {
public:
    enum class Open { Fresh, Resume };
    /// Fresh: a new, empty part file. Resume: the one a killed run left (std::runtime_error
    /// naming it when missing). Throws std::runtime_error when it cannot be written.
    PartFile(std::filesystem::path target, Open how);
    PartFile(const PartFile&) = delete;
    PartFile& operator=(const PartFile&) = delete;
    /// An uncommitted part file stays (a later --resume continues it).
    ~PartFile() = default;

    void append(const std::string& text);
    /// Flushes to the operating system; returns the size in bytes. Throws on write errors.
    std::uint64_t flush();
    /// Cuts the file back to `bytes` (rollback, resume); std::runtime_error when shorter.
    void truncate(std::uint64_t bytes);
    /// Flushes and renames into place.
    void commit();
    const std::filesystem::path& target() const { return m_target; }
    const std::filesystem::path& partPath() const { return m_part; }
    static std::filesystem::path partPathFor(const std::filesystem::path& target);

private:
    void open(std::ios::openmode mode);
    std::filesystem::path m_target, m_part;
    std::ofstream m_out;
    std::uint64_t m_size = 0;
};

}  // namespace hexafly
