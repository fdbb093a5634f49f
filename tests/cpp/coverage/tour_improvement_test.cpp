#include "actmap/coverage/tour_improvement.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <utility>

using actmap::coverage::CellGraph;
using actmap::coverage::CoverageStep;
using actmap::coverage::improve_coverage_plan;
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
