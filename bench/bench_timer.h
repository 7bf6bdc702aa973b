#pragma once
// Wall and CPU time for the benches, which print both: on these shared 2-core machines the wall
// time follows the load, the CPU time (the whole process's, every thread) much less.

#include <chrono>
#include <ctime>

namespace vp::bench {

/// CPU seconds the process has used so far, every thread, user and system.
inline double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

/// Wall and CPU seconds since it was made.
struct Timer {
    std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
    double cpu = cpuSeconds();
    double wallS() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    }
    double cpuS() const { return cpuSeconds() - cpu; }
};

}  // namespace vp::bench
