#pragma once
/// \file
/// The FF heuristic (Hoffmann & Nebel 2001) as in Fast Downward: h_add best supporters, the
/// relaxed plan's length as h (unit cost), preferred operators = relaxed-plan operators
/// applicable in the state.

#include "actmap/planning/heuristics/heuristic.hpp"
#include "actmap/planning/heuristics/relaxed_exploration.hpp"

namespace actmap::planning {

/// FF heuristic with preferred operators.
class FFHeuristic : public Heuristic {
  public:
    /// Binds the heuristic to `task` (which must outlive it).
    explicit FFHeuristic(const StripsTask& task);
    /// Length of the relaxed plan from `state`, or dead_end.
    int compute(StateView state) override;

  private:
    const StripsTask& task_;
    RelaxedExploration exploration_;
    std::vector<int> open_goals_, plan_;
};

} // namespace actmap::planning
