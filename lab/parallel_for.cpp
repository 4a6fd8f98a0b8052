#include "lab/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hexafly {

void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& work) {
    std::atomic<std::size_t> next{0};
    std::mutex lock;
    std::exception_ptr failure;
    auto worker = [&]() {
        try {
            for (std::size_t n = next++; n < count; n = next++)
                work(n);
        } catch (...) {
            std::lock_guard<std::mutex> g(lock);
            if (!failure)
                failure = std::current_exception();
            next = count;  // no further items
        }
    };
    std::vector<std::thread> pool;
    const std::size_t extra = std::min<std::size_t>(count, std::size_t(std::max(threads, 1))) - (count > 0 ? 1 : 0);
    for (std::size_t t = 0; t < extra; ++t)
        pool.emplace_back(worker);
    worker();
    for (auto& t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

}  // namespace hexafly
