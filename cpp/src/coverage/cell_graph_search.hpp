#pragma once
// Internal to actmap::coverage: the graph pieces the stop re-ordering (tour_improvement.cpp)
// and the min-makespan routing (makespan_routing.cpp) share. Not installed.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <unordered_map>
#include <vector>

namespace actmap::coverage::detail {

/// Compressed adjacency: the neighbours of node v are target[offset[v] .. offset[v + 1]).
struct Csr {
    std::vector<std::int32_t> offset;
    std::vector<std::int32_t> target;

    bool contains(std::int32_t v, std::int32_t w) const {
        return std::find(target.begin() + offset[v], target.begin() + offset[v + 1], w) !=
               target.begin() + offset[v + 1];
    }
    std::int32_t degree(std::int32_t v) const { return offset[v + 1] - offset[v]; }
};

/// CSR over `n` sources from flat (a, b) pairs (ids already checked); `symmetric` adds b -> a.
inline Csr build_csr(int n, const std::vector<std::int32_t>& pairs, bool symmetric) {
    Csr g;
    g.offset.assign(static_cast<std::size_t>(n) + 1, 0);
    for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
        ++g.offset[pairs[k] + 1];
        if (symmetric)
            ++g.offset[pairs[k + 1] + 1];
    }
    for (int v = 0; v < n; ++v)
        g.offset[v + 1] += g.offset[v];
    g.target.resize(g.offset[n]);
    std::vector<std::int32_t> fill(g.offset.begin(), g.offset.end() - 1);
    for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
        g.target[fill[pairs[k]]++] = pairs[k + 1];
        if (symmetric)
            g.target[fill[pairs[k + 1]]++] = pairs[k];
    }
    return g;
}

/// Breadth-first search from `source` that stops as soon as `wanted` cells marked in `mark`
/// (mark[c] != 0) have been discovered (mark null: the whole component); a BFS distance is
/// final when a cell is discovered, so the distances (and parents) of every discovered cell
/// equal those of a full search. `dist`
/// must be -1 everywhere on entry; the cells this search set are left in `queue`, and
/// `reset_bfs` puts them back to -1, so that a robot's many searches over a graph much larger
/// than its stops' region cost only the region each one explores (the tour's stops lie in the
/// robot's assigned part of a building; a full search would visit the whole building). Returns
/// how many wanted cells were found.
inline std::size_t bfs_until(const Csr& g, std::int32_t source, std::int32_t* dist,
                             std::vector<std::int32_t>& queue, std::vector<std::int32_t>* parent,
                             const char* mark, std::size_t wanted) {
    queue.clear();
    dist[source] = 0;
    queue.push_back(source);
    std::size_t found = mark && mark[source] ? 1 : 0;
    for (std::size_t head = 0; head < queue.size() && found < wanted; ++head) {
        const std::int32_t v = queue[head];
        for (std::int32_t k = g.offset[v]; k < g.offset[v + 1]; ++k) {
            const std::int32_t w = g.target[k];
            if (dist[w] < 0) {
                dist[w] = dist[v] + 1;
                if (parent)
                    (*parent)[w] = v;
                queue.push_back(w);
                if (mark && mark[w])
                    ++found;
            }
        }
    }
    return found;
}

/// Breadth-first distances from `source` (-1: unreachable) and, if asked, BFS parents.
inline void bfs(const Csr& g, std::int32_t source, std::int32_t* dist,
                std::vector<std::int32_t>& queue, std::vector<std::int32_t>* parent) {
    std::fill(dist, dist + (g.offset.size() - 1), -1);
    bfs_until(g, source, dist, queue, parent, nullptr, static_cast<std::size_t>(-1));
}

/// Puts the distances a `bfs_until` set (the cells in `queue`) back to -1.
inline void reset_bfs(std::int32_t* dist, const std::vector<std::int32_t>& queue) {
    for (const std::int32_t v : queue)
        dist[v] = -1;
}

/// Open-path local search (2-opt, then Or-opt moves of 1-3 consecutive nodes, forwards or
/// reversed) on order[0..K] with order[0] fixed, under the symmetric distance `d(a, b)`.
/// Stops after `max_passes` passes without change, once `deadline` has passed, or once `stop`
/// (may be null) is raised; both are looked at after each O(K) row of moves. Returns whether
/// the order changed.
template <class Distance>
bool improve_open_path(std::vector<std::int32_t>& order, const Distance& d, int max_passes,
                       std::chrono::steady_clock::time_point deadline,
                       const std::atomic<bool>* stop = nullptr) {
    if (order.size() < 3)
        return false;
    const std::size_t k = order.size() - 1;
    auto out_of_time = [&] {
        return (stop != nullptr && stop->load(std::memory_order_relaxed)) ||
               std::chrono::steady_clock::now() > deadline;
    };
    bool changed = false;
    for (int pass = 0; pass < max_passes; ++pass) {
        bool improved = false;
        // 2-opt: reverse order[i..j]; distances are symmetric, so only the two ends change.
        for (std::size_t i = 1; i < k; ++i) {
            for (std::size_t j = i + 1; j <= k; ++j) {
                const std::int32_t a = order[i - 1], b = order[i], c = order[j];
                long delta = static_cast<long>(d(a, c)) - d(a, b);
                if (j < k)
                    delta += static_cast<long>(d(b, order[j + 1])) - d(c, order[j + 1]);
                if (delta < 0) {
                    std::reverse(order.begin() + static_cast<long>(i),
                                 order.begin() + static_cast<long>(j) + 1);
                    improved = true;
                }
            }
            if (out_of_time())
                return changed || improved;
        }
        // Or-opt: move a segment of 1-3 nodes elsewhere, forwards or reversed.
        for (std::size_t len = 1; len <= 3; ++len) {
            for (std::size_t i = 1; i + len - 1 <= k; ++i) {
                const std::size_t j = i + len - 1; // segment order[i..j]
                const std::int32_t prev = order[i - 1], first = order[i], last = order[j];
                const bool has_next = j < k;
                const std::int32_t next = has_next ? order[j + 1] : -1;
                const long removed = static_cast<long>(d(prev, first)) +
                                     (has_next ? d(last, next) - d(prev, next) : 0);
                long best = 0;
                std::size_t best_pos = 0;
                bool best_reversed = false;
                // Insert between order[p] and order[p + 1] (or at the end), outside the segment.
                for (std::size_t p = 0; p <= k; ++p) {
                    if (p + 1 >= i && p <= j)
                        continue;
                    const std::int32_t u = order[p];
                    const bool end = p == k;
                    const std::int32_t v = end ? -1 : order[p + 1];
                    const long base = end ? 0 : d(u, v);
                    const long fwd = static_cast<long>(d(u, first)) + (end ? 0 : d(last, v)) - base;
                    const long rev = static_cast<long>(d(u, last)) + (end ? 0 : d(first, v)) - base;
                    if (fwd - removed < best) {
                        best = fwd - removed;
                        best_pos = p;
                        best_reversed = false;
                    }
                    if (rev - removed < best) {
                        best = rev - removed;
                        best_pos = p;
                        best_reversed = true;
                    }
                }
                if (best < 0) {
                    std::vector<std::int32_t> segment(order.begin() + static_cast<long>(i),
                                                      order.begin() + static_cast<long>(j) + 1);
                    if (best_reversed)
                        std::reverse(segment.begin(), segment.end());
                    const std::int32_t anchor = order[best_pos];
                    order.erase(order.begin() + static_cast<long>(i),
                                order.begin() + static_cast<long>(j) + 1);
                    const auto at = std::find(order.begin(), order.end(), anchor);
                    order.insert(at + 1, segment.begin(), segment.end());
                    improved = true;
                }
                // Each segment tries every insertion point: O(K) per segment, O(K^2) per
                // length, seconds on a long path, so the limits are looked at per segment.
                if (out_of_time())
                    return changed || improved;
            }
        }
        changed = changed || improved;
        if (!improved)
            break;
    }
    return changed;
}

/// Exact breadth-first distances between the nodes of an open path (stop cells, distinct),
/// computed on demand instead of as a nodes x nodes matrix: the `neighbours` nearest other
/// nodes of each node (one search that stops once it has found them), and any other pair by a
/// search from one node that stops at the other or at a depth limit. A robot of a large
/// building has thousands of stops in a graph of tens of thousands of cells: the full matrix
/// is one search per stop over the stops' whole region, while a local search with neighbour
/// lists asks for a few distances per node, and only whether they are below what would make
/// a move improving.
///
/// The depth-limited searches are pruned by landmark lower bounds (ALT, Goldberg & Harrelson
/// 2005): with the exact distances from a few far-apart landmark cells, |d(l, v) - d(l, w)|
/// bounds d(v, w) from below (triangle inequality), so a pair whose bound exceeds the limit is
/// answered without a search, and a search never enters a cell w with d(a, w) + bound(w, b)
/// above the limit (no path within the limit passes there). Measured on the building's
/// robots: the unpruned searches visited 19 M cells for 6,000 questions of one robot.
/// The node cells must be reachable from each other (the caller checks).
class NodeDistances {
  public:
    /// A near node and its distance.
    struct Near {
        std::int32_t node;
        std::int32_t dist;
    };

    /// Landmarks per graph.
    static constexpr std::size_t kLandmarks = 8;

    /// `stop` (may be null) is looked at after each landmark search and every 64 nodes' lists:
    /// raised, the construction ends early and the lists are incomplete (the caller, which
    /// stops too, must not use them).
    NodeDistances(const Csr& g, const std::vector<std::int32_t>& node_cell, std::size_t neighbours,
                  const std::atomic<bool>* stop = nullptr)
        : g_(g), cell_(node_cell), dist_(g.offset.size() - 1, -1),
          node_of_cell_(g.offset.size() - 1, -1), near_offset_(node_cell.size() + 1, 0) {
        const std::size_t n = g.offset.size() - 1;
        for (std::size_t u = 0; u < cell_.size(); ++u)
            node_of_cell_[cell_[u]] = static_cast<std::int32_t>(u);
        // Landmarks by farthest-point selection over the nodes' component, the first the cell
        // farthest from node 0; to_landmark_[cell * kLandmarks + l] (-1 off the component).
        to_landmark_.assign(n * kLandmarks, -1);
        std::vector<std::int32_t> nearest(n, std::numeric_limits<std::int32_t>::max());
        bfs_until(g_, cell_[0], dist_.data(), queue_, nullptr, nullptr,
                  static_cast<std::size_t>(-1));
        std::int32_t next = queue_.back(); // BFS order: the last cell is a farthest one
        reset_bfs(dist_.data(), queue_);
        auto stopped = [stop] { return stop != nullptr && stop->load(std::memory_order_relaxed); };
        for (std::size_t l = 0; l < kLandmarks; ++l) {
            if (stopped())
                return;
            bfs_until(g_, next, dist_.data(), queue_, nullptr, nullptr,
                      static_cast<std::size_t>(-1));
            std::int32_t far = next, far_d = -1;
            for (const std::int32_t c : queue_) {
                to_landmark_[static_cast<std::size_t>(c) * kLandmarks + l] = dist_[c];
                nearest[c] = std::min(nearest[c], dist_[c]);
                if (nearest[c] > far_d) {
                    far_d = nearest[c];
                    far = c;
                }
            }
            reset_bfs(dist_.data(), queue_);
            next = far;
        }
        // The k nearest: one search each, stopped once k other nodes are discovered (BFS
        // discovers in distance order, so they are the nearest; ties in discovery order).
        std::vector<char> mark(n, 0);
        for (const std::int32_t c : cell_)
            mark[c] = 1;
        const std::size_t k = std::min(neighbours, cell_.size() - 1);
        near_.reserve(cell_.size() * k);
        for (std::size_t u = 0; u < cell_.size(); ++u) {
            if ((u & 63) == 0 && stopped())
                return;
            bfs_until(g_, cell_[u], dist_.data(), queue_, nullptr, mark.data(), k + 1);
            for (const std::int32_t c : queue_) {
                const std::int32_t v = node_of_cell_[c];
                if (v >= 0 && static_cast<std::size_t>(v) != u &&
                    near_.size() - near_offset_[u] < k) {
                    near_.push_back({v, dist_[c]});
                    remember(static_cast<std::int32_t>(u), v, dist_[c]);
                }
            }
            near_offset_[u + 1] = near_.size();
            reset_bfs(dist_.data(), queue_);
        }
    }

    const Near* near_begin(std::int32_t u) const { return near_.data() + near_offset_[u]; }
    const Near* near_end(std::int32_t u) const { return near_.data() + near_offset_[u + 1]; }

    /// The distance between nodes a and b when it is at most `limit`; otherwise some value
    /// greater than `limit` (a lower bound of the distance).
    std::int32_t within(std::int32_t a, std::int32_t b, std::int32_t limit) {
        if (a == b)
            return 0;
        if (limit < 0)
            return 0;
        const std::uint64_t key = pair_key(a, b);
        const auto it = known_.find(key);
        if (it != known_.end()) {
            if (it->second >= 0)
                return it->second; // exact
            if (-it->second > limit)
                return -it->second; // a lower bound above the limit
        }
        const std::int32_t target = cell_[b];
        const std::int32_t* to_target =
            &to_landmark_[static_cast<std::size_t>(target) * kLandmarks];
        const std::int32_t bound = lower_bound(cell_[a], to_target);
        if (bound > limit)
            return bound;
        // Breadth-first from a, layer by layer, until b is discovered or the limit is passed,
        // never into a cell from which b lies beyond the limit.
        queue_.clear();
        dist_[cell_[a]] = 0;
        queue_.push_back(cell_[a]);
        std::int32_t found = -1;
        for (std::size_t head = 0; head < queue_.size() && found < 0; ++head) {
            const std::int32_t v = queue_[head];
            if (dist_[v] >= limit)
                break; // its neighbours would lie beyond the limit
            for (std::int32_t e = g_.offset[v]; e < g_.offset[v + 1]; ++e) {
                const std::int32_t w = g_.target[e];
                if (dist_[w] >= 0)
                    continue;
                dist_[w] = dist_[v] + 1;
                if (w == target) {
                    found = dist_[w];
                    queue_.push_back(w); // to be reset with the others
                    break;
                }
                if (dist_[w] + lower_bound(w, to_target) <= limit)
                    queue_.push_back(w);
                else
                    pruned_.push_back(w); // seen, not entered: reset with the queue
            }
        }
        reset_bfs(dist_.data(), queue_);
        reset_bfs(dist_.data(), pruned_);
        pruned_.clear();
        if (found >= 0) {
            known_[key] = found;
            return found;
        }
        known_[key] = -(limit + 1);
        return limit + 1;
    }

    /// The exact distance between nodes a and b.
    std::int32_t exact(std::int32_t a, std::int32_t b) {
        return within(a, b, std::numeric_limits<std::int32_t>::max() / 2);
    }

  private:
    static std::uint64_t pair_key(std::int32_t a, std::int32_t b) {
        const auto lo = static_cast<std::uint32_t>(std::min(a, b));
        const auto hi = static_cast<std::uint32_t>(std::max(a, b));
        return (static_cast<std::uint64_t>(lo) << 32) | hi;
    }
    void remember(std::int32_t a, std::int32_t b, std::int32_t d) { known_[pair_key(a, b)] = d; }
    // The landmark bound on d(cell, target), given the target's landmark distances.
    std::int32_t lower_bound(std::int32_t cell, const std::int32_t* to_target) const {
        const std::int32_t* to_cell = &to_landmark_[static_cast<std::size_t>(cell) * kLandmarks];
        std::int32_t best = 0;
        for (std::size_t l = 0; l < kLandmarks; ++l)
            best = std::max(best, std::abs(to_cell[l] - to_target[l]));
        return best;
    }

    const Csr& g_;
    const std::vector<std::int32_t>& cell_;
    std::vector<std::int32_t> dist_;
    std::vector<std::int32_t> node_of_cell_;
    std::vector<std::int32_t> queue_;
    std::vector<std::int32_t> pruned_;
    std::vector<std::int32_t> to_landmark_;
    std::vector<std::size_t> near_offset_;
    std::vector<Near> near_;
    // Pairs asked for so far: >= 0 the exact distance, < 0 minus a lower bound.
    std::unordered_map<std::uint64_t, std::int32_t> known_;
};

/// The same local search as improve_open_path (2-opt, Or-opt of 1-3 nodes, forwards or
/// reversed; order[0] fixed) for paths too long for a distance matrix: a move is only tried
/// when it adds an edge from a node to one of its nearest nodes that is shorter than an edge
/// it removes (every improving 2-opt move has such an edge at one of its ends), nodes are
/// processed from a queue of "don't-look bits" (Bentley 1992: a node is looked at again only
/// when an edge at it changed), and the other distances a move needs are asked for only up to
/// what would still make it improving (NodeDistances::within). Nodes are 0 .. order.size() - 1.
/// Stops when no node is left to look at, after `max_passes` x nodes looks, at `deadline` or
/// once `stop` (may be null) is raised, both looked at every 64 looks. Returns whether the
/// order changed. `fixed_last`: the last node stays last too (a route's finish: no move
/// reverses, moves or inserts after it).
inline bool improve_open_path_near(std::vector<std::int32_t>& order, NodeDistances& d,
                                   std::int32_t max_segment, int max_passes,
                                   std::chrono::steady_clock::time_point deadline,
                                   const std::atomic<bool>* stop = nullptr,
                                   bool fixed_last = false) {
    const std::size_t m = order.size();
    if (m < 3)
        return false;
    const std::int32_t k = static_cast<std::int32_t>(m) - 1; // the last position
    // pos[node]: its position; e[p]: the length of the edge order[p] - order[p + 1].
    std::vector<std::int32_t> pos(m), e(static_cast<std::size_t>(k));
    for (std::int32_t p = 0; p <= k; ++p)
        pos[static_cast<std::size_t>(order[p])] = p;
    for (std::int32_t p = 0; p < k; ++p)
        e[p] = d.exact(order[p], order[p + 1]);
    // Reverses order[x..y]; the edges inside keep their lengths (in reverse order); the two at
    // its ends are the caller's to set.
    auto reverse_range = [&](std::int32_t x, std::int32_t y) {
        std::reverse(order.begin() + x, order.begin() + y + 1);
        std::reverse(e.begin() + x, e.begin() + y);
        for (std::int32_t p = x; p <= y; ++p)
            pos[static_cast<std::size_t>(order[p])] = p;
    };
    std::vector<char> queued(m, 1);
    std::vector<std::int32_t> fifo(order.begin(), order.end());
    std::size_t head = 0;
    auto wake = [&](std::int32_t node) {
        if (node >= 0 && !queued[static_cast<std::size_t>(node)]) {
            queued[static_cast<std::size_t>(node)] = 1;
            fifo.push_back(node);
        }
    };

    std::int32_t a = -1; // the node being looked at

    // 2-opt with (a, c) as one added edge: reverse order[i..j], which removes the edges
    // (i-1, i) and (j, j+1) and adds (i-1, j) and (i, j+1). `known_first`: (a, c) is the
    // first of the added edges. `at_a`: the removed edge at a (the gain criterion).
    auto two_opt = [&](std::int32_t i, std::int32_t j, bool known_first, std::int32_t dac,
                       std::int32_t at_a) {
        if (i < 1 || i >= j || dac >= at_a || (fixed_last && j >= k))
            return false;
        const bool tail = j < k;
        const std::int32_t removed = e[i - 1] + (tail ? e[j] : 0);
        std::int32_t other = 0;
        if (known_first) {
            if (tail) {
                other = d.within(order[i], order[j + 1], removed - dac - 1);
            }
        } else {
            other = d.within(order[i - 1], order[j], removed - dac - 1);
        }
        if (dac + other >= removed)
            return false;
        reverse_range(i, j);
        e[i - 1] = known_first ? dac : other;
        if (tail)
            e[j] = known_first ? other : dac;
        wake(order[i - 1]);
        wake(order[i]);
        wake(order[j]);
        if (tail)
            wake(order[j + 1]);
        return true;
    };

    // Or-opt with (a, c) as one added edge: the segment order[i..j] (1-3 nodes) that begins
    // (side 0) or ends (side 1) at a moves between u = order[t] and v = order[t + 1] (or after
    // the last node), a next to c: c = u (end 0) or c = v (end 1).
    auto or_opt = [&](std::int32_t i, std::int32_t j, int side, int end, std::int32_t c,
                      std::int32_t dac) {
        const std::int32_t q = pos[static_cast<std::size_t>(c)];
        const std::int32_t t = end == 0 ? q : q - 1;
        if (i < 1 || j > k || t < 0 || (t >= i - 1 && t <= j) || (fixed_last && (j >= k || t >= k)))
            return false;
        const std::int32_t len = j - i + 1;
        const bool has_next = j < k, at_end = t == k;
        const std::int32_t prev = order[i - 1], next = has_next ? order[j + 1] : -1;
        const std::int32_t first = order[i], last = order[j];
        const std::int32_t u = order[t], v = at_end ? -1 : order[t + 1];
        const std::int32_t uv = at_end ? 0 : e[t];
        // Gain criterion: (a, c) is shorter than a removed edge at a or at c.
        std::int32_t at_a = 0;
        if (side == 0 || len == 1)
            at_a = e[i - 1];
        if ((side == 1 || len == 1) && has_next)
            at_a = std::max(at_a, e[j]);
        if (dac >= std::max(at_a, uv))
            return false;
        const std::int32_t budget = e[i - 1] + (has_next ? e[j] : 0) + uv - dac - 1;
        if (budget < 0)
            return false;
        const std::int32_t join = has_next ? d.within(prev, next, budget) : 0;
        if (join > budget)
            return false;
        // The segment's other end meets the insertion edge's other end.
        const std::int32_t far = a == first ? last : first;
        const std::int32_t other_end = end == 0 ? v : u;
        const std::int32_t other = other_end >= 0 ? d.within(far, other_end, budget - join) : 0;
        if (other > budget - join)
            return false;
        // u - a (end 0) or a - v (end 1): the segment's order flips when a is its last node
        // and meets u, or its first node and meets v.
        const bool reversed = (end == 0) == (side == 1);
        const std::int32_t to_u = end == 0 ? dac : other, to_v = end == 0 ? other : dac;
        if (t > j) { // forwards: A S B C -> A B S C (S between B's last node u and v)
            const std::int32_t b_len = t - j;
            reverse_range(i, t);             // A B' S' C
            reverse_range(i, i + b_len - 1); // A B S' C
            if (!reversed)
                reverse_range(i + b_len, t); // A B S C
            e[i - 1] = join;
            e[i + b_len - 1] = to_u;
            if (!at_end)
                e[t] = to_v;
        } else { // backwards: A B S C -> A S B C (S between u, A's last node, and v)
            reverse_range(t + 1, j);       // A S' B' C
            reverse_range(t + 1 + len, j); // A S' B C
            if (!reversed)
                reverse_range(t + 1, t + len); // A S B C
            e[t] = to_u;
            e[t + len] = to_v;
            if (has_next)
                e[j] = join;
        }
        wake(prev);
        wake(next);
        wake(u);
        wake(v);
        wake(first);
        wake(last);
        return true;
    };

    const std::size_t max_looks = static_cast<std::size_t>(std::max(1, max_passes)) * m;
    bool changed = false;
    for (std::size_t looks = 0; head < fifo.size() && looks < max_looks; ++looks) {
        if ((looks & 63) == 0 && ((stop != nullptr && stop->load(std::memory_order_relaxed)) ||
                                  std::chrono::steady_clock::now() > deadline))
            break;
        a = fifo[head++];
        queued[static_cast<std::size_t>(a)] = 0;
        if (head > m && head * 2 > fifo.size()) { // drop the consumed front now and then
            fifo.erase(fifo.begin(), fifo.begin() + static_cast<long>(head));
            head = 0;
        }
        bool moved = false;
        for (auto nb = d.near_begin(a); nb != d.near_end(a) && !moved; ++nb) {
            const std::int32_t c = nb->node, dac = nb->dist;
            const std::int32_t p = pos[static_cast<std::size_t>(a)],
                               q = pos[static_cast<std::size_t>(c)];
            if (q > p + 1) {
                // a = order[i - 1], c = order[j]; or a = order[i], c = order[j + 1].
                moved = two_opt(p + 1, q, true, dac, e[p]) ||
                        (p >= 1 && two_opt(p, q - 1, false, dac, e[p - 1]));
            } else if (q + 1 < p) {
                // c = order[i - 1], a = order[j]; or c = order[i], a = order[j + 1].
                moved = two_opt(q + 1, p, true, dac, p < k ? e[p] : e[q]) ||
                        (q >= 1 && two_opt(q, p - 1, false, dac, e[p - 1]));
            }
        }
        for (std::int32_t len = 1; len <= max_segment && !moved; ++len) {
            for (int side = 0; side < 2 && !moved; ++side) {
                if (len == 1 && side == 1)
                    continue; // the same segment
                const std::int32_t p = pos[static_cast<std::size_t>(a)];
                const std::int32_t i = side == 0 ? p : p - len + 1;
                for (auto nb = d.near_begin(a); nb != d.near_end(a) && !moved; ++nb)
                    for (int end = 0; end < 2 && !moved; ++end)
                        moved = or_opt(i, i + len - 1, side, end, nb->node, nb->dist);
            }
        }
        if (moved) {
            changed = true;
            wake(a);
        }
    }
    return changed;
}
} // namespace actmap::coverage::detail
