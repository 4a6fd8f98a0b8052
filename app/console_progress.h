// Progress of a long headless run on stderr: percent, simulated time and ETA. On a terminal
// one line is rewritten in place; otherwise a line is printed every 10 %.
#pragma once

#include <chrono>
#include <string>

namespace hexafly {

class ConsoleProgress {
public:
    /// unit: what the progress counts ("s" of simulated time, or e.g. "points").
    ConsoleProgress(std::string label, double totalSimS, bool enabled, std::string unit = "s");
    void update(double fraction, double simTimeS);
    void finish();

private:
    std::string m_label;
    std::string m_unit;
    double m_total;
    bool m_enabled;
    bool m_tty;
    int m_lastDecile = -1;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_lastPrint;
};

}  // namespace hexafly
