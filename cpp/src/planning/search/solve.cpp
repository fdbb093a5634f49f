#include "actmap/planning/search/solve.hpp"

#include "actmap/planning/heuristics/ff_heuristic.hpp"
#include "actmap/planning/heuristics/goal_count_heuristic.hpp"
#include "actmap/planning/heuristics/landmark_count_heuristic.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <thread>

namespace actmap::planning {

SearchResult solve(const StripsTask& task, const SolveOptions& options) {
    FFHeuristic ff(task);
    std::vector<Heuristic*> heuristics{&ff};
    std::unique_ptr<Heuristic> landmarks;
    if (options.landmarks == Landmarks::goals)
        landmarks = std::make_unique<GoalCountHeuristic>(task);
    else if (options.landmarks == Landmarks::full)
        landmarks = std::make_unique<LandmarkCountHeuristic>(task, options.landmark_preferred);
    if (landmarks)
        heuristics.push_back(landmarks.get());
    LazyGreedySearch search(task, heuristics, options.limits, options.search);
    return search.search();
}

std::vector<SearchResult> solve_many(const std::vector<const StripsTask*>& tasks,
                                     const SolveOptions& options) {
    std::vector<SearchResult> results(tasks.size());
    std::vector<std::exception_ptr> errors(tasks.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
        for (std::size_t i = next++; i < tasks.size(); i = next++) {
            try {
                results[i] = solve(*tasks[i], options);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    const std::size_t hw = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t num_threads = std::min(hw, tasks.size());
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < num_threads; ++t)
        threads.emplace_back(worker);
    for (std::thread& t : threads)
        t.join();
    for (const std::exception_ptr& e : errors)
        if (e)
            std::rethrow_exception(e);
    return results;
}

} // namespace actmap::planning
