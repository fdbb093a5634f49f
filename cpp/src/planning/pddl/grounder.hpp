#pragma once
// Relaxed-reachability grounding of a LiftedTask into a StripsTask.

#include "actmap/planning/task/strips_task.hpp"
#include "planning/pddl/lifted_task.hpp"

namespace actmap::planning::pddl {

/// Grounds the actions reachable in the delete relaxation, folds static facts away and returns
/// the integer task. Facts and operators come out in discovery order (deterministic).
StripsTask ground(const LiftedTask& task);

} // namespace actmap::planning::pddl
