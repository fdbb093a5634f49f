#pragma once
/// \file
/// Operators that no reachable state can apply, and a task without them.
///
/// An operator two of whose preconditions are mutex (h^2, see Mutexes) is never applicable in
/// a reachable state, so leaving it out changes no plan and no state the search can reach. It
/// does change the delete relaxation, where such an operator *is* applicable: in barman,
/// (fill-shot ?s ?i ?h1 ?h2 ?d) grounded with ?h1 = ?h2 needs (holding left s) and
/// (handempty left) at once, so the relaxed plans (FF) fill a shot with one hand and never
/// free the other, and the landmarks' first achievers include it. Fast Downward's translator
/// never creates these operators: both preconditions are values of one finite-domain
/// variable (a hand holds one thing or is empty), and an operator that needs two values of a
/// variable is dropped. A grounded STRIPS task has no variables; h^2 finds the same
/// conflicts (every mutex such an invariant gives, see Mutexes).

#include "actmap/planning/heuristics/mutexes.hpp"
#include "actmap/planning/task/strips_task.hpp"

#include <vector>

namespace actmap::planning {

/// Operators of `task` with two preconditions that are mutex in `mutexes` (computed for
/// `task`), by increasing id. Empty when the mutexes could not be computed.
std::vector<int> impossible_operators(const StripsTask& task, const Mutexes& mutexes);

/// `task` without the operators in `drop` (increasing ids); `kept[i]` receives the id in
/// `task` of the result's operator i. Facts (and their ids), initial state, goal, operator
/// names, warnings and times are those of `task`.
StripsTask without_operators(const StripsTask& task, const std::vector<int>& drop,
                             std::vector<int>& kept);

} // namespace actmap::planning
