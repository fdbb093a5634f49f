#pragma once
/// \file
/// One-call planning: FF heuristic + lazy greedy search (lama-first, unit cost) on a task, and
/// the same on several tasks in parallel threads.

#include "actmap/planning/search/lazy_greedy_search.hpp"
#include "actmap/planning/search/search_limits.hpp"
#include "actmap/planning/search/search_result.hpp"
#include "actmap/planning/task/strips_task.hpp"

#include <string>
#include <vector>

namespace actmap::planning {

/// Which landmarks the landmark-count heuristic uses.
enum class Landmarks { none, goals, full };

/// The Landmarks named `name` ("none", "goals" or "full"), as the command line and the Python
/// API spell it; throws std::invalid_argument naming the choices otherwise.
Landmarks parse_landmarks(const std::string& name);

/// Options of solve().
struct SolveOptions {
    SearchLimits limits;      ///< time, expansion and memory limits
    LazySearchOptions search; ///< preferred operators and boost
    /// LAMA's second heuristic, with its own queues: landmark count over the landmark graph
    /// (`full`), over the goal facts only (`goals`, the goal-count heuristic), or none (FF alone).
    Landmarks landmarks = Landmarks::full;
    /// Preferred operators of the landmark-count heuristic too (operators that achieve a future
    /// landmark); lama-first leaves them out (pref=false), so the default does.
    bool landmark_preferred = false;
};

/// Solves `task` with lazy GBFS, FF (+ goal landmarks) under the given limits. Throws
/// actmap::InputError for unusable limits (see validate_limits).
SearchResult solve(const StripsTask& task, const SolveOptions& options = {});

/// Solves every task in its own thread (at most hardware_concurrency at once, at least one).
/// The limits apply to each task; `options.limits.deadline` (and the stop flag) are shared, so
/// a deadline bounds the whole call even when tasks wait for a free thread. Once the stop
/// flag is raised, tasks not yet started end at once with limit "stopped". An exception thrown
/// for one task is rethrown here after every thread has joined.
std::vector<SearchResult> solve_many(const std::vector<const StripsTask*>& tasks,
                                     const SolveOptions& options = {});

} // namespace actmap::planning
