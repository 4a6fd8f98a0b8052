// Progress of long work, reported in stages ("learning a map first", then "track"): a stage
// has a label, a total and a unit ("s" of simulated time, "points", "runs"). The console shows
// it on stderr (lab/console_progress.h); studies give their runs a silent sink and report the
// whole study instead.
#pragma once

#include <functional>
#include <string>

namespace hexafly {

class ProgressSink {
public:
    virtual ~ProgressSink() = default;
    virtual void begin(const std::string& label, double total, const std::string& unit) = 0;
    /// fraction in [0, 1] of the stage, value in its unit.
    virtual void update(double fraction, double value) = 0;
    virtual void end() = 0;
};

/// Begins a stage on p and returns the callback (fraction, value) an experiment reports it through.
inline std::function<void(double, double)> beginStage(ProgressSink& p, const std::string& label, double total,
                                                      const std::string& unit = "s") {
    p.begin(label, total, unit);
    return [&p](double f, double v) { p.update(f, v); };
}

/// Reports nothing.
class SilentProgress : public ProgressSink {
public:
    void begin(const std::string&, double, const std::string&) override {}
    void update(double, double) override {}
    void end() override {}
};

}  // namespace hexafly
