#pragma once
/// \file
/// Fact and disjunctive landmarks of a task with their orderings, after Richter, Helmert &
/// Westphal's RHW method as LAMA uses it (Fast Downward's lm_reasonable_orders_hps(lm_rhw())).
///
/// A landmark is a set of facts, one of which must hold at some point of every plan (a fact
/// landmark when the set has one fact). Starting from the goal facts, for each landmark L not
/// true initially, the *first achievers* of L are the operators that add a fact of L and whose
/// preconditions can all be reached (in the delete relaxation, from the initial state) without
/// any operator that adds L: every plan makes L true for the first time with one of them. Then
/// (1) every fact shared by the preconditions of all first achievers is a fact landmark
/// greedy-necessarily ordered before L (it holds whenever L is first made true); (2) if every
/// first achiever has a precondition with the same predicate, the set of those preconditions is
/// a disjunctive landmark (kept when it has at most four facts), ordered the same way.
///
/// Reasonable orderings A ->r B (Hoffmann, Porteous & Sebastia 2004, as Fast Downward
/// approximates them): B should not be made true before A, because achieving A would destroy B.
/// They are inserted between fact landmarks when A "interferes" with B: A and B are mutex, or
/// all operators that add A share another add effect E that is mutex with B, or (the STRIPS
/// form of the same) all operators that add A delete B. Candidates are, for a goal landmark B,
/// every other fact landmark, and otherwise the other greedy-necessary parents (and their
/// ancestors) of B's greedy-necessary children. Unlike Fast Downward, B never holds initially:
/// measured over the IPC suite, orderings into goals that hold from the start (depot: a crate
/// already on its goal crate) cost more plateaus than they saved (depot p05: 2,134 expansions
/// without them, 240,000 with). Fast Downward reads mutexes off its translator's invariants; a
/// STRIPS task shows none, so they come from h^2 reachability (Mutexes), which finds those of
/// the invariants (blocks' clear/on, a hoist lifting one crate) and skips tasks too large for
/// it (then only the delete test remains).
///
/// Finding first achievers: an achiever whose preconditions the h_max best supporters from the
/// initial state reach without adding L is a first achiever (one exploration for the whole
/// task, then a walk of the supporter graph per landmark). Only when that does not settle every
/// achiever of L does an exact relaxed exploration without L's achievers run, O(task) each;
/// once their total work passes a fixed budget, such landmarks take all their achievers as first
/// achievers (sound, weaker). Coverage tasks with thousands of goals are settled by the walk.
/// Whether a landmark has any first achiever also feeds the landmark-count heuristic's dead-end
/// test (a future landmark that is not past and has none).

#include "actmap/planning/heuristics/mutexes.hpp"
#include "actmap/planning/task/strips_task.hpp"

#include <vector>

namespace actmap::planning {

/// Landmarks, their greedy-necessary and reasonable orderings, and which have achievers.
class LandmarkGraph {
  public:
    /// Builds the graph for `task`. The reasonable orderings use `mutexes` when given (they
    /// must be of `task`, or of a task with the same facts and reachable states, e.g. one
    /// without_operators() left out impossible operators of), otherwise computed here.
    explicit LandmarkGraph(const StripsTask& task, const Mutexes* mutexes = nullptr);
    /// Number of landmarks.
    int size() const { return static_cast<int>(facts_begin_.size()) - 1; }
    /// The facts of landmark i (any one of them achieves it).
    IdRange facts(int i) const {
        return IdRange{facts_.data() + facts_begin_[i], facts_.data() + facts_begin_[i + 1]};
    }
    /// True when landmark i is a goal fact.
    bool is_goal(int i) const { return is_goal_[i] != 0; }
    /// True when a fact of landmark i holds in the initial state.
    bool is_initially_true(int i) const { return initially_true_[i] != 0; }
    /// Landmarks greedy-necessarily ordered after landmark i (i must hold right before each
    /// of them is first made true).
    const std::vector<int>& children(int i) const { return children_[i]; }
    /// Landmarks greedy-necessarily ordered before landmark i.
    const std::vector<int>& parents(int i) const { return parents_[i]; }
    /// Landmarks reasonably ordered after landmark i (i ->r j).
    const std::vector<int>& reasonable_children(int i) const { return reasonable_children_[i]; }
    /// True when some operator adds a fact of landmark i.
    bool has_achiever(int i) const { return has_achiever_[i] != 0; }
    /// True when some operator can make landmark i true for the first time (false: no plan
    /// reaches it, so a state that still needs it first is a dead end).
    bool has_first_achiever(int i) const { return has_first_achiever_[i] != 0; }
    /// Landmarks that contain a fact, by fact.
    IdRange landmarks_of(int fact) const {
        return IdRange{of_fact_.data() + of_fact_begin_[fact],
                       of_fact_.data() + of_fact_begin_[fact + 1]};
    }
    /// Number of reasonable orderings.
    int num_reasonable_orderings() const { return num_reasonable_; }
    /// Number of mutex pairs the reasonable orderings were computed with (see Mutexes).
    long long num_mutex_pairs() const { return num_mutex_pairs_; }

  private:
    void add_reasonable_orderings(const StripsTask& task, const std::vector<int>& ach_begin,
                                  const std::vector<int>& ach, const Mutexes& mutexes);

    std::vector<int> facts_begin_{0}, facts_;
    std::vector<char> is_goal_, initially_true_, has_achiever_, has_first_achiever_;
    std::vector<std::vector<int>> children_, parents_, reasonable_children_;
    std::vector<int> of_fact_begin_, of_fact_;
    int num_reasonable_ = 0;
    long long num_mutex_pairs_ = 0;
};

} // namespace actmap::planning
