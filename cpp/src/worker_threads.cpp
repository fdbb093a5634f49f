#include "actmap/worker_threads.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <thread>

#if defined(__linux__)
#include <sched.h>
#endif

namespace actmap {

namespace {

// std::thread::hardware_concurrency counts every CPU of the machine, not those this process
// may use (libstdc++ reads get_nprocs), so a pinned or containerised process would start more
// threads than it has CPUs.
std::size_t allowed_cpus() {
#if defined(__linux__)
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof(set), &set) == 0) {
        const int count = CPU_COUNT(&set);
        if (count > 0) {
            return static_cast<std::size_t>(count);
        }
    }
#endif
    return 0; // unknown
}

// ACTMAP_THREADS as a positive integer; 0 when unset or not one (ignored then).
std::size_t requested_threads() {
    const char* text = std::getenv("ACTMAP_THREADS");
    if (text == nullptr || *text == '\0') {
        return 0;
    }
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(text, &end, 10);
    if (errno != 0 || *end != '\0' || value < 1) {
        return 0;
    }
    return static_cast<std::size_t>(value);
}

} // namespace

std::size_t worker_threads() {
    std::size_t n = std::max(1u, std::thread::hardware_concurrency());
    if (const std::size_t cpus = allowed_cpus(); cpus > 0) {
        n = std::min(n, cpus);
    }
    if (const std::size_t requested = requested_threads(); requested > 0) {
        n = std::min(n, requested);
    }
    return n;
}

} // namespace actmap
