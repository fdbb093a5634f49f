#pragma once
/// \file
/// Finds the operators applicable in a state without testing every operator: each operator is
/// filed under one of its preconditions, so only operators filed under true facts are tested.

#include "actmap/planning/task/state_view.hpp"
#include "actmap/planning/task/strips_task.hpp"

#include <vector>

namespace actmap::planning {

/// Applicable-operator lookup for one task.
class SuccessorGenerator {
  public:
    /// Builds the index for `task` (which must outlive this object).
    explicit SuccessorGenerator(const StripsTask& task);
    /// Replaces `ops` by the operators applicable in `state`, sorted by id.
    void applicable(StateView state, std::vector<int>& ops) const;
    /// True when `op` is applicable in `state`.
    bool is_applicable(int op, StateView state) const;

  private:
    const StripsTask& task_;
    std::vector<int> always_;        // operators without positive preconditions
    std::vector<int> by_fact_begin_; // CSR: operators filed under each fact
    std::vector<int> by_fact_;
};

} // namespace actmap::planning
