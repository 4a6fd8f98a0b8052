// Helpers shared by the widget tests.
#pragma once

#include <functional>

#include <QElapsedTimer>
#include <QtTest>

namespace hexafly::testing {

/// Runs the event loop until cond() holds (true) or ms pass (false).
inline bool waitFor(const std::function<bool()>& cond, int ms = 20000) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) {
        if (cond())
            return true;
        QTest::qWait(10);
    }
    return false;
}

}  // namespace hexafly::testing
