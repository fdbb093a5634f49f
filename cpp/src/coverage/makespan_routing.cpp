// The routing's entry points: the inputs checked and laid out as the search's robots (its
// state and phases: makespan_search.hpp), and the start distances the bounds read.

#include "actmap/coverage/makespan_routing.hpp"

#include "cell_graph_search.hpp"
#include "makespan_search.hpp"
#include "routing_distances.hpp"

#include "actmap/errors.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace actmap::coverage {

namespace {

using detail::Csr;
using routing::Robot;
using routing::Search;

/// Robot r's cost model, its edge costs laid out as its adjacency (build_csr's fill order).
void set_costs(Robot& robot, const RobotCosts& costs, const CellGraph& g, std::size_t r) {
    const std::string where = "route_min_makespan: robot " + std::to_string(r) + ": ";
    if (costs.stop_cost < 0 || costs.goal_cost < 0)
        throw std::invalid_argument(where + "stop and goal costs must be >= 0");
    robot.stop_cost = costs.stop_cost;
    robot.goal_cost = costs.goal_cost;
    if (costs.finish < -1 || costs.finish >= g.num_cells)
        throw std::invalid_argument(where + "finish cell " + std::to_string(costs.finish) +
                                    " outside 0.." + std::to_string(g.num_cells - 1));
    robot.finish = costs.finish;
    if (costs.edge_costs.empty())
        return;
    if (costs.edge_costs.size() * 2 != g.edges.size())
        throw std::invalid_argument(where + std::to_string(costs.edge_costs.size()) +
                                    " edge costs for " + std::to_string(g.edges.size() / 2) +
                                    " edges");
    robot.weight.assign(robot.adjacency.target.size(), 0);
    std::vector<std::int32_t> fill(robot.adjacency.offset.begin(),
                                   robot.adjacency.offset.end() - 1);
    for (std::size_t e = 0; e < costs.edge_costs.size(); ++e) {
        const std::int32_t w = costs.edge_costs[e];
        if (w <= 0)
            throw std::invalid_argument(where + "edge cost " + std::to_string(w) +
                                        " is not positive");
        const std::int32_t a = g.edges[2 * e], b = g.edges[2 * e + 1];
        robot.weight[static_cast<std::size_t>(fill[a]++)] = w;
        robot.weight[static_cast<std::size_t>(fill[b]++)] = w;
    }
}

void check_pairs(const std::vector<std::int32_t>& pairs, int n, std::size_t robot,
                 const char* what) {
    const std::string where = "route_min_makespan: robot " + std::to_string(robot) + ": ";
    if (pairs.size() % 2 != 0)
        throw std::invalid_argument(where + what + " must hold (a, b) pairs");
    for (const std::int32_t v : pairs)
        if (v < 0 || v >= n)
            throw std::invalid_argument(where + what + " names cell " + std::to_string(v) +
                                        " outside 0.." + std::to_string(n - 1));
}

} // namespace

MakespanRouting route_min_makespan(const std::vector<CellGraph>& graphs,
                                   const std::vector<std::int32_t>& goals,
                                   const MakespanOptions& options) {
    // The time limit counts from here, and the stop is polled from here on: laying out 100
    // robots' graphs, reach and start distances on 51,615 cells took about a second before the
    // search's first check (benchmarks/interrupt, the routing rows).
    const auto started = std::chrono::steady_clock::now();
    const auto stopped_at = [&](std::size_t laid_out) {
        if (options.stop != nullptr && options.stop->load(std::memory_order_relaxed))
            throw PlanningError("route_min_makespan: stopped before the routing (" +
                                std::to_string(laid_out) + " of " + std::to_string(graphs.size()) +
                                " robots laid out)");
    };
    if (graphs.empty())
        throw std::invalid_argument("route_min_makespan: there are no robots");
    const int n = graphs.front().num_cells;
    if (n <= 0)
        throw std::invalid_argument("route_min_makespan: the graphs have no cells");
    if (!(options.time_limit >= 0) || options.max_iterations < 0 || options.stall_iterations < 0)
        throw std::invalid_argument("route_min_makespan: negative limits");
    if (!(options.territory_slack >= 0) || !(options.territory_weight >= 0))
        throw std::invalid_argument(
            "route_min_makespan: the territory slack and weight must be >= 0");
    if (options.neighbours.size() % 2 != 0)
        throw std::invalid_argument("route_min_makespan: neighbours must hold (a, b) pairs");
    for (const std::int32_t v : options.neighbours)
        if (v < 0 || v >= n)
            throw std::invalid_argument("route_min_makespan: neighbours name cell " +
                                        std::to_string(v) + " outside 0.." + std::to_string(n - 1));
    std::vector<std::int32_t> goal_index(static_cast<std::size_t>(n), -1);
    for (std::size_t i = 0; i < goals.size(); ++i) {
        const std::int32_t g = goals[i];
        if (g < 0 || g >= n)
            throw std::invalid_argument("route_min_makespan: goal cell " + std::to_string(g) +
                                        " outside 0.." + std::to_string(n - 1));
        if (goal_index[g] >= 0)
            throw std::invalid_argument("route_min_makespan: goal cell " + std::to_string(g) +
                                        " listed twice");
        goal_index[g] = static_cast<std::int32_t>(i);
    }
    const int count = static_cast<int>(goals.size());
    if (!options.costs.empty() && options.costs.size() != graphs.size())
        throw std::invalid_argument("route_min_makespan: " + std::to_string(options.costs.size()) +
                                    " cost models for " + std::to_string(graphs.size()) +
                                    " robots");
    std::vector<Robot> robots(graphs.size());
    std::vector<char> reachable(goals.size(), 0);
    std::vector<std::int32_t> queue;
    for (std::size_t r = 0; r < graphs.size(); ++r) {
        stopped_at(r); // a robot's layout is O(its edges and reach): bounded work per poll
        const CellGraph& g = graphs[r];
        if (g.num_cells != n)
            throw std::invalid_argument("route_min_makespan: robot " + std::to_string(r) + " has " +
                                        std::to_string(g.num_cells) + " cells, not " +
                                        std::to_string(n));
        if (g.start < 0 || g.start >= n)
            throw std::invalid_argument("route_min_makespan: robot " + std::to_string(r) +
                                        ": start cell outside the graph");
        check_pairs(g.edges, n, r, "edges");
        check_pairs(g.reach, n, r, "reach");
        Robot& robot = robots[r];
        robot.adjacency = detail::build_csr(n, g.edges, true);
        if (!options.costs.empty())
            set_costs(robot, options.costs[r], g, r);
        robot.start = g.start;
        robot.start_dist.assign(static_cast<std::size_t>(n), -1);
        detail::bfs(robot.adjacency, g.start, robot.start_dist.data(), queue, nullptr);
        if (robot.finish >= 0 && robot.start_dist[static_cast<std::size_t>(robot.finish)] < 0)
            throw std::invalid_argument("route_min_makespan: robot " + std::to_string(r) +
                                        ": finish cell " + std::to_string(robot.finish) +
                                        " is not connected to its start");
        // Reach to the goals of this call only, from cells connected to the start, once each.
        std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
        for (std::size_t k = 0; k + 1 < g.reach.size(); k += 2) {
            const std::int32_t c = g.reach[k], goal = goal_index[g.reach[k + 1]];
            if (goal >= 0 && robot.start_dist[c] >= 0)
                pairs.emplace_back(c, goal);
        }
        std::sort(pairs.begin(), pairs.end());
        pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
        std::vector<std::int32_t> from, to;
        for (const auto& [c, goal] : pairs) {
            from.push_back(c);
            from.push_back(goal);
            to.push_back(goal);
            to.push_back(c);
            reachable[goal] = 1;
        }
        robot.reach_from = detail::build_csr(n, from, false);
        robot.reach_to = detail::build_csr(count, to, false);
    }
    for (std::size_t i = 0; i < goals.size(); ++i)
        if (!reachable[i])
            throw std::invalid_argument("route_min_makespan: goal cell " +
                                        std::to_string(goals[i]) + " is reached by no robot");
    if (goals.empty()) {
        MakespanRouting out;
        out.routes.resize(graphs.size());
        return out;
    }
    stopped_at(graphs.size());
    return Search(std::move(robots), n, goals, options, started).run();
}

std::vector<std::int32_t> start_distances(const std::vector<CellGraph>& graphs) {
    std::vector<std::int32_t> out, queue;
    if (graphs.empty())
        return out;
    const int n = graphs.front().num_cells;
    if (n <= 0)
        throw std::invalid_argument("start_distances: the graphs have no cells");
    out.resize(graphs.size() * static_cast<std::size_t>(n));
    for (std::size_t r = 0; r < graphs.size(); ++r) {
        const CellGraph& g = graphs[r];
        if (g.num_cells != n)
            throw std::invalid_argument("start_distances: robot " + std::to_string(r) + " has " +
                                        std::to_string(g.num_cells) + " cells, not " +
                                        std::to_string(n));
        if (g.start < 0 || g.start >= n)
            throw std::invalid_argument("start_distances: robot " + std::to_string(r) +
                                        ": start cell outside the graph");
        check_pairs(g.edges, n, r, "edges");
        detail::bfs(detail::build_csr(n, g.edges, true), g.start,
                    out.data() + r * static_cast<std::size_t>(n), queue, nullptr);
    }
    return out;
}

} // namespace actmap::coverage
