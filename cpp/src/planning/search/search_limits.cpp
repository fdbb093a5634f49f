#include "actmap/planning/search/search_limits.hpp"

#include "actmap/errors.hpp"

#include <cmath>
#include <string>

namespace actmap::planning {

void validate_limits(const SearchLimits& limits) {
    // NaN compares false with everything: unchecked, "time_limit > 0" would read it as "no
    // limit" and the search would run for ever.
    if (!std::isfinite(limits.time_limit))
        throw InputError("time_limit must be a finite number of seconds, got " +
                         std::to_string(limits.time_limit));
    if (limits.memory_limit_mb > max_memory_limit_mb)
        throw InputError("memory_limit_mb must be at most " + std::to_string(max_memory_limit_mb) +
                         " MiB, got " + std::to_string(limits.memory_limit_mb));
}

} // namespace actmap::planning
