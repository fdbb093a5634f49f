#pragma once
/// \file
/// The goal-count heuristic: the number of goal facts that do not hold. It equals LAMA's
/// landmark-count heuristic restricted to the goal landmarks (a goal landmark that is false is
/// always counted, reached before or not), so it needs no landmark graph and no path
/// information. It offers no preferred operators (LAMA's landmark heuristic does not either in
/// lama-first: pref=false).

#include "actmap/planning/heuristics/heuristic.hpp"
#include "actmap/planning/task/strips_task.hpp"

namespace actmap::planning {

/// Number of positive and negative goal facts not satisfied in the state.
class GoalCountHeuristic : public Heuristic {
  public:
    /// Binds the heuristic to `task` (which must outlive it).
    explicit GoalCountHeuristic(const StripsTask& task) : task_(task) {}
    /// Unsatisfied goal facts.
    int compute(StateView state) override;

  private:
    const StripsTask& task_;
};

} // namespace actmap::planning
