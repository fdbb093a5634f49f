#pragma once
/// \file
/// Relaxed costs of single facts from the initial state, for the paper's "without EC"
/// assignment (each robot's estimated cost of each goal).

#include "actmap/planning/heuristics/relaxed_exploration.hpp"
#include "actmap/planning/task/strips_task.hpp"

#include <vector>

namespace actmap::planning {

/// For each fact, the length of the FF relaxed plan that reaches it alone from the initial
/// state (-1 when unreachable). Equal to running FF once per fact, but done with one h_add
/// exploration: the best supporters of a settled fact do not depend on the other targets.
std::vector<int> relaxed_plan_costs(const StripsTask& task, const std::vector<int>& facts);

/// h_add or h_max cost of each fact from the initial state (-1 when unreachable), from one
/// relaxed exploration.
std::vector<int> relaxed_costs(const StripsTask& task, RelaxedCostKind kind,
                               const std::vector<int>& facts);

} // namespace actmap::planning
