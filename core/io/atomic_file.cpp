#include "core/io/atomic_file.h"

#include <cstdio>
#include <stdexcept>
#include <unistd.h>

namespace hexafly {

AtomicFileWriter::AtomicFileWriter(std::filesystem::path target) : m_target(std::move(target)) {
    m_temp = m_target.parent_path() / ("." + m_target.filename().string() + ".tmp-" + std::to_string(::getpid()));
    m_out.open(m_temp, std::ios::binary | std::ios::trunc);
    if (!m_out)
        throw std::runtime_error("cannot write " + m_target.string() + " (cannot create " + m_temp.string() + ")");
    m_out.precision(17);
}

AtomicFileWriter::~AtomicFileWriter() {
    if (!m_committed) {
        m_out.close();
        std::error_code ec;
        std::filesystem::remove(m_temp, ec);
    }
}

void AtomicFileWriter::commit() {
    m_out.flush();
    const bool ok = bool(m_out);
    m_out.close();
    if (!ok || m_out.fail())
        throw std::runtime_error("write error on " + m_target.string());
    std::error_code ec;
    std::filesystem::rename(m_temp, m_target, ec);
    if (ec)
        throw std::runtime_error("cannot move " + m_temp.string() + " to " + m_target.string() + ": " + ec.message());
    m_committed = true;
}

void writeFileAtomically(const std::filesystem::path& target, const std::string& content) {
    AtomicFileWriter w(target);
    w.stream() << content;
    w.commit();
}

}  // namespace hexafly
