#include "actmap/planning/heuristics/relaxed_exploration.hpp"

#include <algorithm>
#include <functional>
#include <limits>

namespace actmap::planning {

namespace {
constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max() / 4;
constexpr std::int64_t kCap = std::numeric_limits<int>::max() / 2; // h_add sums saturate here
constexpr std::int64_t kMaxBucket = 1 << 16; // larger costs go to a heap
} // namespace

RelaxedExploration::RelaxedExploration(const StripsTask& task) : task_(task) {
    const int n = task.num_facts(), m = task.num_operators();
    num_pre_.resize(m);
    for (int op = 0; op < m; ++op) {
        num_pre_[op] = task.preconditions(op).size();
        if (num_pre_[op] == 0)
            no_pre_ops_.push_back(op);
    }
    fact_cost_.assign(n, kInf);
    op_cost_.assign(m, 0);
    supporter_.assign(n, -1);
    op_unsat_.assign(m, 0);
    done_.assign(n, 0);
    target_.assign(n, 0);
    fact_mark_.assign(n, 0);
    op_mark_.assign(m, 0);
}

void RelaxedExploration::start(RelaxedCostKind, const std::vector<int>* targets) {
    std::fill(fact_cost_.begin(), fact_cost_.end(), kInf);
    std::fill(supporter_.begin(), supporter_.end(), -1);
    std::copy(num_pre_.begin(), num_pre_.end(), op_unsat_.begin());
    std::fill(op_cost_.begin(), op_cost_.end(), 0);
    heap_.clear();
    for (std::size_t b = 0; b < buckets_.size() && queued_ > 0; ++b) {
        queued_ -= static_cast<long long>(buckets_[b].size());
        buckets_[b].clear();
    }
    queued_ = 0;
    bucket_ = 0;
    if (++stamp_ == 0) { // wrapped: reset the stamped arrays
        std::fill(done_.begin(), done_.end(), 0);
        std::fill(target_.begin(), target_.end(), 0);
        stamp_ = 1;
    }
    targets_left_ = -1; // no targets: explore everything
    if (targets) {
        targets_left_ = 0;
        for (int f : *targets)
            if (target_[f] != stamp_) {
                target_[f] = stamp_;
                ++targets_left_;
            }
    }
}

void RelaxedExploration::push(std::int64_t cost, int fact) {
    if (cost < kMaxBucket) {
        if (static_cast<std::size_t>(cost) >= buckets_.size())
            buckets_.resize(static_cast<std::size_t>(cost) * 2 + 1);
        buckets_[cost].push_back(fact);
        ++queued_;
    } else {
        heap_.push_back({cost, fact});
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
    }
}

bool RelaxedExploration::pop(std::int64_t& cost, int& fact) {
    // Same-cost facts come out last-in first-out, as in Fast Downward's bucket queue: the
    // tie-breaking decides best supporters, and so the relaxed plans, on plateaus.
    if (queued_ > 0) {
        while (buckets_[bucket_].empty())
            ++bucket_;
        fact = buckets_[bucket_].back();
        buckets_[bucket_].pop_back();
        cost = static_cast<std::int64_t>(bucket_);
        --queued_;
        return true;
    }
    if (heap_.empty())
        return false;
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    cost = heap_.back().first;
    fact = heap_.back().second;
    heap_.pop_back();
    return true;
}

void RelaxedExploration::seed(int fact) {
    if (fact_cost_[fact] != 0) {
        fact_cost_[fact] = 0;
        push(0, fact);
    }
}

void RelaxedExploration::relax(int op, std::int64_t cost) {
    for (int f : task_.add_effects(op)) {
        if (cost < fact_cost_[f]) {
            fact_cost_[f] = cost;
            supporter_[f] = op;
            push(cost, f);
        }
    }
}

void RelaxedExploration::run(RelaxedCostKind kind) {
    for (int op : no_pre_ops_)
        relax(op, 1);
    if (targets_left_ == 0)
        return;
    const bool add = kind == RelaxedCostKind::add;
    std::int64_t c = 0;
    int f = 0;
    while (pop(c, f)) {
        if (done_[f] == stamp_ || c > fact_cost_[f])
            continue;
        done_[f] = stamp_;
        if (target_[f] == stamp_ && --targets_left_ == 0)
            return;
        for (int op : task_.operators_with_precondition(f)) {
            std::int64_t& oc = op_cost_[op];
            oc = add ? std::min(oc + c, kCap) : std::max(oc, c);
            if (--op_unsat_[op] == 0)
                relax(op, oc + 1);
        }
    }
}

void RelaxedExploration::explore(StateView state, RelaxedCostKind kind,
                                 const std::vector<int>* targets) {
    start(kind, targets);
    const int words = state_words(task_.num_facts());
    for (int w = 0; w < words; ++w) {
        for (std::uint64_t bits = state.words[w]; bits; bits &= bits - 1)
            seed(w * 64 + __builtin_ctzll(bits));
    }
    run(kind);
}

void RelaxedExploration::explore(const std::vector<int>& true_facts, RelaxedCostKind kind,
                                 const std::vector<int>* targets) {
    start(kind, targets);
    for (int f : true_facts)
        seed(f);
    run(kind);
}

int RelaxedExploration::cost(int fact) const {
    return fact_cost_[fact] >= kInf ? unreachable : static_cast<int>(fact_cost_[fact]);
}

int RelaxedExploration::relaxed_plan(const int* goals, int num_goals, std::vector<int>* plan) {
    if (++mark_stamp_ == 0) {
        std::fill(fact_mark_.begin(), fact_mark_.end(), 0);
        std::fill(op_mark_.begin(), op_mark_.end(), 0);
        mark_stamp_ = 1;
    }
    int count = 0;
    stack_.assign(goals, goals + num_goals);
    while (!stack_.empty()) {
        const int f = stack_.back();
        stack_.pop_back();
        if (fact_mark_[f] == mark_stamp_)
            continue;
        fact_mark_[f] = mark_stamp_;
        const int op = supporter_[f];
        if (op < 0 || op_mark_[op] == mark_stamp_)
            continue;
        op_mark_[op] = mark_stamp_;
        ++count;
        if (plan)
            plan->push_back(op);
        for (int p : task_.preconditions(op))
            if (fact_mark_[p] != mark_stamp_ && supporter_[p] >= 0)
                stack_.push_back(p);
    }
    return count;
}

} // namespace actmap::planning
