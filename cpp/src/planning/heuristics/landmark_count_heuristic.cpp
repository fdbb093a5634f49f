#include "actmap/planning/heuristics/landmark_count_heuristic.hpp"

#include <algorithm>

namespace actmap::planning {

LandmarkCountHeuristic::LandmarkCountHeuristic(const StripsTask& task, bool preferred_operators)
    : task_(task), graph_(task), preferred_operators_(preferred_operators),
      words_(std::max(1, (graph_.size() + 63) / 64)), true_now_(words_, 0) {
    for (int lm = 0; lm < graph_.size(); ++lm) {
        if (graph_.is_goal(lm))
            goal_landmarks_.push_back(lm);
        for (int child : graph_.children(lm))
            gn_.emplace_back(lm, child);
        for (int child : graph_.reasonable_children(lm))
            reasonable_.emplace_back(lm, child);
    }
    if (preferred_operators_) {
        const int n = task.num_facts();
        ach_begin_.assign(n + 1, 0);
        for (int op = 0; op < task.num_operators(); ++op)
            for (int f : task.add_effects(op))
                ++ach_begin_[f + 1];
        for (int f = 0; f < n; ++f)
            ach_begin_[f + 1] += ach_begin_[f];
        ach_.resize(ach_begin_[n]);
        std::vector<int> fill(ach_begin_.begin(), ach_begin_.end() - 1);
        for (int op = 0; op < task.num_operators(); ++op)
            for (int f : task.add_effects(op))
                ach_[fill[f]++] = op;
    }
}

void LandmarkCountHeuristic::notify_state(int state_id, int parent_id, StateView state) {
    const std::size_t stride = 2 * static_cast<std::size_t>(words_);
    const std::size_t need = (static_cast<std::size_t>(state_id) + 1) * stride;
    if (bits_.size() < need)
        bits_.resize(std::max(need, bits_.size() * 2), 0);
    base_ = static_cast<std::size_t>(state_id) * stride;
    std::uint64_t* past = bits_.data() + base_;
    std::uint64_t* future = past + words_;
    std::fill(true_now_.begin(), true_now_.end(), 0);
    for (int lm = 0; lm < graph_.size(); ++lm)
        for (int f : graph_.facts(lm))
            if (state.has(f)) {
                set(true_now_.data(), lm);
                break;
            }
    // The bits of a state are written once, when it is first reached (no reopening).
    if (parent_id < 0) {
        for (int w = 0; w < words_; ++w) {
            past[w] = true_now_[w];
            future[w] = ~true_now_[w];
        }
        // As in Fast Downward: a landmark true initially that has a parent is needed again.
        for (const auto& [tail, head] : gn_)
            if (test(true_now_.data(), head))
                set(future, head);
        for (const auto& [tail, head] : reasonable_)
            if (test(true_now_.data(), head))
                set(future, head);
    } else {
        const std::uint64_t* parent = bits_.data() + static_cast<std::size_t>(parent_id) * stride;
        for (int w = 0; w < words_; ++w) {
            past[w] = parent[w] | true_now_[w];
            future[w] = parent[words_ + w] & ~true_now_[w];
        }
        for (int lm : goal_landmarks_)
            if (!test(true_now_.data(), lm))
                set(future, lm);
        for (const auto& [tail, head] : gn_)
            if (!test(past, head) && !test(true_now_.data(), tail))
                set(future, tail);
        for (const auto& [tail, head] : reasonable_)
            if (!test(past, tail))
                set(future, head);
    }
    // Bits past the last landmark stay clear so that counting may use whole words.
    if (const int extra = words_ * 64 - graph_.size(); extra > 0)
        future[words_ - 1] &= ~std::uint64_t(0) >> extra;
}

int LandmarkCountHeuristic::compute(StateView state) {
    preferred_.clear();
    const std::uint64_t* past = bits_.data() + base_;
    const std::uint64_t* future = past + words_;
    int h = 0;
    for (int w = 0; w < words_; ++w) {
        for (std::uint64_t bits = future[w]; bits; bits &= bits - 1) {
            const int lm = w * 64 + __builtin_ctzll(bits);
            ++h;
            if (test(past, lm) ? !graph_.has_achiever(lm) : !graph_.has_first_achiever(lm))
                return dead_end;
        }
    }
    if (preferred_operators_ && h > 0) {
        for (int w = 0; w < words_; ++w)
            for (std::uint64_t bits = future[w]; bits; bits &= bits - 1) {
                const int lm = w * 64 + __builtin_ctzll(bits);
                for (int f : graph_.facts(lm))
                    for (int i = ach_begin_[f]; i < ach_begin_[f + 1]; ++i) {
                        const int op = ach_[i];
                        bool applicable = true;
                        for (int p : task_.preconditions(op))
                            if (!state.has(p)) {
                                applicable = false;
                                break;
                            }
                        for (int p : task_.negative_preconditions(op))
                            if (applicable && state.has(p))
                                applicable = false;
                        if (applicable)
                            preferred_.push_back(op);
                    }
            }
        std::sort(preferred_.begin(), preferred_.end());
        preferred_.erase(std::unique(preferred_.begin(), preferred_.end()), preferred_.end());
    }
    return h;
}

} // namespace actmap::planning
