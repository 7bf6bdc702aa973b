#pragma once
// A small parallel loop for the cut simulation's hot loops (docs/method.md §35.4): the items
// 0 … n − 1 handed out in order to a few threads, each item once. Threads are started per
// call: the loops it serves take milliseconds to seconds, so the start (tens of µs) is noise.

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace vp {

/// How many threads the simulation uses: the machine's cores, at most `limit`.
inline int simulationThreads(int limit = 2) {
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    return std::max(1, std::min(limit, cores));
}

/// Calls body(i, thread) for every i in [0, n), thread in [0, threads). Items are taken in
/// chunks of `grain` from a shared counter, so uneven items balance. The first exception a
/// body throws is rethrown here after every thread has stopped.
template <class Body>
void parallelFor(int n, int threads, int grain, Body&& body) {
    threads = std::max(1, std::min(threads, (n + grain - 1) / std::max(1, grain)));
    if (threads <= 1) {
        for (int i = 0; i < n; ++i) body(i, 0);
        return;
    }
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::atomic<bool> failed{false};
    const auto run = [&](int thread) {
        try {
            for (;;) {
                const int begin = next.fetch_add(grain);
                if (begin >= n || failed.load()) return;
                const int end = std::min(n, begin + grain);
                for (int i = begin; i < end; ++i) body(i, thread);
            }
        } catch (...) {
            if (!failed.exchange(true)) failure = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(run, t);
    run(0);
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace vp
