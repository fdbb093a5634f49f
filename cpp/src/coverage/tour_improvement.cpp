#include "actmap/coverage/tour_improvement.hpp"

#include "cell_graph_search.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace actmap::coverage {

namespace {

using detail::bfs;
using detail::build_csr;
using detail::Csr;

using Stop = CoverageStop;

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
    std::vector<std::int32_t>
        start_dist;            ///< breadth-first distances from the start (-1: unreachable)
    std::size_t reachable = 0; ///< cells reachable from the start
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
        // Made only for a message: a string per step was a tenth of a large plan's setup.
        auto where = [s] { return "improve_coverage_plan: step " + std::to_string(s) + ": "; };
        if (step.a != at)
            throw std::invalid_argument(where() + "the robot is at cell " + std::to_string(at) +
                                        ", not " + std::to_string(step.a));
        if (step.b < 0 || step.b >= ctx.n)
            throw std::invalid_argument(where() + "cell outside the graph");
        if (step.kind == CoverageStep::Kind::navigate) {
            if (!ctx.adjacency.contains(step.a, step.b))
                throw std::invalid_argument(where() + "cells are not connected");
            at = step.b;
            continue;
        }
        if (!ctx.reach_from.contains(step.a, step.b))
            throw std::invalid_argument(where() + "goal out of reach");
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
    const std::vector<std::int32_t>& dist = ctx.start_dist;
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

using Clock = std::chrono::steady_clock;

/// Whether the caller raised the stop flag (TourOptions::stop).
bool stop_raised(const Context& ctx) {
    return ctx.options.stop != nullptr && ctx.options.stop->load(std::memory_order_relaxed);
}

/// Past `deadline`, or stopped: the pass ends without this route.
bool must_end(const Context& ctx, Clock::time_point deadline) {
    return stop_raised(ctx) || Clock::now() > deadline;
}

/// Up to how many stop-to-cell pairs (stops x cells the robot reaches) the distances between
/// the stops are a full matrix, one breadth-first search per stop, and the order is improved
/// by the exhaustive 2-opt/Or-opt of detail::improve_open_path; beyond it, by the same moves
/// on neighbour lists (detail::improve_open_path_near). Measured (stops of the search's plan x
/// reachable cells): every robot of the paper's six problems and of data/scenarios lies below
/// 1.1 M pairs (at most 761 stops), warehouse-10's about 5.4 M (those stay exact); the robots
/// of the 3000 x 3000 px building (benchmarks/scale building-20) lie at 8.4-114 M, where the
/// matrix took 0.7-9 s a robot and the exhaustive passes did not finish in 5 s.
constexpr double kMatrixPairs = 8.0e6;
/// Nearest stops per stop in the neighbour lists.
constexpr std::size_t kNeighbours = 16;
/// Longest segment an Or-opt move of the neighbour-list search moves. Measured on the
/// building's 20 robots (plan length after the pass, all robots; one thread): neighbours 10
/// and segments of 3, as the exhaustive search: 83,960 (today's exhaustive search: 82,435);
/// segments of 12: 82,729; 16 neighbours, segments of 24: 82,381 in 3.3 s.
constexpr std::int32_t kSegment = 24;

/// Steps 3-4: orders the stops as an open path from the start (nearest neighbour first when
/// asked, else in the given order; then 2-opt/Or-opt) and rebuilds the plan along shortest
/// paths, each stop's actuations on arrival. The neighbour-list search starts from the
/// nearest-neighbour order unless `keep_order` (the caller's candidate): its local moves do
/// not repair the long jumps of the search's order (measured on the building: 83,960 actions
/// from the search's order, 83,322 from nearest neighbour). `seconds` bounds the local search,
/// `deadline` the whole call: past it no route is returned (the caller keeps what it has).
std::optional<Route> route(const Context& ctx, const std::vector<Stop>& stops, bool nearest_first,
                           bool keep_order, double seconds, Clock::time_point deadline,
                           bool local_search = true) {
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
    for (const std::int32_t c : node_cell)
        if (ctx.start_dist[c] < 0)
            throw std::invalid_argument("improve_coverage_plan: a stop is unreachable");
    // The local search's own limit starts when it does (after the distances).
    auto search_deadline = [&] {
        return std::min(deadline, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(seconds)));
    };
    std::vector<std::int32_t> cell_dist(static_cast<std::size_t>(ctx.n), -1), queue;
    std::vector<std::int32_t> order(nodes);
    for (std::size_t u = 0; u < nodes; ++u)
        order[u] = static_cast<std::int32_t>(u);
    if (keep_order && !local_search && !nearest_first) {
        // The given order as it is: no distances needed before the legs.
    } else if (static_cast<double>(nodes) * ctx.reachable <= kMatrixPairs) {
        std::vector<std::int32_t> dist(nodes * nodes);
        // Each search stops once it has found every stop's cell (detail::bfs_until: exact).
        std::vector<char> is_node(static_cast<std::size_t>(ctx.n), 0);
        std::size_t node_cells = 0;
        for (const std::int32_t c : node_cell)
            if (!is_node[c]) {
                is_node[c] = 1;
                ++node_cells;
            }
        for (std::size_t u = 0; u < nodes; ++u) {
            if (stop_raised(ctx) || ((u & 63) == 63 && Clock::now() > deadline))
                return std::nullopt;
            detail::bfs_until(ctx.adjacency, node_cell[u], cell_dist.data(), queue, nullptr,
                              is_node.data(), node_cells);
            for (std::size_t v = 0; v < nodes; ++v)
                dist[u * nodes + v] = cell_dist[node_cell[v]];
            detail::reset_bfs(cell_dist.data(), queue);
        }
        if (nearest_first) {
            std::vector<char> placed(nodes, 0);
            placed[0] = 1;
            for (std::size_t i = 1; i < nodes; ++i) {
                const std::size_t from = static_cast<std::size_t>(order[i - 1]);
                std::int32_t best = -1;
                for (std::size_t v = 1; v < nodes; ++v)
                    if (!placed[v] &&
                        (best < 0 || dist[from * nodes + v] <
                                         dist[from * nodes + static_cast<std::size_t>(best)]))
                        best = static_cast<std::int32_t>(v);
                order[i] = best;
                placed[static_cast<std::size_t>(best)] = 1;
            }
        }
        if (nodes > 2 && local_search)
            detail::improve_open_path(
                order,
                [&](std::int32_t a, std::int32_t b) {
                    return dist[static_cast<std::size_t>(a) * nodes + static_cast<std::size_t>(b)];
                },
                ctx.options.max_passes, search_deadline(), ctx.options.stop);
    } else {
        detail::NodeDistances near(ctx.adjacency, node_cell, kNeighbours, ctx.options.stop);
        if (must_end(ctx, deadline))
            return std::nullopt;
        if (nearest_first || !keep_order) {
            // The nearest unplaced stop: from the neighbour list when one is left there,
            // else by a search that stops at the first unplaced stop's cell.
            std::vector<char> unplaced(static_cast<std::size_t>(ctx.n), 0);
            std::vector<std::int32_t> node_of_cell(static_cast<std::size_t>(ctx.n), -1);
            for (std::size_t v = 1; v < nodes; ++v) {
                unplaced[node_cell[v]] = 1;
                node_of_cell[node_cell[v]] = static_cast<std::int32_t>(v);
            }
            for (std::size_t i = 1; i < nodes; ++i) {
                if ((i & 63) == 0 && stop_raised(ctx))
                    return std::nullopt;
                const std::int32_t from = order[i - 1];
                std::int32_t best = -1;
                for (auto nb = near.near_begin(from); nb != near.near_end(from); ++nb)
                    if (unplaced[node_cell[nb->node]]) {
                        best = nb->node;
                        break; // nearest first
                    }
                if (best < 0) {
                    detail::bfs_until(ctx.adjacency, node_cell[from], cell_dist.data(), queue,
                                      nullptr, unplaced.data(), 1);
                    // The search ends after the layer's cell that found one: the first
                    // unplaced cell in its queue is the nearest.
                    for (const std::int32_t c : queue)
                        if (unplaced[c]) {
                            best = node_of_cell[c];
                            break;
                        }
                    detail::reset_bfs(cell_dist.data(), queue);
                }
                order[i] = best;
                unplaced[node_cell[best]] = 0;
            }
        }
        if (local_search)
            detail::improve_open_path_near(order, near, kSegment, ctx.options.max_passes,
                                           search_deadline(), ctx.options.stop);
    }
    // A stopped local search leaves a valid order, but the caller wants no more work.
    if (stop_raised(ctx))
        return std::nullopt;

    Route out;
    out.stops = static_cast<int>(nodes) - (node_goals[0] ? 0 : 1);
    std::vector<std::int32_t> parent(static_cast<std::size_t>(ctx.n), -1), path;
    auto actuate_at = [&](std::int32_t node) {
        if (node_goals[node])
            for (const std::int32_t g : *node_goals[node])
                out.plan.push_back({CoverageStep::Kind::actuate, node_cell[node], g});
    };
    actuate_at(order[0]);
    std::vector<char> is_target(static_cast<std::size_t>(ctx.n), 0);
    for (std::size_t i = 1; i < nodes; ++i) {
        if ((i & 63) == 0 && stop_raised(ctx))
            return std::nullopt; // the legs of a large robot take tens of ms
        const std::int32_t from = node_cell[order[i - 1]], to = node_cell[order[i]];
        // The leg's search stops at its target: the same parents as a full search up to it.
        is_target[to] = 1;
        detail::bfs_until(ctx.adjacency, from, cell_dist.data(), queue, &parent, is_target.data(),
                          1);
        is_target[to] = 0;
        detail::reset_bfs(cell_dist.data(), queue);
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

/// Whether a plan of `length` actions and `stops` stops beats one of `other_length` and
/// `other_stops` under `objective`; length = navigations + actuations, and the parallel steps
/// of one robot's plan are navigations + stops (parallel_plan.py: a stop's actuations share one
/// step), so steps = length - actuations + stops with the same actuations on both sides.
bool better_than(TourObjective objective, std::size_t length, int stops, std::size_t other_length,
                 int other_stops) {
    const long a = static_cast<long>(length), b = static_cast<long>(other_length);
    if (objective == TourObjective::makespan && a + stops != b + other_stops)
        return a + stops < b + other_stops;
    return a < b || (a == b && stops < other_stops);
}

/// The caller's candidate as stops of this plan's goals: checked against the graph; goals the
/// plan does not actuate are dropped, and when it misses one of the plan's goals the candidate
/// is not used (nullopt-like: an empty vector and `usable` false).
std::vector<Stop> candidate_stops(const Context& ctx, const std::vector<Stop>& candidate,
                                  bool& usable) {
    const std::vector<std::int32_t>& dist = ctx.start_dist;
    std::vector<char> seen(static_cast<std::size_t>(ctx.n), 0);
    std::vector<Stop> out;
    for (const Stop& stop : candidate) {
        auto where = [&stop] {
            return "improve_coverage_plan: candidate stop at cell " + std::to_string(stop.cell) +
                   ": ";
        };
        if (stop.cell < 0 || stop.cell >= ctx.n)
            throw std::invalid_argument(where() + "cell outside the graph");
        if (dist[stop.cell] < 0)
            throw std::invalid_argument(where() + "the robot cannot reach it");
        Stop kept{stop.cell, {}};
        for (const std::int32_t g : stop.goals) {
            if (g < 0 || g >= ctx.n || !ctx.reach_from.contains(stop.cell, g))
                throw std::invalid_argument(where() + "goal " + std::to_string(g) +
                                            " out of reach");
            if (ctx.goal[g] && !seen[g]) {
                seen[g] = 1;
                kept.goals.push_back(g);
            }
        }
        if (!kept.goals.empty())
            out.push_back(std::move(kept));
    }
    usable = true;
    for (std::int32_t g = 0; g < ctx.n; ++g)
        if (ctx.goal[g] && !seen[g])
            usable = false;
    // Two candidate stops on one cell become one (route() expects distinct cells).
    std::vector<std::int32_t> first(static_cast<std::size_t>(ctx.n), -1);
    std::vector<Stop> merged;
    for (Stop& stop : out) {
        if (first[stop.cell] >= 0) {
            auto& goals = merged[static_cast<std::size_t>(first[stop.cell])].goals;
            goals.insert(goals.end(), stop.goals.begin(), stop.goals.end());
        } else {
            first[stop.cell] = static_cast<std::int32_t>(merged.size());
            merged.push_back(std::move(stop));
        }
    }
    return merged;
}

} // namespace

std::vector<CoverageStep> improve_coverage_plan(const CellGraph& graph,
                                                const std::vector<CoverageStep>& plan,
                                                const TourOptions& options, TourStats* stats,
                                                const std::vector<CoverageStop>* candidate) {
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
    ctx.start_dist.resize(static_cast<std::size_t>(n));
    {
        std::vector<std::int32_t> queue;
        bfs(ctx.adjacency, ctx.start, ctx.start_dist.data(), queue, nullptr);
        ctx.reachable = queue.size();
    }
    ctx.options = options;

    // Candidate stop sets, each pruned, ordered and routed: the search's own stops (in its
    // order), a greedy set cover (nearest neighbour first) and, when given, the caller's stops
    // (in their order); the best plan under the objective wins.
    const std::vector<Stop> found = stops_of_plan(ctx, plan);
    const int stops_before = static_cast<int>(found.size());
    bool use_candidate = false;
    const std::vector<Stop> given =
        candidate ? candidate_stops(ctx, *candidate, use_candidate) : std::vector<Stop>{};
    // The time limit bounds the whole pass: each candidate's local search gets its share, and
    // a candidate still being measured out at the deadline is dropped (the input plan is
    // the fallback, so the result is never worse than it).
    const double share = options.time_limit / (use_candidate ? 3 : 2);
    const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(options.time_limit));
    if (use_candidate && options.keep_candidate) {
        std::optional<Route> kept = route(ctx, given, false, true, 0.0, deadline, false);
        if (kept) {
            if (stats) {
                stats->stops_before = stops_before;
                stats->stops_after = kept->stops;
                stats->length_before = static_cast<int>(plan.size());
                stats->length_after = static_cast<int>(kept->plan.size());
                stats->seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                stats->stopped = stop_raised(ctx);
            }
            return kept->plan;
        }
    }
    std::vector<Route> routes;
    auto add = [&](std::optional<Route> r) {
        if (r)
            routes.push_back(std::move(*r));
    };
    if (!stop_raised(ctx))
        add(route(ctx, drop_redundant(ctx, found), false, false, share, deadline));
    if (!must_end(ctx, deadline))
        add(route(ctx, drop_redundant(ctx, greedy_cover(ctx)), true, false, share, deadline));
    if (use_candidate && !must_end(ctx, deadline))
        add(route(ctx, drop_redundant(ctx, given), false, true, share, deadline));
    const Route* best = routes.empty() ? nullptr : &routes[0];
    for (const Route& r : routes)
        if (better_than(options.objective, r.plan.size(), r.stops, best->plan.size(), best->stops))
            best = &r;
    // The input's parallel steps count each run of actuations (between two navigations) once,
    // even when it returns to a cell: its stops for the comparison are those runs.
    int runs = 0;
    for (std::size_t s = 0; s < plan.size(); ++s)
        runs += plan[s].kind == CoverageStep::Kind::actuate &&
                (s == 0 || plan[s - 1].kind != CoverageStep::Kind::actuate);
    const bool better = best != nullptr && better_than(options.objective, best->plan.size(),
                                                       best->stops, plan.size(), runs);
    if (stats) {
        stats->stops_before = stops_before;
        stats->stops_after = better ? best->stops : stops_before;
        stats->length_before = static_cast<int>(plan.size());
        stats->length_after = static_cast<int>(better ? best->plan.size() : plan.size());
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        stats->stopped = stop_raised(ctx);
    }
    return better ? best->plan : plan;
}

} // namespace actmap::coverage
