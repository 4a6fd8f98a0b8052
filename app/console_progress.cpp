#include "console_progress.h"

#include <cstdio>
#include <unistd.h>

namespace hexafly {

ConsoleProgress::ConsoleProgress(std::string label, double totalSimS, bool enabled, std::string unit)
    : m_label(std::move(label)), m_unit(std::move(unit)), m_total(totalSimS), m_enabled(enabled), m_tty(::isatty(2) == 1),
      m_start(std::chrono::steady_clock::now()), m_lastPrint(m_start) {}

void ConsoleProgress::update(double fraction, double simTimeS) {
    if (!m_enabled)
        return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    if (elapsed < 1.0 && m_lastDecile < 0)
        return;  // short runs stay quiet
    const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    const int decile = int(fraction * 10.0 + 1e-9);
    if (m_tty) {
        if (now - m_lastPrint < std::chrono::milliseconds(100) && fraction < 1.0)
            return;
        std::fprintf(stderr, "\r%s: %5.1f%%  %.1f / %.1f %s  ETA %.1f s   ", m_label.c_str(), 100.0 * fraction,
                     simTimeS, m_total, m_unit.c_str(), eta);
    } else {
        if (decile == m_lastDecile)
            return;
        m_lastDecile = decile;
        std::fprintf(stderr, "%s: %3d%%  %.1f / %.1f %s  ETA %.1f s\n", m_label.c_str(), decile * 10, simTimeS,
                     m_total, m_unit.c_str(), eta);
    }
    m_lastPrint = now;
}

void ConsoleProgress::finish() {
    if (m_enabled && m_tty)
        std::fprintf(stderr, "\n");
}

}  // namespace hexafly
