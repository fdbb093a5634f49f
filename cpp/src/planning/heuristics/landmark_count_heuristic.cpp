#include "actmap/planning/heuristics/landmark_count_heuristic.hpp"

#include <algorithm>
#include <utility>

namespace actmap::planning {

LandmarkCountHeuristic::LandmarkCountHeuristic(const StripsTask& task, bool preferred_operators)
    : LandmarkCountHeuristic(task, LandmarkGraph(task), preferred_operators) {}

LandmarkCountHeuristic::LandmarkCountHeuristic(const StripsTask& task, LandmarkGraph graph,
                                               bool preferred_operators)
    : task_(task), graph_(std::move(graph)), preferred_operators_(preferred_operators),
      words_(std::max(1, (graph_.size() + 63) / 64)), true_now_(words_, 0) {
    for (int lm = 0; lm < graph_.size(); ++lm) {
        if (graph_.is_goal(lm))
            goal_landmarks_.push_back(lm);
        for (int child : graph_.children(lm))
            gn_.emplace_back(lm, child);
        for (int child : graph_.reasonable_children(lm))
            reasonable_.emplace_back(lm, child);
    }
    // Fact -> landmarks holding it (CSR), the facts of some landmark, the goal landmarks.
    const int n = task.num_facts();
    fact_words_ = state_words(n);
    lm_fact_mask_.assign(static_cast<std::size_t>(fact_words_), 0);
    lms_of_begin_.assign(n + 1, 0);
    for (int lm = 0; lm < graph_.size(); ++lm)
        for (int f : graph_.facts(lm))
            ++lms_of_begin_[f + 1];
    for (int f = 0; f < n; ++f)
        lms_of_begin_[f + 1] += lms_of_begin_[f];
    lms_of_.assign(lms_of_begin_[n], 0);
    std::vector<int> fill(lms_of_begin_.begin(), lms_of_begin_.end() - 1);
    for (int lm = 0; lm < graph_.size(); ++lm)
        for (int f : graph_.facts(lm)) {
            lms_of_[fill[f]++] = lm;
            lm_fact_mask_[f >> 6] |= std::uint64_t(1) << (f & 63);
        }
    goal_mask_.assign(words_, 0);
    for (int lm : goal_landmarks_)
        set(goal_mask_.data(), lm);
    if (preferred_operators_) {
        successors_ = std::make_unique<SuccessorGenerator>(task);
        future_fact_.assign(task.num_facts(), 0);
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
    // The landmarks true now, from the state's true landmark facts (fewer than the landmarks'
    // facts on a large task, and word-parallel where the state holds none).
    std::fill(true_now_.begin(), true_now_.end(), 0);
    for (int w = 0; w < fact_words_; ++w)
        for (std::uint64_t bits = state.words[w] & lm_fact_mask_[w]; bits; bits &= bits - 1) {
            const int f = w * 64 + __builtin_ctzll(bits);
            for (int i = lms_of_begin_[f]; i < lms_of_begin_[f + 1]; ++i)
                set(true_now_.data(), lms_of_[i]);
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
        for (int w = 0; w < words_; ++w)
            future[w] |= goal_mask_[w] & ~true_now_[w];
        for (const auto& [tail, head] : gn_)
            if (!test(past, head) && !test(true_now_.data(), tail))
                set(future, tail);
        for (const auto& [tail, head] : reasonable_)
            if (!test(past, tail))
                set(future, head);
    }
    // Bits past the last landmark stay clear so that counting may use whole words. A task with
    // no landmark at all (an empty goal) still has one word: all 64 bits are extra there, and
    // a shift by 64 is undefined (on x86 it kept every bit: a crash found by fuzzing).
    if (const int extra = words_ * 64 - graph_.size(); extra >= 64)
        future[words_ - 1] = 0;
    else if (extra > 0)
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
        if (++stamp_ == 0) {
            std::fill(future_fact_.begin(), future_fact_.end(), 0);
            stamp_ = 1;
        }
        for (int w = 0; w < words_; ++w)
            for (std::uint64_t bits = future[w]; bits; bits &= bits - 1)
                for (int f : graph_.facts(w * 64 + __builtin_ctzll(bits)))
                    future_fact_[f] = stamp_;
        successors_->applicable(state, applicable_); // sorted by id
        for (int op : applicable_)
            for (int f : task_.add_effects(op))
                if (future_fact_[f] == stamp_) {
                    preferred_.push_back(op);
                    break;
                }
    }
    return h;
}

} // namespace actmap::planning
