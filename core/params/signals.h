// The registry of recorded signals: every column of every CSV file hexafly writes has a name
// and a unit here (docs/FORMATS.md lists them). Per-leg, per-joint and per-cell signals are
// registered once as a pattern ("LEG.contact" stands for L1.contact ... R3.contact).
#pragma once

#include <string>
#include <vector>

namespace hexafly {

struct SignalInfo {
    std::string name;  ///< column name, or a pattern with LEG, JOINT or CELL
    std::string unit;  ///< "s", "mm", "deg", "BL/s", "0/1", ""
    std::string description;
};

/// Every registered signal, in documentation order.
const std::vector<SignalInfo>& signalRegistry();
/// The registered signal a column name instantiates (nullptr when unregistered).
const SignalInfo* findSignal(const std::string& column);

/// A CSV header built from signal names; every name must be registered (std::logic_error
/// otherwise: a column without a registry entry is a programming error).
class CsvColumns {
public:
    CsvColumns& add(const std::string& column);
    /// Adds PATTERN instantiated for each leg (L1 ... R3), e.g. "LEG.contact".
    CsvColumns& perLeg(const std::string& pattern);
    std::string header() const;  ///< comma-separated, with the newline
    const std::vector<std::string>& names() const { return m_names; }

private:
    std::vector<std::string> m_names;
};

}  // namespace hexafly
