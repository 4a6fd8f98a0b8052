// A small work-sharing loop for studies and landscapes: items handed out one at a time to a
// few threads, with errors carried back to the caller instead of ending the process.
#pragma once

#include <cstddef>
#include <functional>

namespace hexafly {

/// Calls work(n) for n = 0 .. count-1 on up to `threads` threads (the calling one included),
/// each item once. The first exception a call throws stops the hand-out of further items; the
/// others finish their current item, every thread is joined, and that exception is rethrown.
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& work);

}  // namespace hexafly
