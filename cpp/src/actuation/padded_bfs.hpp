#pragma once
// Private to actmap::actuation: the breadth-first search of eq. 5 on a grid padded by one
// blocked pixel on each side, shared by compute_actuation_map (actuation_map.cpp) and the map
// rebuilt from known masks (known_masks.cpp), so that both give the same distances.

#include "huge_pages.hpp"
#include "stop_flag.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace actmap::actuation::detail {

/// Fills `state` (row-major, `pcols` wide, padded: -2 blocked, -1 open and unvisited) with the
/// distances in moves from `start` (a padded index) over `connectivity` (4 or 8) neighbours;
/// open pixels it does not reach stay -1. `open` (the open pixels' count) sizes the queue.
/// Polls `stop` every 64 Ki pixels.
inline void padded_bfs(std::vector<std::int32_t>& state, int pcols, int connectivity,
                       std::uint32_t start, std::size_t open, const std::atomic<bool>* stop) {
    const std::ptrdiff_t p = pcols;
    const std::ptrdiff_t offsets8[] = {-p - 1, -p, -p + 1, -1, 1, p - 1, p, p + 1};
    const std::ptrdiff_t offsets4[] = {-p, -1, 1, p};
    const std::ptrdiff_t* offsets = connectivity == 8 ? offsets8 : offsets4;
    const int n_offsets = connectivity == 8 ? 8 : 4;
    std::vector<std::uint32_t> queue = actmap::detail::pixel_queue<std::uint32_t>(open);
    state[start] = 0;
    queue.push_back(start);
    for (std::size_t head = 0; head < queue.size(); ++head) {
        if ((head & 0xffff) == 0xffff) {
            check_stop(stop);
        }
        const std::uint32_t u = queue[head];
        const std::int32_t next = state[u] + 1;
        for (int k = 0; k < n_offsets; ++k) {
            const auto v = static_cast<std::uint32_t>(u + offsets[k]);
            if (state[v] == -1) {
                state[v] = next;
                queue.push_back(v);
            }
        }
    }
}

} // namespace actmap::actuation::detail
