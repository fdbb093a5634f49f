#include "actmap/planning/search/alternation_open_list.hpp"

namespace actmap::planning {

void AlternationOpenList::insert(int h, OpenEntry entry, bool preferred) {
    queues_[0][h].push_back(entry);
    ++size_[0];
    if (preferred) {
        queues_[1][h].push_back(entry);
        ++size_[1];
    }
}

OpenEntry AlternationOpenList::pop() {
    // The non-empty queue with the lowest priority counter goes; ties go to the main queue.
    int q = -1;
    for (int i = 0; i < 2; ++i)
        if (size_[i] > 0 && (q < 0 || priority_[i] < priority_[q]))
            q = i;
    ++priority_[q];
    auto it = queues_[q].begin();
    OpenEntry entry = it->second.front();
    it->second.pop_front();
    if (it->second.empty())
        queues_[q].erase(it);
    --size_[q];
    return entry;
}

} // namespace actmap::planning
