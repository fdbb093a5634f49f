#pragma once
/// \file
/// Limits under which a search runs; reaching one ends the search with limit_reached.

#include <cstddef>

namespace actmap::planning {

/// Resource limits of one search (non-positive values mean "no limit").
struct SearchLimits {
    double time_limit = 0.0;         ///< wall-clock seconds of search
    long long max_expansions = 0;    ///< expanded states
    std::size_t memory_limit_mb = 0; ///< memory of the search's own data structures, in MiB
};

} // namespace actmap::planning
