// A robot's goal agenda: its parts are a partition of the goals; the parts' plans one after the
// other are a plan of the robot's whole task (checked by walking the steps on its cell graph,
// not by the planner); the limits hold for the whole agenda. And the indexed pruning
// (RelevantFacts) keeps exactly the facts of the plain algorithm it replaced, written out
// below as the reference, from any start.

#include "actmap/actuation/actuation_map.hpp"
#include "actmap/actuation/waypoint_grid.hpp"
#include "actmap/coverage/coverage_task.hpp"
#include "actmap/coverage/goal_agenda.hpp"
#include "actmap/errors.hpp"
#include "actmap/planning/search/solve.hpp"

#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <random>
#include <set>
#include <string>
#include <utility>

namespace actmap {
namespace {

using actuation::WaypointGrid;
using coverage::CoverageStep;
using coverage::RobotFacts;

using test::make_grid;

/// Rooms and pillars: a 40 x 64 map, walls with doors every 16 columns and random pillars.
test::TextMap offices(unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<std::string> lines(40, std::string(64, '.'));
    for (int r = 0; r < 40; ++r)
        for (int c = 0; c < 64; ++c)
            if (r == 0 || c == 0 || r == 39 || c == 63 || (c % 16 == 0 && (r < 17 || r > 22)))
                lines[r][c] = '#';
    std::uniform_int_distribution<int> row(2, 37), col(2, 61);
    for (int k = 0; k < 25; ++k)
        lines[row(rng)][col(rng)] = '#';
    lines[20][3] = '.'; // the start
    return test::text_map(lines);
}

WaypointGrid office_grid(unsigned seed) {
    return make_grid(offices(seed),
                     {test::robot("small", 0, 20, 3, 2), test::robot("wide", 1, 20, 3, 3)}, 2);
}

std::vector<std::int32_t> feasible_goals(const WaypointGrid& g, std::size_t r) {
    std::vector<std::int32_t> out;
    for (std::size_t k = 0; k < g.goals().size(); ++k)
        if (g.robots()[r].feasible[k])
            out.push_back(g.goals()[k]);
    return out;
}

// The pruning as it was first written: a breadth-first tree over the whole graph, then a scan
// of every edge and reach pair of the robot.
RobotFacts reference_facts(const WaypointGrid& grid, const actuation::RobotCells& robot,
                           const std::vector<std::int32_t>& goals, int margin, std::int32_t start) {
    const int n = grid.cell_rows() * grid.cell_cols();
    std::vector<std::vector<std::int32_t>> adj(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < robot.edges.size(); i += 2) {
        adj[robot.edges[i]].push_back(robot.edges[i + 1]);
        adj[robot.edges[i + 1]].push_back(robot.edges[i]);
    }
    std::set<std::int32_t> is_goal(goals.begin(), goals.end());
    std::vector<std::int32_t> parent(static_cast<std::size_t>(n), -2);
    std::vector<std::int32_t> queue{start};
    parent[start] = -1;
    for (std::size_t i = 0; i < queue.size(); ++i)
        for (std::int32_t t : adj[queue[i]])
            if (parent[t] == -2) {
                parent[t] = queue[i];
                queue.push_back(t);
            }
    std::vector<char> keep(static_cast<std::size_t>(n), 0);
    keep[start] = 1;
    for (std::size_t i = 0; i < robot.reach.size(); i += 2) {
        std::int32_t x = robot.reach[i];
        if (!is_goal.count(robot.reach[i + 1]) || parent[x] == -2)
            continue;
        for (; x >= 0 && !keep[x]; x = parent[x])
            keep[x] = 1;
    }
    for (int step = 0; step < margin; ++step) {
        std::vector<char> next = keep;
        for (int c = 0; c < n; ++c)
            if (keep[c])
                for (std::int32_t t : adj[c])
                    next[t] = 1;
        keep = next;
    }
    RobotFacts out{robot.name, start, {}, {}};
    for (std::size_t i = 0; i < robot.edges.size(); i += 2)
        if (keep[robot.edges[i]] && keep[robot.edges[i + 1]])
            out.edges.insert(out.edges.end(), {robot.edges[i], robot.edges[i + 1]});
    for (std::size_t i = 0; i < robot.reach.size(); i += 2)
        if (keep[robot.reach[i]] && is_goal.count(robot.reach[i + 1]))
            out.reach.insert(out.reach.end(), {robot.reach[i], robot.reach[i + 1]});
    return out;
}

/// Walks `steps` on the robot's own cell graph from its start: every navigate must follow an
/// edge from where the robot stands, every actuate a reach pair from there. Returns the goals
/// actuated; fails the test at the first step that cannot be taken.
std::set<std::int32_t> walk(const actuation::RobotCells& robot,
                            const std::vector<CoverageStep>& steps) {
    std::set<std::pair<std::int32_t, std::int32_t>> edges, reach;
    for (std::size_t i = 0; i < robot.edges.size(); i += 2) {
        edges.insert({robot.edges[i], robot.edges[i + 1]});
        edges.insert({robot.edges[i + 1], robot.edges[i]});
    }
    for (std::size_t i = 0; i < robot.reach.size(); i += 2)
        reach.insert({robot.reach[i], robot.reach[i + 1]});
    std::int32_t at = robot.start;
    std::set<std::int32_t> actuated;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const CoverageStep& s = steps[i];
        EXPECT_EQ(s.a, at) << "step " << i << " does not start where the robot stands";
        if (s.kind == CoverageStep::Kind::navigate) {
            EXPECT_TRUE(edges.count({s.a, s.b})) << "step " << i << ": no edge";
            at = s.b;
        } else {
            EXPECT_TRUE(reach.count({s.a, s.b})) << "step " << i << ": no reach pair";
            actuated.insert(s.b);
        }
    }
    return actuated;
}

TEST(GoalAgenda, IndexedPruningKeepsTheReferenceFactsFromAnyStart) {
    std::mt19937 rng(7);
    for (unsigned seed : {1u, 2u, 3u}) {
        const WaypointGrid g = office_grid(seed);
        for (std::size_t r = 0; r < g.robots().size(); ++r) {
            const actuation::RobotCells& robot = g.robots()[r];
            const coverage::RelevantFacts relevant(g, robot);
            std::vector<std::int32_t> goals = feasible_goals(g, r);
            for (int trial = 0; trial < 6; ++trial) {
                std::shuffle(goals.begin(), goals.end(), rng);
                const std::vector<std::int32_t> some(
                    goals.begin(), goals.begin() + (trial * 7 + 1) % goals.size());
                const std::int32_t start =
                    trial == 0 ? robot.start : robot.cells[rng() % robot.cells.size()];
                for (int margin : {0, 1, 3}) {
                    SCOPED_TRACE("seed " + std::to_string(seed) + " robot " + robot.name +
                                 " trial " + std::to_string(trial) + " margin " +
                                 std::to_string(margin));
                    const RobotFacts want = reference_facts(g, robot, some, margin, start);
                    const RobotFacts got = relevant(some, margin, start);
                    EXPECT_EQ(got.start, want.start);
                    EXPECT_EQ(got.edges, want.edges);
                    EXPECT_EQ(got.reach, want.reach);
                    const RobotFacts plain =
                        coverage::relevant_facts(g, robot, some, margin, trial == 0 ? -1 : start);
                    EXPECT_EQ(plain.edges, want.edges);
                    EXPECT_EQ(plain.reach, want.reach);
                }
            }
        }
    }
}

TEST(GoalAgenda, PartsPartitionTheGoalsAndFewGoalsStayOnePart) {
    const WaypointGrid g = office_grid(4);
    for (std::size_t r = 0; r < g.robots().size(); ++r) {
        std::vector<std::int32_t> goals = feasible_goals(g, r);
        std::reverse(goals.begin(), goals.end()); // not ascending: one part keeps this order
        const std::size_t n = goals.size();
        ASSERT_GT(n, 40u);
        const coverage::GoalAgenda whole =
            coverage::goal_agenda(g, static_cast<int>(r), goals, static_cast<int>(n));
        ASSERT_EQ(whole.parts.size(), 1u);
        EXPECT_EQ(whole.parts[0], goals);
        for (int k : {1, 5, 16, 40}) {
            const coverage::GoalAgenda agenda =
                coverage::goal_agenda(g, static_cast<int>(r), goals, k);
            const std::size_t m = (n + k - 1) / k;
            ASSERT_EQ(agenda.parts.size(), m) << k;
            std::vector<std::int32_t> all;
            std::size_t least = n, most = 0;
            for (const std::vector<std::int32_t>& part : agenda.parts) {
                EXPECT_TRUE(std::is_sorted(part.begin(), part.end()));
                EXPECT_LE(part.size(), static_cast<std::size_t>(k));
                least = std::min(least, part.size());
                most = std::max(most, part.size());
                all.insert(all.end(), part.begin(), part.end());
            }
            EXPECT_LE(most - least, 1u);
            std::sort(all.begin(), all.end());
            std::vector<std::int32_t> want = goals;
            std::sort(want.begin(), want.end());
            EXPECT_EQ(all, want) << k;
        }
    }
}

TEST(GoalAgenda, PartsPlannedInTurnAreAPlanOfTheRobotsWholeTask) {
    for (unsigned seed : {5u, 6u}) {
        const WaypointGrid g = office_grid(seed);
        for (std::size_t r = 0; r < g.robots().size(); ++r) {
            const std::vector<std::int32_t> goals = feasible_goals(g, r);
            for (int k : {1, 7, 50, 100000})
                for (int margin : {0, 2, -1}) {
                    if (margin != 0 && k == 1)
                        continue; // a part per goal: the whole graph each time is slow
                    SCOPED_TRACE("seed " + std::to_string(seed) + " robot " + g.robots()[r].name +
                                 " part_goals " + std::to_string(k) + " margin " +
                                 std::to_string(margin));
                    const coverage::GoalAgenda agenda =
                        coverage::goal_agenda(g, static_cast<int>(r), goals, k, margin);
                    const coverage::AgendaPlan plan = coverage::solve_agenda(g, agenda);
                    ASSERT_EQ(plan.search.status, planning::SearchStatus::solved);
                    EXPECT_EQ(plan.parts_planned, static_cast<int>(agenda.parts.size()));
                    EXPECT_EQ(plan.search.stats.plan_length, static_cast<int>(plan.steps.size()));
                    const std::set<std::int32_t> actuated = walk(g.robots()[r], plan.steps);
                    EXPECT_EQ(actuated, std::set<std::int32_t>(goals.begin(), goals.end()));
                }
        }
    }
}

TEST(GoalAgenda, OnePartIsTheTaskAndPlanOfOneSearch) {
    const WaypointGrid g = office_grid(8);
    const std::vector<std::int32_t> goals = feasible_goals(g, 0);
    const coverage::AgendaPlan plan =
        coverage::solve_agenda(g, coverage::goal_agenda(g, 0, goals, 100000));
    std::vector<CoverageStep> ops;
    const planning::StripsTask task = coverage::build_coverage_task(
        g, coverage::relevant_facts(g, g.robots()[0], goals, 0), goals, &ops);
    const planning::SearchResult one = planning::solve(task);
    ASSERT_EQ(one.status, planning::SearchStatus::solved);
    ASSERT_EQ(plan.steps.size(), one.plan.size());
    for (std::size_t i = 0; i < one.plan.size(); ++i) {
        const CoverageStep& want = ops[static_cast<std::size_t>(one.plan[i])];
        EXPECT_EQ(plan.steps[i].kind, want.kind);
        EXPECT_EQ(plan.steps[i].a, want.a);
        EXPECT_EQ(plan.steps[i].b, want.b);
    }
    EXPECT_EQ(plan.search.stats.expansions, one.stats.expansions);
}

TEST(GoalAgenda, LimitsHoldForTheWholeAgenda) {
    const WaypointGrid g = office_grid(9);
    const std::vector<std::int32_t> goals = feasible_goals(g, 0);
    const coverage::GoalAgenda agenda = coverage::goal_agenda(g, 0, goals, 5);
    ASSERT_GT(agenda.parts.size(), 3u);
    planning::SolveOptions o;
    o.limits.max_expansions = 30;
    const coverage::AgendaPlan capped = coverage::solve_agenda(g, agenda, o);
    EXPECT_EQ(capped.search.status, planning::SearchStatus::limit_reached);
    EXPECT_EQ(capped.search.stats.limit, "expansions");
    EXPECT_LE(capped.search.stats.expansions, 30);
    EXPECT_TRUE(capped.steps.empty());
    EXPECT_LT(capped.parts_planned, static_cast<int>(agenda.parts.size()));

    std::atomic<bool> stop{true};
    planning::SolveOptions stopped;
    stopped.limits.stop = &stop;
    const std::vector<coverage::AgendaPlan> both =
        coverage::solve_agendas(g, {agenda, agenda}, stopped);
    ASSERT_EQ(both.size(), 2u);
    for (const coverage::AgendaPlan& p : both) {
        EXPECT_EQ(p.search.status, planning::SearchStatus::limit_reached);
        EXPECT_EQ(p.search.stats.limit, "stopped");
        EXPECT_EQ(p.parts_planned, 0);
    }
}

TEST(GoalAgenda, HostileInputIsATypedError) {
    const WaypointGrid g = office_grid(10);
    const std::vector<std::int32_t> goals = feasible_goals(g, 0);
    EXPECT_THROW(coverage::goal_agenda(g, 2, goals, 8), GridError);
    EXPECT_THROW(coverage::goal_agenda(g, -1, goals, 8), GridError);
    EXPECT_THROW(coverage::goal_agenda(g, 0, goals, 0), InputError);
    EXPECT_THROW(coverage::goal_agenda(g, 0, goals, 8, -2), InputError);
    EXPECT_THROW(coverage::goal_agenda(g, 0, {1 << 20}, 8), GridError);
    coverage::GoalAgenda bad = coverage::goal_agenda(g, 0, goals, 8);
    bad.robot = 7;
    EXPECT_THROW(coverage::solve_agenda(g, bad), GridError);
    // A start off the robot's graph (an obstacle cell: no navigable pixel).
    const actuation::RobotCells& robot = g.robots()[0];
    std::int32_t off = 0;
    while (std::binary_search(robot.cells.begin(), robot.cells.end(), off))
        ++off;
    EXPECT_THROW(coverage::relevant_facts(g, robot, goals, 0, off), GridError);
}

} // namespace
} // namespace actmap
