#pragma once
/// \file
/// LAMA's landmark-count heuristic over a LandmarkGraph: landmarks not yet reached on the path
/// to the state, plus reached ones that are needed again (goal landmarks that are false, and
/// landmarks that are false while a landmark ordered after them is not reached yet). It is
/// path-dependent: the search reports every new state with its parent (notify_state), and the
/// reached set is inherited from the parent plus the landmarks true in the state. It offers
/// no preferred operators (as in lama-first: pref=false).

#include "actmap/planning/heuristics/heuristic.hpp"
#include "actmap/planning/heuristics/landmark_graph.hpp"

#include <cstdint>
#include <vector>

namespace actmap::planning {

/// Landmark count with path-dependent reached sets (one bit set per state).
class LandmarkCountHeuristic : public Heuristic {
  public:
    /// Builds the landmark graph of `task` (which must outlive the heuristic).
    explicit LandmarkCountHeuristic(const StripsTask& task);
    /// Records the reached landmarks of a new state (parent -1 for the initial state).
    void notify_state(int state_id, int parent_id, StateView state) override;
    /// Landmarks still to reach or needed again in the state last notified.
    int compute(StateView state) override;
    /// The landmarks used.
    const LandmarkGraph& graph() const { return graph_; }

  private:
    bool reached(int lm) const { return (reached_[base_ + (lm >> 6)] >> (lm & 63)) & 1u; }

    LandmarkGraph graph_;
    int words_;
    std::vector<std::uint64_t> reached_; // words_ per state id
    std::size_t base_ = 0;               // offset of the current state's bits
    std::vector<char> true_now_;
};

} // namespace actmap::planning
