#pragma once

#include <cstddef>

namespace actmap {

/// How many threads the core's parallel loops (one item per robot or task) use at most: the
/// hardware threads, fewer if this process may only run on fewer CPUs (its affinity mask, as
/// `taskset` or a container's cpuset sets it), fewer still if the environment variable
/// ACTMAP_THREADS is a positive integer (a sweep's workers set it to their share of the cores).
/// Read at each call, at least 1.
std::size_t worker_threads();

} // namespace actmap
