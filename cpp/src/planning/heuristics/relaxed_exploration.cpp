#include "actmap/planning/heuristics/relaxed_exploration.hpp"

#include <algorithm>
#include <functional>
#include <limits>

namespace actmap::planning {

namespace {
constexpr int kInf = std::numeric_limits<int>::max();
constexpr int kCap = 1 << 29;       // h_add sums saturate here (no overflow when adding)
constexpr int kMaxBucket = 1 << 16; // larger costs go to a heap
} // namespace

RelaxedExploration::RelaxedExploration(const StripsTask& task)
    : task_(task), num_facts_(task.num_facts()) {
    const int n = task.num_facts(), m = task.num_operators();
    add_begin_.reserve(m + 1);
    add_begin_.push_back(0);
    pre_begin_.reserve(m + 1);
    pre_begin_.push_back(0);
    ops_.resize(m);
    for (int op = 0; op < m; ++op) {
        IdRange add = task.add_effects(op), pre = task.preconditions(op);
        add_.insert(add_.end(), add.begin(), add.end());
        add_begin_.push_back(static_cast<int>(add_.size()));
        pre_.insert(pre_.end(), pre.begin(), pre.end());
        pre_begin_.push_back(static_cast<int>(pre_.size()));
        ops_[op] = OpState{pre.size(), 0};
        if (pre.size() > 1 && !add.empty()) {
            multi_pre_ops_.push_back(op);
            multi_pre_count_.push_back(pre.size());
        }
        if (pre.empty() && !add.empty())
            no_pre_ops_.push_back(op);
    }
    // Triggers in operator order per fact (the order decides ties, so it stays the task's).
    trigger_begin_.reserve(n + 1);
    trigger_begin_.push_back(0);
    for (int f = 0; f < n; ++f) {
        for (int op : task.operators_with_precondition(f)) {
            const int num_add = add_begin_[op + 1] - add_begin_[op];
            if (num_add == 0)
                continue;
            const int num_pre = pre_begin_[op + 1] - pre_begin_[op];
            int kind = num_pre > 1 ? kMultiPre : (num_add == 1 ? add_[add_begin_[op]] : kSinglePre);
            if (kind >= 0 && task.operators_with_precondition(kind).empty())
                kind = kSinkBase - kind; // its add triggers nothing: settled when reached
            triggers_.push_back(Trigger{op, kind});
        }
        trigger_begin_.push_back(static_cast<int>(triggers_.size()));
    }
    triggers_mask_.assign(static_cast<std::size_t>(state_words(n)), 0);
    for (int f = 0; f < n; ++f)
        if (trigger_begin_[f + 1] > trigger_begin_[f])
            triggers_mask_[f >> 6] |= std::uint64_t(1) << (f & 63);
    fact_cost_.assign(n, kInf);
    supporter_.assign(n, -1);
    done_.assign(n, 0);
    target_.assign(n, 0);
    fact_mark_.assign(n, 0);
    op_mark_.assign(m, 0);
}

void RelaxedExploration::start(const std::vector<int>* targets) {
    std::fill(fact_cost_.begin(), fact_cost_.end(), kInf);
    std::fill(supporter_.begin(), supporter_.end(), -1);
    for (std::size_t i = 0; i < multi_pre_ops_.size(); ++i)
        ops_[multi_pre_ops_[i]] = OpState{multi_pre_count_[i], 0};
    heap_.clear();
    if (queued_ > 0)
        for (auto& b : buckets_)
            b.clear();
    queued_ = 0;
    bucket_ = 0;
    exhausted_ = false;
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

// The common case (a bucket that exists) stays small enough to be inlined into run().
inline void RelaxedExploration::push(int cost, int fact) {
    if (static_cast<std::size_t>(cost) < buckets_.size()) {
        buckets_[cost].push_back(fact);
        ++queued_;
    } else {
        push_slow(cost, fact);
    }
}

void RelaxedExploration::push_slow(int cost, int fact) {
    if (cost < kMaxBucket) {
        // Never beyond kMaxBucket: the fast path in push() then keeps larger costs in the heap,
        // which pop() serves only once the buckets are empty.
        buckets_.resize(std::min<std::size_t>(static_cast<std::size_t>(cost) * 2 + 1, kMaxBucket));
        buckets_[cost].push_back(fact);
        ++queued_;
    } else {
        heap_.push_back({cost, fact});
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
    }
}

inline bool RelaxedExploration::pop(int& cost, int& fact) {
    // Same-cost facts come out last-in first-out, as in Fast Downward's bucket queue: the
    // tie-breaking decides best supporters, and so the relaxed plans, on plateaus.
    if (queued_ > 0) {
        while (buckets_[bucket_].empty())
            ++bucket_;
        fact = buckets_[bucket_].back();
        buckets_[bucket_].pop_back();
        cost = bucket_;
        --queued_;
        return true;
    }
    if (heap_.empty()) {
        exhausted_ = true;
        return false;
    }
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

inline void RelaxedExploration::relax(int op, int cost) {
    const int* a = add_.data() + add_begin_[op];
    const int* end = add_.data() + add_begin_[op + 1];
    for (; a != end; ++a) {
        const int f = *a;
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
    const Trigger* triggers = triggers_.data();
    const int* trigger_begin = trigger_begin_.data();
    OpState* ops = ops_.data();
    int* fact_cost = fact_cost_.data();
    int c = 0, f = 0;
    while (pop(c, f)) {
        if (done_[f] == stamp_ || c > fact_cost[f])
            continue;
        done_[f] = stamp_;
        if (target_[f] == stamp_ && --targets_left_ == 0)
            return;
        const int next = c + 1; // unit cost; a single precondition's cost is the sum and max
        for (int i = trigger_begin[f], e = trigger_begin[f + 1]; i < e; ++i) {
            const Trigger t = triggers[i];
            if (t.add >= 0) {
                if (next < fact_cost[t.add]) {
                    fact_cost[t.add] = next;
                    supporter_[t.add] = t.op;
                    push(next, t.add);
                }
            } else if (t.add <= kSinkBase) {
                // A fact that triggers nothing, reached at the least cost any fact can still
                // get (c + 1, c being the smallest in the queue): final now, so it is settled
                // without a round trip through the queue (the others' order is unchanged).
                const int g = kSinkBase - t.add;
                if (next < fact_cost[g]) {
                    fact_cost[g] = next;
                    supporter_[g] = t.op;
                    done_[g] = stamp_;
                    if (target_[g] == stamp_ && --targets_left_ == 0)
                        return;
                }
            } else if (t.add == kSinglePre) {
                relax(t.op, next);
            } else {
                OpState& s = ops[t.op];
                s.cost = add ? std::min(s.cost + c, kCap) : std::max(s.cost, c);
                if (--s.unsat == 0)
                    relax(t.op, s.cost + 1);
            }
        }
    }
}

void RelaxedExploration::explore(StateView state, RelaxedCostKind kind,
                                 const std::vector<int>* targets) {
    start(targets);
    const int words = state_words(num_facts_);
    for (int w = 0; w < words; ++w) {
        for (std::uint64_t bits = state.words[w]; bits; bits &= bits - 1)
            seed(w * 64 + __builtin_ctzll(bits));
    }
    run(kind);
}

void RelaxedExploration::explore_triggering(StateView state, RelaxedCostKind kind,
                                            const std::vector<int>* targets) {
    start(targets);
    const int words = state_words(num_facts_);
    for (int w = 0; w < words; ++w) {
        for (std::uint64_t bits = state.words[w] & triggers_mask_[w]; bits; bits &= bits - 1)
            seed(w * 64 + __builtin_ctzll(bits));
    }
    run(kind);
}

void RelaxedExploration::explore(const std::vector<int>& true_facts, RelaxedCostKind kind,
                                 const std::vector<int>* targets) {
    start(targets);
    for (int f : true_facts)
        seed(f);
    run(kind);
}

int RelaxedExploration::cost(int fact) const {
    return fact_cost_[fact] == kInf ? unreachable : fact_cost_[fact];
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
        for (int i = pre_begin_[op]; i < pre_begin_[op + 1]; ++i) {
            const int p = pre_[i];
            if (fact_mark_[p] != mark_stamp_ && supporter_[p] >= 0)
                stack_.push_back(p);
        }
    }
    return count;
}

} // namespace actmap::planning
