#pragma once
/// \file
/// The FF heuristic (Hoffmann & Nebel 2001) as in Fast Downward: h_add best supporters, the
/// relaxed plan's length as h (unit cost), preferred operators = relaxed-plan operators
/// applicable in the state.
///
/// The best supporters depend only on the state's facts that trigger an operator (are the
/// precondition of one with add effects; RelaxedExploration::triggers()): in a coverage task
/// only the robot's position, the (actuated) facts being no operator's precondition. So the
/// supporters of an exploration are kept, per such *projection* of the state, in a bounded
/// cache, and a later state with the same projection extracts its relaxed plan from them
/// without exploring again: the same h and preferred operators, since the exploration it skips
/// would have made the same choices. The cache turns itself off on tasks where projections
/// rarely repeat.

#include "actmap/planning/heuristics/heuristic.hpp"
#include "actmap/planning/heuristics/relaxed_exploration.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace actmap::planning {

/// FF heuristic with preferred operators.
class FFHeuristic : public Heuristic {
  public:
    /// Bytes the supporter cache holds at most by default.
    static constexpr std::size_t default_cache_bytes = std::size_t{32} << 20;
    /// Binds the heuristic to `task` (which must outlive it); the supporter cache holds at most
    /// `cache_bytes` (too little for 64 entries: no cache).
    explicit FFHeuristic(const StripsTask& task, std::size_t cache_bytes = default_cache_bytes);
    /// Length of the relaxed plan from `state`, or dead_end.
    int compute(StateView state) override;
    /// Evaluations answered from the supporter cache so far (no exploration).
    long long cache_hits() const { return hits_; }
    /// True while the supporter cache is in use.
    bool cache_enabled() const { return enabled_; }

  private:
    int lookup(StateView state);
    int store();
    void add_preferred(StateView state);
    template <typename Code> int plan_from(const Code* codes);

    const StripsTask& task_;
    RelaxedExploration exploration_;
    std::vector<int> open_goals_, plan_;

    // Supporter cache: per entry the projection's words (the key), whether its exploration ran
    // to the end, and per fact a code: 0 true, 1 not settled (unreachable when complete), else
    // 2 + the supporter's index among the fact's achievers (1, 2 or 4 bytes per code).
    std::vector<int> achiever_begin_, achievers_;
    std::vector<int> add_index_begin_, add_index_; // per add effect: its op's index there
    /// An achiever as the relaxed-plan walk needs it (parallel to achievers_).
    struct Slot {
        int op;
        int pre;        // the single precondition, or kNoPre / kMultiPre
        bool multi_add; // several add effects: the walk must mark the operator itself
    };
    static constexpr int kNoPre = -1, kMultiPre = -2;
    std::vector<Slot> slots_;
    int width_ = 1;
    int words_ = 0;
    std::size_t entry_bytes_ = 0;
    int capacity_ = 0, entries_ = 0, next_ = 0;
    std::vector<std::uint64_t> keys_, key_, hashes_;
    std::vector<std::uint8_t> codes_;
    std::vector<char> complete_;
    std::unordered_map<std::uint64_t, int> index_; // hash -> entry
    std::vector<std::uint32_t> fact_mark_, op_mark_;
    std::uint32_t mark_ = 0;
    std::vector<int> stack_;
    bool enabled_ = false;
    long long evaluations_ = 0, hits_ = 0;
};

} // namespace actmap::planning
