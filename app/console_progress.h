// Progress of a long headless run on stderr: percent, simulated time and ETA. On a terminal
// one line is rewritten in place; otherwise a line is printed every 10 %.
#pragma once

#include <chrono>
#include <string>

namespace hexafly {

class ConsoleProgress {
public:
    ConsoleProgress(std::string label, double totalSimS, bool enabled);
    void update(double fraction, double simTimeS);
    void finish();

private:
    std::string m_label;
    double m_total;
    bool m_enabled;
    bool m_tty;
    int m_lastDecile = -1;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_lastPrint;
};

}  // namespace hexafly
