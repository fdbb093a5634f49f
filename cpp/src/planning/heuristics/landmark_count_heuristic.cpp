#include "actmap/planning/heuristics/landmark_count_heuristic.hpp"

#include <algorithm>

namespace actmap::planning {

LandmarkCountHeuristic::LandmarkCountHeuristic(const StripsTask& task)
    : graph_(task), words_(std::max(1, (graph_.size() + 63) / 64)), true_now_(graph_.size(), 0) {}

void LandmarkCountHeuristic::notify_state(int state_id, int parent_id, StateView state) {
    const std::size_t need = (static_cast<std::size_t>(state_id) + 1) * words_;
    if (reached_.size() < need)
        reached_.resize(std::max(need, reached_.size() * 2), 0);
    base_ = static_cast<std::size_t>(state_id) * words_;
    if (parent_id >= 0)
        std::copy_n(reached_.begin() + static_cast<std::size_t>(parent_id) * words_, words_,
                    reached_.begin() + base_);
    else
        std::fill_n(reached_.begin() + base_, words_, 0);
    std::fill(true_now_.begin(), true_now_.end(), 0);
    // The bits of a state are written once, when it is first reached (no reopening).
    for (int lm = 0; lm < graph_.size(); ++lm) {
        for (int f : graph_.facts(lm))
            if (state.has(f)) {
                true_now_[lm] = 1;
                reached_[base_ + (lm >> 6)] |= std::uint64_t(1) << (lm & 63);
                break;
            }
    }
}

int LandmarkCountHeuristic::compute(StateView) {
    int h = 0;
    for (int lm = 0; lm < graph_.size(); ++lm) {
        if (!reached(lm)) {
            ++h;
        } else if (!true_now_[lm]) {
            bool needed = graph_.is_goal(lm);
            for (int child : graph_.children(lm))
                needed = needed || !reached(child);
            h += needed;
        }
    }
    return h;
}

} // namespace actmap::planning
