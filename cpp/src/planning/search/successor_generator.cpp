#include "actmap/planning/search/successor_generator.hpp"

#include <algorithm>

namespace actmap::planning {

SuccessorGenerator::SuccessorGenerator(const StripsTask& task) : task_(task) {
    // File each operator under its precondition with the fewest operators (the rarest fact
    // is true in the fewest states, so it prunes most).
    const int n = task.num_facts(), m = task.num_operators();
    std::vector<int> key(m, -1);
    by_fact_begin_.assign(n + 1, 0);
    for (int op = 0; op < m; ++op) {
        IdRange pre = task.preconditions(op);
        if (pre.empty()) {
            always_.push_back(op);
            continue;
        }
        int best = pre[0];
        for (int f : pre)
            if (task.operators_with_precondition(f).size() <
                task.operators_with_precondition(best).size())
                best = f;
        key[op] = best;
        ++by_fact_begin_[best + 1];
    }
    for (int f = 0; f < n; ++f)
        by_fact_begin_[f + 1] += by_fact_begin_[f];
    by_fact_.assign(by_fact_begin_[n], 0);
    std::vector<int> fill(by_fact_begin_.begin(), by_fact_begin_.end() - 1);
    for (int op = 0; op < m; ++op)
        if (key[op] >= 0)
            by_fact_[fill[key[op]]++] = op;
}

bool SuccessorGenerator::is_applicable(int op, StateView state) const {
    for (int f : task_.preconditions(op))
        if (!state.has(f))
            return false;
    for (int f : task_.negative_preconditions(op))
        if (state.has(f))
            return false;
    return true;
}

void SuccessorGenerator::applicable(StateView state, std::vector<int>& ops) const {
    ops.clear();
    for (int op : always_)
        if (is_applicable(op, state))
            ops.push_back(op);
    const int words = state_words(task_.num_facts());
    for (int w = 0; w < words; ++w) {
        for (std::uint64_t bits = state.words[w]; bits; bits &= bits - 1) {
            const int f = w * 64 + __builtin_ctzll(bits);
            for (int i = by_fact_begin_[f]; i < by_fact_begin_[f + 1]; ++i)
                if (is_applicable(by_fact_[i], state))
                    ops.push_back(by_fact_[i]);
        }
    }
    std::sort(ops.begin(), ops.end());
}

} // namespace actmap::planning
