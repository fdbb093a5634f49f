#pragma once
/// \file
/// Limits under which a search runs; reaching one ends the search with limit_reached.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <optional>

namespace actmap::planning {

/// Resource limits of one search (non-positive values mean "no limit").
struct SearchLimits {
    double time_limit = 0.0;         ///< wall-clock seconds of search
    long long max_expansions = 0;    ///< expanded states
    std::size_t memory_limit_mb = 0; ///< memory of the search's own data structures, in MiB
    /// An absolute deadline ("time"), e.g. one budget shared by several searches; none by
    /// default. With time_limit too, the earlier one stops the search.
    std::optional<std::chrono::steady_clock::time_point> deadline;
    /// Raised (set to true) by another thread to stop the search ("stopped"; e.g. Ctrl-C or a
    /// memory watchdog); checked at every step. May be null.
    const std::atomic<bool>* stop = nullptr;
};

/// Largest memory_limit_mb accepted (2^40 MiB): its byte count must fit in 64 bits.
constexpr std::size_t max_memory_limit_mb = std::size_t(1) << 40;

/// Throws actmap::InputError when a limit is not usable: a NaN or infinite time limit, or a
/// memory limit above max_memory_limit_mb. (Negative values mean "no limit", as documented.)
void validate_limits(const SearchLimits& limits);

} // namespace actmap::planning
