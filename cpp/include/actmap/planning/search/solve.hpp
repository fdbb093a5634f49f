#pragma once
/// \file
/// One-call planning: FF heuristic + lazy greedy search (lama-first, unit cost) on a task, and
/// the same on several tasks in parallel threads. A task lama-first has not solved after
/// `second_search_after` expansions gets a second search beside it (see SolveOptions).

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
    /// Beyond lama-first, for tasks where its search stalls: once it has gone this many
    /// expansions without a new best heuristic value (and at least as many as it had done
    /// before that last progress), a second lazy search that also takes the landmark-count
    /// heuristic's preferred operators starts beside it, and the two take turns (one step
    /// each, the limits shared) until one of them ends. 0 = never (lama-first alone). Not
    /// used with `landmark_preferred`, other landmarks than `full`, or without preferred
    /// operators (the second search would repeat the first).
    long long second_search_after = 1000;
};

/// Solves `task` with lazy GBFS, FF (+ goal landmarks) under the given limits. Operators whose
/// preconditions are mutex are left out first (impossible_operators.hpp: the same reachable
/// states, a better-informed relaxation); the plan names operators of `task`. Throws
/// actmap::InputError for unusable limits (see validate_limits).
SearchResult solve(const StripsTask& task, const SolveOptions& options = {});

/// Solves every task in its own thread (at most actmap::worker_threads() at once).
/// The limits apply to each task; `options.limits.deadline` (and the stop flag) are shared, so
/// a deadline bounds the whole call even when tasks wait for a free thread. Once the stop
/// flag is raised, tasks not yet started end at once with limit "stopped". An exception thrown
/// for one task is rethrown here after every thread has joined.
std::vector<SearchResult> solve_many(const std::vector<const StripsTask*>& tasks,
                                     const SolveOptions& options = {});

} // namespace actmap::planning
