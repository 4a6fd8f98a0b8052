// Progress of long headless work on stderr, stage by stage: percent, done / total in the
// stage's unit, and the ETA. On a terminal one line is rewritten in place; otherwise a line is
// printed every 10 %. Stages shorter than a second stay quiet.
#pragma once

#include <chrono>
#include <string>

#include "lab/progress.h"

namespace hexafly {

class ConsoleProgress : public ProgressSink {
public:
    explicit ConsoleProgress(bool enabled);
    void begin(const std::string& label, double total, const std::string& unit) override;
    void update(double fraction, double value) override;
    void end() override;

private:
    std::string m_label;
    std::string m_unit;
    double m_total = 0;
    bool m_enabled;
    bool m_tty;
    bool m_open = false;
    bool m_printed = false;
    int m_lastDecile = -1;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_lastPrint;
};

}  // namespace hexafly
