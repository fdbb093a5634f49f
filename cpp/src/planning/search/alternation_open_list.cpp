#include "actmap/planning/search/alternation_open_list.hpp"

namespace actmap::planning {

AlternationOpenList::AlternationOpenList(int num_heuristics, bool use_preferred, int boost)
    : num_heuristics_(num_heuristics), boost_(boost),
      queues_(num_heuristics * (use_preferred ? 2 : 1)), size_(queues_.size(), 0),
      priority_(queues_.size(), 0) {}

void AlternationOpenList::insert(const int* keys, OpenEntry entry, bool preferred) {
    const int n = preferred ? static_cast<int>(queues_.size()) : num_heuristics_;
    for (int q = 0; q < n; ++q) {
        queues_[q][keys[q % num_heuristics_]].push_back(entry);
        ++size_[q];
        ++total_;
    }
}

bool AlternationOpenList::empty() const { return total_ == 0; }

void AlternationOpenList::boost_preferred() {
    for (std::size_t q = num_heuristics_; q < queues_.size(); ++q)
        priority_[q] -= boost_;
}

OpenEntry AlternationOpenList::pop() {
    // The non-empty queue with the lowest priority counter goes; ties go to the lower index.
    int q = -1;
    for (int i = 0; i < static_cast<int>(queues_.size()); ++i)
        if (size_[i] > 0 && (q < 0 || priority_[i] < priority_[q]))
            q = i;
    ++priority_[q];
    auto it = queues_[q].begin();
    OpenEntry entry = it->second.front();
    it->second.pop_front();
    if (it->second.empty())
        queues_[q].erase(it);
    --size_[q];
    --total_;
    return entry;
}

} // namespace actmap::planning
