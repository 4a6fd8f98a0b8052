#include "core/io/part_file.h"

#include <stdexcept>

namespace hexafly {

namespace fs = std::filesystem;

fs::path PartFile::partPathFor(const fs::path& target) {
    return target.parent_path() / ("." + target.filename().string() + ".part");
}

PartFile::PartFile(fs::path target, Open how) : m_target(std::move(target)), m_part(partPathFor(m_target)) {
    if (how == Open::Resume) {
        std::error_code ec;
        const auto size = fs::file_size(m_part, ec);
        if (ec)
            throw std::runtime_error("cannot resume " + m_target.string() + ": " + m_part.string() + " is missing");
        m_size = size;
        open(std::ios::app);
    } else {
        open(std::ios::trunc);
    }
}

void PartFile::open(std::ios::openmode mode) {
    m_out.close();
    m_out.clear();
    m_out.open(m_part, std::ios::binary | std::ios::out | mode);
    if (!m_out)
        throw std::runtime_error("cannot write " + m_target.string() + " (cannot open " + m_part.string() + ")");
}

void PartFile::append(const std::string& text) {
    m_out.write(text.data(), std::streamsize(text.size()));
    m_size += text.size();
}

std::uint64_t PartFile::flush() {
    m_out.flush();
    if (!m_out)
        throw std::runtime_error("write error on " + m_part.string());
    return m_size;
}

void PartFile::truncate(std::uint64_t bytes) {
    flush();
    if (bytes > m_size)
        throw std::runtime_error(m_part.string() + " holds " + std::to_string(m_size) + " bytes, fewer than the " +
                                 std::to_string(bytes) + " its checkpoint recorded");
    if (bytes == m_size)
        return;
    m_out.close();
    std::error_code ec;
    fs::resize_file(m_part, bytes, ec);
    if (ec)
        throw std::runtime_error("cannot cut " + m_part.string() + " back: " + ec.message());
    m_size = bytes;
    open(std::ios::app);
}

void PartFile::commit() {
    flush();
    m_out.close();
    std::error_code ec;
    fs::rename(m_part, m_target, ec);
    if (ec)
        throw std::runtime_error("cannot move " + m_part.string() + " to " + m_target.string() + ": " + ec.message());
}

}  // namespace hexafly
