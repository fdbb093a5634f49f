#pragma once
/// \file
/// LAMA's open list for lazy search: a main queue of all successors and a queue of successors
/// reached by preferred operators, each ordered by h with FIFO tie-breaking, taken in turns by
/// priority counters; progress boosts the preferred queue (Fast Downward's AlternationOpenList).

#include <deque>
#include <map>

namespace actmap::planning {

/// A successor waiting to be generated: the parent state and the operator to apply.
struct OpenEntry {
    int parent = -1; ///< parent state id (-1: the initial state)
    int op = -1;     ///< operator id
};

/// Two h-ordered FIFO queues (0: all, 1: preferred) taken in alternation.
class AlternationOpenList {
  public:
    /// `boost`: priority bonus of the preferred queue on each progress (LAMA: 1000).
    explicit AlternationOpenList(int boost) : boost_(boost) {}
    /// Adds an entry with key h; preferred entries go into both queues.
    void insert(int h, OpenEntry entry, bool preferred);
    /// True when both queues are empty.
    bool empty() const { return size_[0] == 0 && size_[1] == 0; }
    /// Removes and returns the next entry (the list must not be empty).
    OpenEntry pop();
    /// Rewards progress: the preferred queue gets priority for `boost` more turns.
    void boost_preferred() { priority_[1] -= boost_; }
    /// Entries held (both queues).
    long long size() const { return size_[0] + size_[1]; }

  private:
    int boost_;
    std::map<int, std::deque<OpenEntry>> queues_[2];
    long long size_[2] = {0, 0};
    long long priority_[2] = {0, 0};
};

} // namespace actmap::planning
