#pragma once
/// \file
/// A state as a read-only bit set over the task's facts (bit f set = fact f true).

#include <cstdint>

namespace actmap::planning {

/// Number of 64-bit words that hold one bit per fact.
inline int state_words(int num_facts) { return (num_facts + 63) / 64; }

/// A non-owning view of a packed state.
struct StateView {
    const std::uint64_t* words = nullptr; ///< state_words(num_facts) words
    /// True when `fact` holds in the state.
    bool has(int fact) const { return (words[fact >> 6] >> (fact & 63)) & 1u; }
};

} // namespace actmap::planning
