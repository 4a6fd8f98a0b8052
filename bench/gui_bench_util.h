// Helpers shared by the GUI benchmarks.
#pragma once

#include <algorithm>
#include <vector>

#include <QApplication>
#include <QElapsedTimer>

namespace hexafly::bench {

/// The p-quantile (0..1) of v, nearest rank; 0 for none.
inline double percentile(std::vector<double> v, double p) {
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

/// Runs the event loop for ms milliseconds.
inline void waitMs(int ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms)
        QApplication::processEvents(QEventLoop::AllEvents, 5);
}

}  // namespace hexafly::bench
