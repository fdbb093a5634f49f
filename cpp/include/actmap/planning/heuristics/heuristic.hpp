#pragma once
/// \file
/// The heuristic interface: a heuristic only computes h(state) (and, optionally, preferred
/// operators); it never searches.

#include "actmap/planning/task/state_view.hpp"

#include <limits>
#include <vector>

namespace actmap::planning {

/// Estimates the distance from a state to the goal.
class Heuristic {
  public:
    /// h value of states from which the goal is unreachable.
    static constexpr int dead_end = std::numeric_limits<int>::max();

    virtual ~Heuristic() = default;
    /// Tells a path-dependent heuristic that a new state was reached from `parent_id` (-1: the
    /// initial state); called once per state, before compute() on it. Others ignore it.
    virtual void notify_state(int /*state_id*/, int /*parent_id*/, StateView /*state*/) {}
    /// Computes h(state) (dead_end when the goal is unreachable) and the preferred operators.
    virtual int compute(StateView state) = 0;
    /// Operators the last compute() considers promising (sorted by id; may be empty).
    const std::vector<int>& preferred_operators() const { return preferred_; }

  protected:
    std::vector<int> preferred_;
};

} // namespace actmap::planning
