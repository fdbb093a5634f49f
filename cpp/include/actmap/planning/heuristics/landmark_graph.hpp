#pragma once
/// \file
/// Fact and disjunctive landmarks of a task, found by backchaining from the goal (after
/// Richter, Helmert & Westphal's RHW method as used by LAMA, with every achiever instead of
/// only the possible first achievers: no relaxed exploration per landmark, so building the graph
/// stays linear in the task).
///
/// A landmark is a set of facts, one of which must hold at some point of every plan (a fact
/// landmark when the set has one fact). Starting from the goal facts, for each landmark L not
/// true initially: (1) every fact shared by the preconditions of all operators that achieve L
/// is a fact landmark ordered before L (greedy-necessary); (2) if every achiever has a
/// precondition with the same predicate, the set of those preconditions is a disjunctive
/// landmark (kept when it has at most four facts), ordered before L.

#include "actmap/planning/task/strips_task.hpp"

#include <vector>

namespace actmap::planning {

/// Landmarks and their greedy-necessary orderings.
class LandmarkGraph {
  public:
    /// Builds the graph for `task`.
    explicit LandmarkGraph(const StripsTask& task);
    /// Number of landmarks.
    int size() const { return static_cast<int>(facts_begin_.size()) - 1; }
    /// The facts of landmark i (any one of them achieves it).
    IdRange facts(int i) const {
        return IdRange{facts_.data() + facts_begin_[i], facts_.data() + facts_begin_[i + 1]};
    }
    /// True when landmark i is a goal fact.
    bool is_goal(int i) const { return is_goal_[i] != 0; }
    /// Landmarks that must come after landmark i (greedy-necessary orderings i -> j).
    const std::vector<int>& children(int i) const { return children_[i]; }
    /// Landmarks that contain a fact, by fact.
    IdRange landmarks_of(int fact) const {
        return IdRange{of_fact_.data() + of_fact_begin_[fact],
                       of_fact_.data() + of_fact_begin_[fact + 1]};
    }

  private:
    std::vector<int> facts_begin_{0}, facts_;
    std::vector<char> is_goal_;
    std::vector<std::vector<int>> children_;
    std::vector<int> of_fact_begin_, of_fact_;
};

} // namespace actmap::planning
