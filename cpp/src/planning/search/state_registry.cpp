#include "actmap/planning/search/state_registry.hpp"

#include <algorithm>
#include <cstring>

namespace actmap::planning {

StateRegistry::StateRegistry(int num_facts)
    : words_(std::max(1, state_words(num_facts))), table_(1024, -1) {}

std::uint64_t StateRegistry::hash(const std::uint64_t* packed) const {
    return hash_words(packed, words_);
}

void StateRegistry::grow() {
    std::vector<int> table(table_.size() * 2, -1);
    const std::size_t mask = table.size() - 1;
    for (int id = 0; id < size(); ++id) {
        std::size_t slot = hashes_[id] & mask;
        while (table[slot] >= 0)
            slot = (slot + 1) & mask;
        table[slot] = id;
    }
    table_.swap(table);
}

std::pair<int, bool> StateRegistry::insert(const std::uint64_t* packed) {
    const std::uint64_t h = hash(packed);
    const std::size_t mask = table_.size() - 1;
    std::size_t slot = h & mask;
    const std::size_t bytes = sizeof(std::uint64_t) * words_;
    for (; table_[slot] >= 0; slot = (slot + 1) & mask) {
        const int id = table_[slot];
        if (hashes_[id] == h &&
            std::memcmp(buffer_.data() + std::size_t(id) * words_, packed, bytes) == 0)
            return {id, false};
    }
    const int id = size();
    table_[slot] = id;
    hashes_.push_back(h);
    buffer_.insert(buffer_.end(), packed, packed + words_);
    if (2 * hashes_.size() > table_.size())
        grow();
    return {id, true};
}

std::size_t StateRegistry::memory_bytes() const {
    return buffer_.capacity() * sizeof(std::uint64_t) + hashes_.capacity() * sizeof(std::uint64_t) +
           table_.capacity() * sizeof(int);
}

} // namespace actmap::planning
