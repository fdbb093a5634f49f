#pragma once
// Private to actmap::actuation: the stop flag the long loops of one actuation map poll (the
// distance transform, the BFS, the disk and line-of-sight filters), once per image row or
// every 64 Ki BFS pixels, so that no unpolled stretch of one large map takes more than a few
// milliseconds (benchmarks/interrupt).

#include "actmap/actuation/actuation_map.hpp"

#include <atomic>

namespace actmap::actuation::detail {

/// Throws GeometryStopped when `stop` is set (null: never).
inline void check_stop(const std::atomic<bool>* stop) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
        throw GeometryStopped("actuation map: stopped on request");
    }
}

} // namespace actmap::actuation::detail
