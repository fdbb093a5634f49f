#include "actmap/planning/search/solve.hpp"

#include "actmap/planning/heuristics/ff_heuristic.hpp"
#include "actmap/planning/heuristics/goal_count_heuristic.hpp"
#include "actmap/planning/heuristics/landmark_count_heuristic.hpp"
#include "parallel_for.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

namespace actmap::planning {

namespace {

// The limit already hit before a search starts ("stopped", "time"), or nullptr: then building
// the heuristics (the landmark graph can take a while on a large task) is skipped.
const char* hit_before_start(const SearchLimits& limits) {
    if (limits.stop && limits.stop->load(std::memory_order_relaxed))
        return "stopped";
    if (limits.deadline && std::chrono::steady_clock::now() >= *limits.deadline)
        return "time";
    return nullptr;
}

} // namespace

Landmarks parse_landmarks(const std::string& name) {
    if (name == "none")
        return Landmarks::none;
    if (name == "goals")
        return Landmarks::goals;
    if (name == "full")
        return Landmarks::full;
    throw std::invalid_argument("expected none, goals or full, got '" +
                                name.substr(0, 60) + (name.size() > 60 ? "...'" : "'"));
}

SearchResult solve(const StripsTask& task, const SolveOptions& options) {
    validate_limits(options.limits);
    if (const char* limit = hit_before_start(options.limits)) {
        SearchResult result;
        result.status = SearchStatus::limit_reached;
        result.stats.limit = limit;
        result.stats.parse_time = task.parse_time();
        result.stats.grounding_time = task.grounding_time();
        result.stats.warnings = task.warnings();
        return result;
    }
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
    validate_limits(options.limits);
    std::vector<SearchResult> results(tasks.size());
    actmap::detail::parallel_for(tasks.size(),
                                 [&](std::size_t i) { results[i] = solve(*tasks[i], options); });
    return results;
}

} // namespace actmap::planning
