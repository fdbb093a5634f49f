#pragma once
/// \file
/// A state as a read-only bit set over the task's facts (bit f set = fact f true).

#include <cstdint>

namespace actmap::planning {

/// Number of 64-bit words that hold one bit per fact.
inline int state_words(int num_facts) { return (num_facts + 63) / 64; }

/// A hash of `n` packed words (a state, or a part of one): the state registry's duplicate
/// detection and the FF supporter cache share it.
inline std::uint64_t hash_words(const std::uint64_t* w, int n) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (int i = 0; i < n; ++i) {
        std::uint64_t k = w[i] * 0xff51afd7ed558ccdull;
        k ^= k >> 33;
        h = (h ^ k) * 0xc4ceb9fe1a85ec53ull;
        h ^= h >> 29;
    }
    return h;
}

/// A non-owning view of a packed state.
struct StateView {
    const std::uint64_t* words = nullptr; ///< state_words(num_facts) words
    /// True when `fact` holds in the state.
    bool has(int fact) const { return (words[fact >> 6] >> (fact & 63)) & 1u; }
};

} // namespace actmap::planning
