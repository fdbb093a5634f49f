#pragma once
/// \file
/// Storage of packed states: one flat buffer of 64-bit words, state ids as indexes, and an
/// open-addressing hash set of ids for duplicate detection.

#include "actmap/planning/task/state_view.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace actmap::planning {

/// Interns packed states and hands out dense ids (0, 1, ...).
class StateRegistry {
  public:
    /// Registry for states over `num_facts` facts.
    explicit StateRegistry(int num_facts);
    /// Words per packed state.
    int words() const { return words_; }
    /// Inserts a copy of `packed` if new. Returns its id and whether it was inserted.
    std::pair<int, bool> insert(const std::uint64_t* packed);
    /// The state with this id.
    StateView state(int id) const { return StateView{buffer_.data() + std::size_t(id) * words_}; }
    /// Number of states stored.
    int size() const { return static_cast<int>(hashes_.size()); }
    /// Bytes held by the registry.
    std::size_t memory_bytes() const;

  private:
    std::uint64_t hash(const std::uint64_t* packed) const;
    void grow();

    int words_;
    std::vector<std::uint64_t> buffer_;
    std::vector<std::uint64_t> hashes_; // by id
    std::vector<int> table_;            // -1 = empty slot
};

} // namespace actmap::planning
