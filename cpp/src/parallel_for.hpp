#pragma once
// Internal: the core's one worker pool, for its "one item per robot (or task)" loops.
//
// Items are handed out one at a time (robots differ widely in cost, so static chunks would
// idle threads), the calling thread works too, and every item runs even when another throws:
// the exception of the lowest failing index is rethrown after all threads joined, so which
// error a caller sees does not depend on scheduling. A thread pool library (TBB, as KISS-ICP
// uses) would serve as well; the loops here are a handful of long items, so a plain
// std::thread per worker thread costs nothing measurable and adds no dependency.

#include "actmap/worker_threads.hpp"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace actmap::detail {

/// Runs `body(i)` for every i in [0, n) on up to min(n, worker_threads()) threads.
template <typename Body> void parallel_for(std::size_t n, Body&& body) {
    if (n == 0) {
        return;
    }
    std::vector<std::exception_ptr> errors(n);
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
        for (std::size_t i = next++; i < n; i = next++) {
            try {
                body(i);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    const std::size_t n_threads = std::min(n, worker_threads());
    std::vector<std::thread> threads;
    threads.reserve(n_threads - 1);
    for (std::size_t t = 1; t < n_threads; ++t) {
        threads.emplace_back(worker);
    }
    worker();
    for (auto& t : threads) {
        t.join();
    }
    for (const auto& e : errors) {
        if (e) {
            std::rethrow_exception(e);
        }
    }
}

} // namespace actmap::detail
