#include "actmap/planning/task/strips_task.hpp"

namespace actmap::planning {

int StripsTask::fact_index(std::string_view name) const {
    auto it = fact_index_.find(std::string(name));
    return it == fact_index_.end() ? -1 : it->second;
}

void StripsTask::finalize() {
    fact_index_.clear();
    fact_index_.reserve(fact_names_.size());
    for (int f = 0; f < num_facts(); ++f)
        fact_index_.emplace(fact_names_[f], f);
    // Counting sort of (fact, operator) pairs: operators appear in increasing order per fact.
    const int n = num_facts();
    pre_of_begin_.assign(n + 1, 0);
    for (int f : pre_)
        ++pre_of_begin_[f + 1];
    for (int f = 0; f < n; ++f)
        pre_of_begin_[f + 1] += pre_of_begin_[f];
    pre_of_.assign(pre_.size(), 0);
    std::vector<int> fill(pre_of_begin_.begin(), pre_of_begin_.end() - 1);
    for (int op = 0; op < num_operators(); ++op)
        for (int i = pre_begin_[op]; i < pre_begin_[op + 1]; ++i)
            pre_of_[fill[pre_[i]]++] = op;
}

} // namespace actmap::planning
