#include "actmap/coverage/tour_improvement.hpp"
// The pass's internal graph pieces, tested directly below.
#include "../../../cpp/src/coverage/cell_graph_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>

using actmap::coverage::CellGraph;
using actmap::coverage::CoverageStep;
using actmap::coverage::improve_coverage_plan;
using actmap::coverage::TourOptions;
using actmap::coverage::TourStats;
using Kind = CoverageStep::Kind;

namespace {

/// A path graph 0 - 1 - ... - (n-1); each cell reaches its own goal (goal id = cell id).
CellGraph path_graph(int n) {
    CellGraph g;
    g.num_cells = n;
    for (int v = 0; v + 1 < n; ++v) {
        g.edges.push_back(v);
        g.edges.push_back(v + 1);
    }
    for (int v = 0; v < n; ++v) {
        g.reach.push_back(v);
        g.reach.push_back(v);
    }
    return g;
}

CoverageStep nav(int a, int b) { return {Kind::navigate, a, b}; }
CoverageStep act(int at, int goal) { return {Kind::actuate, at, goal}; }

/// Replays a plan on the graph; returns the goals actuated, or throws if a step is invalid.
std::set<int> replay(const CellGraph& g, const std::vector<CoverageStep>& plan) {
    std::set<std::pair<int, int>> edges, reach;
    for (std::size_t k = 0; k < g.edges.size(); k += 2) {
        edges.insert({g.edges[k], g.edges[k + 1]});
        edges.insert({g.edges[k + 1], g.edges[k]});
    }
    for (std::size_t k = 0; k < g.reach.size(); k += 2)
        reach.insert({g.reach[k], g.reach[k + 1]});
    int at = g.start;
    std::set<int> goals;
    for (const CoverageStep& s : plan) {
        if (s.a != at)
            throw std::logic_error("step from elsewhere");
        if (s.kind == Kind::navigate) {
            if (!edges.count({s.a, s.b}))
                throw std::logic_error("not an edge");
            at = s.b;
        } else {
            if (!reach.count({s.a, s.b}))
                throw std::logic_error("out of reach");
            goals.insert(s.b);
        }
    }
    return goals;
}

} // namespace

TEST(TourImprovement, ReordersAZigZagIntoOneSweep) {
    CellGraph g = path_graph(5);
    g.start = 0;
    // Actuate 4 first, then walk back to 1, 2, 3: 4 + 3 navigations; a sweep needs 4.
    std::vector<CoverageStep> plan{act(0, 0), nav(0, 1), nav(1, 2), nav(2, 3), nav(3, 4),
                                   act(4, 4), nav(4, 3), nav(3, 2), nav(2, 1), act(1, 1),
                                   nav(1, 2), act(2, 2), nav(2, 3), act(3, 3)};
    TourStats stats;
    const auto out = improve_coverage_plan(g, plan, {}, &stats);
    EXPECT_EQ(replay(g, out), replay(g, plan));
    EXPECT_EQ(out.size(), 5u + 4u); // 5 actuations, 4 navigations
    EXPECT_EQ(stats.length_before, static_cast<int>(plan.size()));
    EXPECT_EQ(stats.length_after, 9);
}

TEST(TourImprovement, DropsStopsWhoseGoalsAreReachedElsewhere) {
    // Cells 0 - 1 - 2; from cell 1 the robot reaches goals 0, 1 and 2.
    CellGraph g = path_graph(3);
    g.reach.insert(g.reach.end(), {1, 0, 1, 2});
    const std::vector<CoverageStep> plan{act(0, 0), nav(0, 1), act(1, 1), nav(1, 2), act(2, 2)};
    TourStats stats;
    const auto out = improve_coverage_plan(g, plan, {}, &stats);
    EXPECT_EQ(replay(g, out), (std::set<int>{0, 1, 2}));
    // The start stop stays (standing there is free); cell 2's goal moves to cell 1.
    EXPECT_EQ(out.size(), 4u);
    EXPECT_EQ(stats.stops_before, 3);
    EXPECT_EQ(stats.stops_after, 2);
}

TEST(TourImprovement, NeverReturnsALongerPlan) {
    CellGraph g = path_graph(4);
    const std::vector<CoverageStep> plan{act(0, 0), nav(0, 1), act(1, 1), nav(1, 2),
                                         act(2, 2), nav(2, 3), act(3, 3)};
    const auto out = improve_coverage_plan(g, plan);
    EXPECT_EQ(out.size(), plan.size());
    EXPECT_EQ(replay(g, out), replay(g, plan));
}

TEST(TourImprovement, RejectsPlansOfAnotherGraph) {
    CellGraph g = path_graph(3);
    EXPECT_THROW(improve_coverage_plan(g, {nav(0, 2)}), std::invalid_argument); // no edge
    EXPECT_THROW(improve_coverage_plan(g, {nav(1, 2)}), std::invalid_argument); // not there
    EXPECT_THROW(improve_coverage_plan(g, {act(0, 2)}), std::invalid_argument); // out of reach
    g.start = 7;
    EXPECT_THROW(improve_coverage_plan(g, {}), std::invalid_argument);
}

namespace {

/// A rows x cols 4-connected grid, cell id r * cols + c, each cell reaching its own goal.
CellGraph grid_graph(int rows, int cols) {
    CellGraph g;
    g.num_cells = rows * cols;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int v = r * cols + c;
            if (c + 1 < cols)
                g.edges.insert(g.edges.end(), {v, v + 1});
            if (r + 1 < rows)
                g.edges.insert(g.edges.end(), {v, v + cols});
            g.reach.insert(g.reach.end(), {v, v});
        }
    return g;
}

/// A plan that actuates `goals` in the given order along shortest grid paths (row first).
std::vector<CoverageStep> walk(int cols, int start, const std::vector<int>& goals) {
    std::vector<CoverageStep> plan;
    int at = start;
    for (const int goal : goals) {
        while (at != goal) {
            const int r = at / cols, c = at % cols, gr = goal / cols, gc = goal % cols;
            const int next = r != gr ? at + (gr > r ? cols : -cols) : at + (gc > c ? 1 : -1);
            plan.push_back(nav(at, next));
            at = next;
        }
        plan.push_back(act(at, goal));
    }
    return plan;
}

} // namespace

// Thousands of stops over a graph of tens of thousands of cells take the neighbour-list search
// (no stops x stops matrix): the plan must still be valid, achieve the same goals and come
// close to the best order. Here every 4th cell of every 4th row of a 120 x 120 grid is a goal
// (900 stops, 14,400 cells: 13 M stop-cell pairs), visited in a scrambled order; a serpentine
// sweep needs 899 x 4 navigations at most (~3,600), the scrambled walk about 25 times more.
TEST(TourImprovement, LargeGraphsGetANearOptimalOrderWithoutAMatrix) {
    const int n = 120;
    CellGraph g = grid_graph(n, n);
    std::vector<int> goals;
    for (int r = 0; r < n; r += 4)
        for (int c = 0; c < n; c += 4)
            goals.push_back(r * n + c);
    // A fixed scramble (multiplicative stride, coprime with 900), start cell first.
    std::vector<int> scrambled;
    for (std::size_t k = 0; k < goals.size(); ++k)
        scrambled.push_back(goals[(k * 397) % goals.size()]);
    g.start = scrambled[0];
    const auto plan = walk(n, g.start, scrambled);
    TourStats stats;
    TourOptions options;
    options.time_limit = 60.0; // never reached: the search ends at its local optimum
    const auto out = improve_coverage_plan(g, plan, options, &stats);
    EXPECT_EQ(replay(g, out), replay(g, plan));
    const std::size_t actuations = goals.size();
    const std::size_t sweep = 4 * (goals.size() - 1);
    EXPECT_LT(out.size() * 10, plan.size());
    EXPECT_LE(out.size() - actuations, sweep * 11 / 10) << "navigations far above a sweep";
}

// The time limit bounds the whole pass, the distances included: out of time before any
// candidate is complete, the pass returns the input plan (never a worse one).
TEST(TourImprovement, ATimeLimitOfZeroReturnsTheInputPlan) {
    const int n = 120;
    CellGraph g = grid_graph(n, n);
    std::vector<int> goals;
    for (int k = 0; k < 900; ++k)
        goals.push_back((k * 4133) % (n * n));
    g.start = goals[0];
    const auto plan = walk(n, g.start, goals);
    TourOptions options;
    options.time_limit = 0.0;
    TourStats stats;
    const auto out = improve_coverage_plan(g, plan, options, &stats);
    ASSERT_EQ(out.size(), plan.size());
    for (std::size_t s = 0; s < plan.size(); ++s) {
        EXPECT_EQ(out[s].kind, plan[s].kind);
        EXPECT_EQ(out[s].a, plan[s].a);
        EXPECT_EQ(out[s].b, plan[s].b);
    }
    EXPECT_EQ(stats.length_after, stats.length_before);
}

// A stop raised before the pass: no candidate is routed, the input plan comes back (a plan of
// the task), and the stats say it was stopped; the same pass unstopped improves the plan.
TEST(TourImprovement, AStopRaisedBeforeReturnsTheInputPlan) {
    const int n = 60;
    CellGraph g = grid_graph(n, n);
    std::vector<int> goals;
    for (int k = 0; k < 300; ++k)
        goals.push_back((k * 1213 + 7) % (n * n));
    g.start = goals[0];
    const auto plan = walk(n, g.start, goals);
    std::atomic<bool> stop{true};
    TourOptions options;
    options.stop = &stop;
    TourStats stats;
    const auto out = improve_coverage_plan(g, plan, options, &stats);
    ASSERT_EQ(out.size(), plan.size());
    EXPECT_TRUE(stats.stopped);
    EXPECT_EQ(replay(g, out), replay(g, plan));
    stop = false;
    TourStats unstopped;
    EXPECT_LT(improve_coverage_plan(g, plan, options, &unstopped).size(), plan.size());
    EXPECT_FALSE(unstopped.stopped);
}

// A stop raised while the pass runs on 14,400 stops in a scrambled order (about 0.25 s of
// work on an idle machine, 60 s allowed) ends it, with a valid plan achieving the same goals.
// The stop comes 10 ms in: the pass must not finish before it, however fast the machine.
TEST(TourImprovement, AStopRaisedWhileItRunsEndsIt) {
    const int n = 240;
    CellGraph g = grid_graph(n, n);
    std::vector<int> goals;
    for (int r = 0; r < n; r += 2)
        for (int c = 0; c < n; c += 2)
            goals.push_back(r * n + c);
    std::vector<int> scrambled;
    for (std::size_t k = 0; k < goals.size(); ++k)
        scrambled.push_back(goals[(k * 3989) % goals.size()]);
    g.start = scrambled[0];
    const auto plan = walk(n, g.start, scrambled);
    std::atomic<bool> stop{false};
    TourOptions options;
    options.time_limit = 60.0;
    options.stop = &stop;
    TourStats stats;
    std::thread raiser([&stop] {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        stop = true;
    });
    const auto t0 = std::chrono::steady_clock::now();
    const auto out = improve_coverage_plan(g, plan, options, &stats);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    raiser.join();
    EXPECT_TRUE(stats.stopped) << "the pass ended on its own after " << seconds << " s";
    EXPECT_LT(seconds, 20.0); // bounded, not a speed test
    EXPECT_EQ(replay(g, out), replay(g, plan));
    EXPECT_LE(out.size(), plan.size());
}

// The neighbour-list pieces themselves (internal to the pass, cell_graph_search.hpp).
namespace detail = actmap::coverage::detail;

namespace {

/// A 60 x 60 grid with a wall across the middle (one gap), nodes on a scattered set of cells.
struct Walled {
    CellGraph graph;
    detail::Csr adjacency;
    std::vector<std::int32_t> node_cell;
};

Walled walled_grid() {
    const int n = 60;
    Walled w;
    CellGraph full = grid_graph(n, n);
    auto wall = [&](int v) { return v / n == 30 && v % n != 57; };
    for (std::size_t k = 0; k < full.edges.size(); k += 2)
        if (!wall(full.edges[k]) && !wall(full.edges[k + 1]))
            w.graph.edges.insert(w.graph.edges.end(), {full.edges[k], full.edges[k + 1]});
    w.graph.num_cells = n * n;
    w.adjacency = detail::build_csr(n * n, w.graph.edges, true);
    for (int k = 0; k < 300; ++k) {
        const int v = (k * 1213 + 7) % (n * n);
        if (!wall(v) && std::find(w.node_cell.begin(), w.node_cell.end(), v) == w.node_cell.end())
            w.node_cell.push_back(v);
    }
    return w;
}

} // namespace

// Every answer equals a plain breadth-first search: exact when within the limit, above the
// limit otherwise (the landmark bounds prune, they never cut a shortest path); asked again in
// another order and with other limits, cached answers stay right.
TEST(NodeDistances, AnswersEqualBreadthFirstSearch) {
    const Walled w = walled_grid();
    detail::NodeDistances d(w.adjacency, w.node_cell, 6);
    std::vector<std::int32_t> dist(static_cast<std::size_t>(w.graph.num_cells)), queue;
    const auto m = static_cast<std::int32_t>(w.node_cell.size());
    for (int round = 0; round < 2; ++round)
        for (std::int32_t a = 0; a < m; a += 7) {
            detail::bfs(w.adjacency, w.node_cell[a], dist.data(), queue, nullptr);
            for (std::int32_t b = 0; b < m; ++b) {
                const std::int32_t truth = dist[w.node_cell[b]];
                const std::int32_t limit = (a * 31 + b * 17 + round * 5) % 90;
                const std::int32_t got = d.within(b, a, limit);
                if (truth <= limit)
                    ASSERT_EQ(got, truth) << a << " " << b << " limit " << limit;
                else
                    ASSERT_GT(got, limit) << a << " " << b << " truth " << truth;
                ASSERT_EQ(d.exact(a, b), truth);
            }
        }
    // The near lists hold the nearest nodes with their exact distances, nearest first.
    for (std::int32_t a = 0; a < m; ++a) {
        detail::bfs(w.adjacency, w.node_cell[a], dist.data(), queue, nullptr);
        std::vector<std::int32_t> others;
        for (std::int32_t b = 0; b < m; ++b)
            if (b != a)
                others.push_back(dist[w.node_cell[b]]);
        std::sort(others.begin(), others.end());
        std::size_t k = 0;
        for (auto nb = d.near_begin(a); nb != d.near_end(a); ++nb, ++k) {
            ASSERT_EQ(nb->dist, dist[w.node_cell[nb->node]]);
            ASSERT_EQ(nb->dist, others[k]);
        }
        ASSERT_EQ(k, 6u);
    }
}

// The neighbour-list 2-opt/Or-opt keeps node 0 first, keeps every node, and turns a scrambled
// order into one within 10 % of the sweep (its bookkeeping of edge lengths is checked by
// recomputing the path's length from scratch).
TEST(NodeDistances, NeighbourListSearchUnscramblesAnOrder) {
    const int n = 120;
    const CellGraph g = grid_graph(n, n);
    const detail::Csr adjacency = detail::build_csr(n * n, g.edges, true);
    std::vector<std::int32_t> cells;
    for (int r = 0; r < n; r += 4)
        for (int c = 0; c < n; c += 4)
            cells.push_back(r * n + c);
    detail::NodeDistances d(adjacency, cells, 10);
    std::vector<std::int32_t> order{0};
    for (std::size_t k = 1; k < cells.size(); ++k)
        order.push_back(static_cast<std::int32_t>((k * 397) % cells.size()));
    auto length = [&](const std::vector<std::int32_t>& o) {
        long total = 0;
        for (std::size_t k = 0; k + 1 < o.size(); ++k) {
            const int a = cells[o[k]], b = cells[o[k + 1]];
            total += std::abs(a / n - b / n) + std::abs(a % n - b % n); // grid: Manhattan
        }
        return total;
    };
    const long before = length(order);
    ASSERT_TRUE(detail::improve_open_path_near(
        order, d, 24, 50, std::chrono::steady_clock::now() + std::chrono::seconds(60)));
    EXPECT_EQ(order[0], 0);
    std::vector<std::int32_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < sorted.size(); ++k)
        ASSERT_EQ(sorted[k], static_cast<std::int32_t>(k));
    const long after = length(order);
    const long sweep = 4 * static_cast<long>(cells.size() - 1);
    EXPECT_LT(after * 10, before);
    EXPECT_LE(after, sweep * 11 / 10);
}
