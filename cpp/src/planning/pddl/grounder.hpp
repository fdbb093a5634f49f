#pragma once
// Relaxed-reachability grounding of a LiftedTask into a StripsTask.

#include "actmap/planning/task/strips_task.hpp"
#include "planning/pddl/lifted_task.hpp"

#include <atomic>
#include <chrono>
#include <optional>

namespace actmap::planning::pddl {

/// What stops grounding early: a deadline (GroundingTimeout) and a stop flag (GroundingStopped).
struct GroundingLimits {
    std::optional<std::chrono::steady_clock::time_point> deadline;
    const std::atomic<bool>* stop = nullptr;
};

/// Grounds the actions reachable in the delete relaxation, folds static facts away and returns
/// the integer task (facts in discovery order, operators in name order: deterministic). It
/// checks `limits` as it goes and throws GroundingTimeout / GroundingStopped when one is hit.
StripsTask ground(const LiftedTask& task, const GroundingLimits& limits = {});

} // namespace actmap::planning::pddl
