#pragma once
// Relaxed-reachability grounding of a LiftedTask into a StripsTask.

#include "actmap/planning/task/strips_task.hpp"
#include "planning/pddl/lifted_task.hpp"

#include <chrono>
#include <optional>

namespace actmap::planning::pddl {

/// Grounds the actions reachable in the delete relaxation, folds static facts away and returns
/// the integer task (facts in discovery order, operators in name order: deterministic). Past
/// `deadline` (if any) it throws GroundingTimeout.
StripsTask ground(const LiftedTask& task,
                  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt);

} // namespace actmap::planning::pddl
