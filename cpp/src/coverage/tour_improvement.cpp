#include "actmap/coverage/tour_improvement.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>

namespace actmap::coverage {

namespace {

/// Compressed adjacency: the neighbours of node v are target[offset[v] .. offset[v + 1]).
struct Csr {
    std::vector<std::int32_t> offset;
    std::vector<std::int32_t> target;

    bool contains(std::int32_t v, std::int32_t w) const {
        return std::find(target.begin() + offset[v], target.begin() + offset[v + 1], w) !=
               target.begin() + offset[v + 1];
    }
};

Csr build_csr(int n, const std::vector<std::int32_t>& pairs, bool symmetric) {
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

/// Breadth-first distances from `source` (-1: unreachable) and, if asked, BFS parents.
void bfs(const Csr& g, std::int32_t source, std::vector<std::int32_t>& dist,
         std::vector<std::int32_t>& queue, std::vector<std::int32_t>* parent) {
    std::fill(dist.begin(), dist.end(), -1);
    queue.clear();
    dist[source] = 0;
    queue.push_back(source);
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::int32_t v = queue[head];
        for (std::int32_t k = g.offset[v]; k < g.offset[v + 1]; ++k) {
            const std::int32_t w = g.target[k];
            if (dist[w] < 0) {
                dist[w] = dist[v] + 1;
                if (parent)
                    (*parent)[w] = v;
                queue.push_back(w);
            }
        }
    }
}

struct Stop {
    std::int32_t cell;
    std::vector<std::int32_t> goals;
};

void check_ids(const std::vector<std::int32_t>& pairs, int n, const char* what) {
    if (pairs.size() % 2 != 0)
        throw std::invalid_argument(std::string("improve_coverage_plan: ") + what +
                                    " must hold (a, b) pairs");
    for (const std::int32_t v : pairs)
        if (v < 0 || v >= n)
            throw std::invalid_argument(std::string("improve_coverage_plan: ") + what +
                                        " names cell " + std::to_string(v) + " outside 0.." +
                                        std::to_string(n - 1));
}

/// Open-path local search (2-opt and Or-opt) on order[0..K], order[0] fixed.
void improve_order(std::vector<std::int32_t>& order, const std::vector<std::int32_t>& dist,
                   std::size_t nodes, const TourOptions& options,
                   std::chrono::steady_clock::time_point start) {
    const std::size_t k = order.size() - 1;
    auto d = [&](std::int32_t a, std::int32_t b) {
        return dist[static_cast<std::size_t>(a) * nodes + static_cast<std::size_t>(b)];
    };
    auto out_of_time = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
               options.time_limit;
    };
    for (int pass = 0; pass < options.max_passes; ++pass) {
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
                return;
        }
        // Or-opt: move a segment of 1-3 stops elsewhere, forwards or reversed.
        for (std::size_t len = 1; len <= 3; ++len) {
            for (std::size_t i = 1; i + len - 1 <= k; ++i) {
                const std::size_t j = i + len - 1; // segment order[i..j]
                const std::int32_t prev = order[i - 1], first = order[i], last = order[j];
                const bool has_next = j < k;
                const std::int32_t next = has_next ? order[j + 1] : -1;
                long removed = d(prev, first) + (has_next ? d(last, next) : 0) -
                               (has_next ? d(prev, next) : 0);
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
                    const long fwd = d(u, first) + (end ? 0 : d(last, v)) - base;
                    const long rev = d(u, last) + (end ? 0 : d(first, v)) - base;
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
            }
            if (out_of_time())
                return;
        }
        if (!improved)
            return;
    }
}

} // namespace

namespace {

/// What every stage of the pass shares: the graph in CSR form and the goals to achieve.
struct Context {
    int n = 0;
    std::int32_t start = 0;
    Csr adjacency;
    Csr reach_from;         ///< cell -> goals it reaches
    Csr reach_to;           ///< goal -> cells that reach it
    std::vector<char> goal; ///< goal[g]: g is actuated by the input plan
    TourOptions options;
};

/// A plan rebuilt through a set of stops, and how many stops it has.
struct Route {
    std::vector<CoverageStep> plan;
    int stops = 0;
};

/// Step 1: the plan's stops (checking the plan), one per cell, goals in plan order.
std::vector<Stop> stops_of_plan(Context& ctx, const std::vector<CoverageStep>& plan) {
    std::vector<std::int32_t> stop_of_cell(static_cast<std::size_t>(ctx.n), -1);
    std::vector<Stop> stops;
    std::int32_t at = ctx.start;
    for (std::size_t s = 0; s < plan.size(); ++s) {
        const CoverageStep& step = plan[s];
        const std::string where = "improve_coverage_plan: step " + std::to_string(s) + ": ";
        if (step.a != at)
            throw std::invalid_argument(where + "the robot is at cell " + std::to_string(at) +
                                        ", not " + std::to_string(step.a));
        if (step.b < 0 || step.b >= ctx.n)
            throw std::invalid_argument(where + "cell outside the graph");
        if (step.kind == CoverageStep::Kind::navigate) {
            if (!ctx.adjacency.contains(step.a, step.b))
                throw std::invalid_argument(where + "cells are not connected");
            at = step.b;
            continue;
        }
        if (!ctx.reach_from.contains(step.a, step.b))
            throw std::invalid_argument(where + "goal out of reach");
        if (ctx.goal[step.b])
            continue; // actuated twice: once is enough
        ctx.goal[step.b] = 1;
        if (stop_of_cell[at] < 0) {
            stop_of_cell[at] = static_cast<std::int32_t>(stops.size());
            stops.push_back({at, {}});
        }
        stops[stop_of_cell[at]].goals.push_back(step.b);
    }
    return stops;
}

/// The alternative stop set: greedy set cover of the goals over every cell reachable from the
/// start (the start first, since standing there costs no navigation), lazily re-evaluated.
std::vector<Stop> greedy_cover(const Context& ctx) {
    std::vector<std::int32_t> dist(static_cast<std::size_t>(ctx.n)), queue;
    bfs(ctx.adjacency, ctx.start, dist, queue, nullptr);
    std::vector<char> covered(static_cast<std::size_t>(ctx.n), 0);
    std::vector<Stop> stops;
    auto take = [&](std::int32_t cell) {
        Stop stop{cell, {}};
        for (std::int32_t k = ctx.reach_from.offset[cell]; k < ctx.reach_from.offset[cell + 1];
             ++k) {
            const std::int32_t g = ctx.reach_from.target[k];
            if (ctx.goal[g] && !covered[g]) {
                covered[g] = 1;
                stop.goals.push_back(g);
            }
        }
        if (!stop.goals.empty())
            stops.push_back(std::move(stop));
    };
    auto gain = [&](std::int32_t cell) {
        int count = 0;
        for (std::int32_t k = ctx.reach_from.offset[cell]; k < ctx.reach_from.offset[cell + 1]; ++k)
            count += ctx.goal[ctx.reach_from.target[k]] && !covered[ctx.reach_from.target[k]];
        return count;
    };
    take(ctx.start);
    // Max-heap on (gain, -cell): most new goals first, lower cell id on ties (deterministic).
    std::vector<std::pair<int, std::int32_t>> heap;
    for (std::int32_t c = 0; c < ctx.n; ++c)
        if (dist[c] >= 0 && c != ctx.start) {
            const int g = gain(c);
            if (g > 0)
                heap.push_back({g, -c});
        }
    std::make_heap(heap.begin(), heap.end());
    while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end());
        auto [claimed, negative_cell] = heap.back();
        heap.pop_back();
        const int actual = gain(-negative_cell);
        if (actual == 0)
            continue;
        if (heap.empty() || actual >= heap.front().first) {
            take(-negative_cell);
        } else {
            heap.push_back({actual, negative_cell});
            std::push_heap(heap.begin(), heap.end());
        }
        (void)claimed;
    }
    return stops;
}

/// Step 2: drops redundant stops, smallest first: a stop goes when each of its goals is reached
/// from another kept stop (which takes it over). The start's stop stays (standing is free).
std::vector<Stop> drop_redundant(const Context& ctx, std::vector<Stop> stops) {
    std::vector<std::int32_t> stop_of_cell(static_cast<std::size_t>(ctx.n), -1);
    std::vector<std::int32_t> covering(static_cast<std::size_t>(ctx.n), 0);
    for (std::size_t s = 0; s < stops.size(); ++s) {
        stop_of_cell[stops[s].cell] = static_cast<std::int32_t>(s);
        const std::int32_t cell = stops[s].cell;
        for (std::int32_t k = ctx.reach_from.offset[cell]; k < ctx.reach_from.offset[cell + 1]; ++k)
            if (ctx.goal[ctx.reach_from.target[k]])
                ++covering[ctx.reach_from.target[k]];
    }
    std::vector<std::int32_t> by_size(stops.size());
    for (std::size_t s = 0; s < stops.size(); ++s)
        by_size[s] = static_cast<std::int32_t>(s);
    std::stable_sort(by_size.begin(), by_size.end(), [&](std::int32_t x, std::int32_t y) {
        return stops[x].goals.size() < stops[y].goals.size();
    });
    std::vector<char> kept(stops.size(), 1);
    for (const std::int32_t s : by_size) {
        if (stops[s].cell == ctx.start)
            continue;
        const bool redundant = std::all_of(stops[s].goals.begin(), stops[s].goals.end(),
                                           [&](std::int32_t g) { return covering[g] >= 2; });
        if (!redundant)
            continue;
        kept[s] = 0;
        const std::int32_t cell = stops[s].cell;
        for (std::int32_t k = ctx.reach_from.offset[cell]; k < ctx.reach_from.offset[cell + 1]; ++k)
            if (ctx.goal[ctx.reach_from.target[k]])
                --covering[ctx.reach_from.target[k]];
        for (const std::int32_t g : stops[s].goals) {
            for (std::int32_t k = ctx.reach_to.offset[g]; k < ctx.reach_to.offset[g + 1]; ++k) {
                const std::int32_t other = stop_of_cell[ctx.reach_to.target[k]];
                if (other >= 0 && kept[other]) {
                    stops[other].goals.push_back(g);
                    break;
                }
            }
        }
    }
    std::vector<Stop> out;
    for (std::size_t s = 0; s < stops.size(); ++s)
        if (kept[s])
            out.push_back(std::move(stops[s]));
    return out;
}

/// Steps 3-4: orders the stops as an open path from the start (nearest neighbour first when
/// asked, else in the given order; then 2-opt/Or-opt) and rebuilds the plan along shortest
/// paths, each stop's actuations on arrival.
Route route(const Context& ctx, const std::vector<Stop>& stops, bool nearest_first,
            double seconds) {
    std::vector<std::int32_t> node_cell{ctx.start};
    std::vector<const std::vector<std::int32_t>*> node_goals{nullptr};
    for (const Stop& stop : stops) {
        if (stop.cell == ctx.start) {
            node_goals[0] = &stop.goals;
            continue;
        }
        node_cell.push_back(stop.cell);
        node_goals.push_back(&stop.goals);
    }
    const std::size_t nodes = node_cell.size();
    std::vector<std::int32_t> dist(nodes * nodes);
    std::vector<std::int32_t> cell_dist(static_cast<std::size_t>(ctx.n)), queue;
    for (std::size_t u = 0; u < nodes; ++u) {
        bfs(ctx.adjacency, node_cell[u], cell_dist, queue, nullptr);
        for (std::size_t v = 0; v < nodes; ++v) {
            if (cell_dist[node_cell[v]] < 0)
                throw std::invalid_argument("improve_coverage_plan: a stop is unreachable");
            dist[u * nodes + v] = cell_dist[node_cell[v]];
        }
    }
    std::vector<std::int32_t> order(nodes);
    for (std::size_t u = 0; u < nodes; ++u)
        order[u] = static_cast<std::int32_t>(u);
    if (nearest_first) {
        std::vector<char> placed(nodes, 0);
        placed[0] = 1;
        for (std::size_t i = 1; i < nodes; ++i) {
            const std::size_t from = static_cast<std::size_t>(order[i - 1]);
            std::int32_t best = -1;
            for (std::size_t v = 1; v < nodes; ++v)
                if (!placed[v] &&
                    (best < 0 ||
                     dist[from * nodes + v] < dist[from * nodes + static_cast<std::size_t>(best)]))
                    best = static_cast<std::int32_t>(v);
            order[i] = best;
            placed[static_cast<std::size_t>(best)] = 1;
        }
    }
    if (nodes > 2) {
        TourOptions budget = ctx.options;
        budget.time_limit = seconds;
        improve_order(order, dist, nodes, budget, std::chrono::steady_clock::now());
    }

    Route out;
    out.stops = static_cast<int>(nodes) - (node_goals[0] ? 0 : 1);
    std::vector<std::int32_t> parent(static_cast<std::size_t>(ctx.n), -1), path;
    auto actuate_at = [&](std::int32_t node) {
        if (node_goals[node])
            for (const std::int32_t g : *node_goals[node])
                out.plan.push_back({CoverageStep::Kind::actuate, node_cell[node], g});
    };
    actuate_at(order[0]);
    for (std::size_t i = 1; i < nodes; ++i) {
        const std::int32_t from = node_cell[order[i - 1]], to = node_cell[order[i]];
        bfs(ctx.adjacency, from, cell_dist, queue, &parent);
        path.clear();
        for (std::int32_t v = to; v != from; v = parent[v])
            path.push_back(v);
        std::int32_t cur = from;
        for (auto it = path.rbegin(); it != path.rend(); ++it) {
            out.plan.push_back({CoverageStep::Kind::navigate, cur, *it});
            cur = *it;
        }
        actuate_at(order[i]);
    }
    return out;
}

bool shorter(const Route& a, std::size_t length, int stops) {
    return a.plan.size() < length || (a.plan.size() == length && a.stops < stops);
}

} // namespace

std::vector<CoverageStep> improve_coverage_plan(const CellGraph& graph,
                                                const std::vector<CoverageStep>& plan,
                                                const TourOptions& options, TourStats* stats) {
    const auto t0 = std::chrono::steady_clock::now();
    const int n = graph.num_cells;
    if (n <= 0 || graph.start < 0 || graph.start >= n)
        throw std::invalid_argument("improve_coverage_plan: start cell outside the graph");
    check_ids(graph.edges, n, "edges");
    check_ids(graph.reach, n, "reach");
    Context ctx;
    ctx.n = n;
    ctx.start = graph.start;
    ctx.adjacency = build_csr(n, graph.edges, true);
    ctx.reach_from = build_csr(n, graph.reach, false);
    std::vector<std::int32_t> reversed(graph.reach.size());
    for (std::size_t k = 0; k + 1 < graph.reach.size(); k += 2) {
        reversed[k] = graph.reach[k + 1];
        reversed[k + 1] = graph.reach[k];
    }
    ctx.reach_to = build_csr(n, reversed, false);
    ctx.goal.assign(static_cast<std::size_t>(n), 0);
    ctx.options = options;

    // Two candidate stop sets, each pruned, ordered and routed: the search's own stops (in its
    // order), and a greedy set cover (nearest neighbour first); the shortest plan wins.
    const std::vector<Stop> found = stops_of_plan(ctx, plan);
    const int stops_before = static_cast<int>(found.size());
    const Route from_search = route(ctx, drop_redundant(ctx, found), false, options.time_limit / 2);
    const Route from_cover =
        route(ctx, drop_redundant(ctx, greedy_cover(ctx)), true, options.time_limit / 2);
    const Route& best =
        shorter(from_cover, from_search.plan.size(), from_search.stops) ? from_cover : from_search;
    const bool better = shorter(best, plan.size(), stops_before);
    if (stats) {
        stats->stops_before = stops_before;
        stats->stops_after = better ? best.stops : stops_before;
        stats->length_before = static_cast<int>(plan.size());
        stats->length_after = static_cast<int>(better ? best.plan.size() : plan.size());
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return better ? best.plan : plan;
}

} // namespace actmap::coverage
