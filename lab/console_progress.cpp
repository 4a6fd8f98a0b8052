#include "lab/console_progress.h"

#include <cstdio>
#include <unistd.h>

namespace hexafly {

ConsoleProgress::ConsoleProgress(bool enabled) : m_enabled(enabled), m_tty(::isatty(2) == 1) {}

void ConsoleProgress::begin(const std::string& label, double total, const std::string& unit) {
    end();
    m_label = label;
    m_total = total;
    m_unit = unit;
    m_open = true;
    m_printed = false;
    m_lastDecile = -1;
    m_start = m_lastPrint = std::chrono::steady_clock::now();
}

void ConsoleProgress::update(double fraction, double value) {
    if (!m_enabled || !m_open)
        return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    if (elapsed < 1.0 && m_lastDecile < 0)
        return;  // short stages stay quiet
    const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    const int decile = int(fraction * 10.0 + 1e-9);
    if (m_tty) {
        if (now - m_lastPrint < std::chrono::milliseconds(100) && fraction < 1.0)
            return;
        std::fprintf(stderr, "\r%s: %5.1f%%  %.1f / %.1f %s  ETA %.1f s   ", m_label.c_str(), 100.0 * fraction, value,
                     m_total, m_unit.c_str(), eta);
    } else {
        if (decile == m_lastDecile)
            return;
        m_lastDecile = decile;
        std::fprintf(stderr, "%s: %3d%%  %.1f / %.1f %s  ETA %.1f s\n", m_label.c_str(), decile * 10, value, m_total,
                     m_unit.c_str(), eta);
    }
    m_printed = true;
    m_lastPrint = now;
}

void ConsoleProgress::end() {
    if (m_enabled && m_tty && m_open && m_printed)
        std::fprintf(stderr, "\n");
    m_open = false;
}

}  // namespace hexafly
