// The coverage task built straight from the waypoint grid equals the task that parsing and
// grounding its PDDL text gives: same fact names in the same order, same operators (names,
// order, preconditions, effects), same initial state and goal. Pruned tasks keep the goals
// reachable and only hold operators of the full task.

#include "actmap/actuation/actuation_map.hpp"
#include "actmap/actuation/waypoint_grid.hpp"
#include "actmap/coverage/coverage_task.hpp"
#include "actmap/errors.hpp"
#include "actmap/planning/pddl/pddl_source.hpp"
#include "actmap/planning/pddl/read_task.hpp"
#include "actmap/planning/search/solve.hpp"

#include "test_grids.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace actmap {
namespace {

using actuation::WaypointGrid;
using coverage::RobotFacts;

const std::string kDomain = std::string(ACTMAP_DATA_DIR) + "/domains/coverage.pddl";

using test::make_grid;

planning::StripsTask parsed(const std::string& text) {
    return planning::read_task(planning::PddlSource::from_file(kDomain),
                               planning::PddlSource::from_text(text, "<problem>"));
}

std::vector<int> ids(planning::IdRange r) { return {r.begin(), r.end()}; }

void expect_same_task(const planning::StripsTask& a, const planning::StripsTask& b) {
    ASSERT_EQ(a.fact_names(), b.fact_names());
    ASSERT_EQ(a.operator_names(), b.operator_names());
    EXPECT_EQ(a.init(), b.init());
    EXPECT_EQ(a.goal(), b.goal());
    EXPECT_EQ(a.negative_goal(), b.negative_goal());
    EXPECT_EQ(a.warnings(), b.warnings());
    for (int op = 0; op < a.num_operators(); ++op) {
        EXPECT_EQ(ids(a.preconditions(op)), ids(b.preconditions(op))) << a.operator_name(op);
        EXPECT_EQ(ids(a.add_effects(op)), ids(b.add_effects(op))) << a.operator_name(op);
        EXPECT_EQ(ids(a.delete_effects(op)), ids(b.delete_effects(op))) << a.operator_name(op);
    }
}

/// The goals of robot r that it can reach (all of them when `every` is set, else every other).
std::vector<std::int32_t> goals_of(const WaypointGrid& g, std::size_t r, bool every) {
    std::vector<std::int32_t> out;
    for (std::size_t k = 0; k < g.goals().size(); ++k)
        if (g.robots()[r].feasible[k] && (every || k % 3 == 0))
            out.push_back(g.goals()[k]);
    return out;
}

void check_grid(const WaypointGrid& g) {
    for (std::size_t r = 0; r < g.robots().size(); ++r) {
        for (bool every : {true, false}) {
            const std::vector<std::int32_t> goals = goals_of(g, r, every);
            for (int margin : {-1, 0, 2}) {
                const RobotFacts facts =
                    margin < 0 ? coverage::robot_facts(g.robots()[r])
                               : coverage::relevant_facts(g, g.robots()[r], goals, margin);
                const std::string text =
                    coverage::coverage_problem_text(g, "p-" + g.robots()[r].name, {&facts}, goals);
                SCOPED_TRACE(g.robots()[r].name + " margin " + std::to_string(margin));
                expect_same_task(coverage::build_coverage_task(g, facts, goals), parsed(text));
            }
        }
    }
}

TEST(CoverageTask, EqualsTheParsedTextOnTwoRooms) {
    check_grid(make_grid(test::doorway(),
                         {test::robot("Small", 0, 2, 2, 2), test::robot("big", 1, 5, 10, 3)}, 2));
}

TEST(CoverageTask, EqualsTheParsedTextWithLineOfSight) {
    auto seeing = test::robot("seer", 0, 2, 2, 6);
    seeing.line_of_sight = true;
    check_grid(make_grid(test::doorway(), {seeing, test::robot("disk", 0, 6, 12, 6)}, 3));
}

TEST(CoverageTask, EqualsTheParsedTextOnARoomWithSpacingOne) {
    check_grid(make_grid(test::room9(), {test::robot("r1", 1, 4, 4, 2)}, 1));
}

TEST(CoverageTask, ARobotThatCannotMoveKeepsItsStartFolded) {
    // One free cell per robot: no edges, so (at r start) is always true and folded away.
    const WaypointGrid g = make_grid(test::room9(), {test::robot("r1", 3, 4, 4, 3)}, 9);
    ASSERT_TRUE(g.robots()[0].edges.empty());
    check_grid(g);
    const RobotFacts all = coverage::robot_facts(g.robots()[0]);
    EXPECT_TRUE(coverage::build_coverage_task(g, all, {}).init().empty());
}

TEST(CoverageTask, UnreachableAndEmptyGoals) {
    const WaypointGrid g = make_grid(
        test::doorway(), {test::robot("a", 0, 2, 2, 1), test::robot("b", 1, 5, 10, 1)}, 2);
    // Every goal for each robot, feasible or not (the paper's configuration without EC).
    for (std::size_t r = 0; r < 2; ++r) {
        const RobotFacts all = coverage::robot_facts(g.robots()[r]);
        for (const std::vector<std::int32_t>& goals : {g.goals(), std::vector<std::int32_t>{}}) {
            const std::string text = coverage::coverage_problem_text(g, "x", {&all}, goals);
            expect_same_task(coverage::build_coverage_task(g, all, goals), parsed(text));
        }
    }
}

TEST(CoverageTask, EachOperatorsStepNamesItAsTheGridNamesCells) {
    // The operator table (what a plan of operator ids is read as) and the two sides of the
    // waypoint naming rule: the task's writer (append_waypoint) and WaypointGrid::waypoint_name
    // with its inverse cell_of_name give the same names.
    const WaypointGrid g = make_grid(
        test::doorway(), {test::robot("Seer", 0, 2, 2, 3), test::robot("b", 1, 5, 10, 1)}, 2);
    for (std::size_t r = 0; r < g.robots().size(); ++r) {
        const RobotFacts all = coverage::robot_facts(g.robots()[r]);
        std::vector<coverage::CoverageStep> steps{{coverage::CoverageStep::Kind::navigate, 7, 7}};
        const planning::StripsTask task = coverage::build_coverage_task(g, all, g.goals(), &steps);
        ASSERT_EQ(steps.size(), static_cast<std::size_t>(task.num_operators()));
        std::string robot = all.name;
        std::transform(robot.begin(), robot.end(), robot.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        for (int op = 0; op < task.num_operators(); ++op) {
            const coverage::CoverageStep& s = steps[static_cast<std::size_t>(op)];
            const bool navigate = s.kind == coverage::CoverageStep::Kind::navigate;
            EXPECT_EQ(task.operator_name(op), std::string(navigate ? "(navigate " : "(actuate ") +
                                                  robot + " " + g.waypoint_name(s.a) + " " +
                                                  g.waypoint_name(s.b) + ")");
            EXPECT_EQ(g.cell_of_name(g.waypoint_name(s.a)), s.a);
            EXPECT_EQ(g.cell_of_name(g.waypoint_name(s.b)), s.b);
        }
    }
    for (std::int32_t c = 0; c < g.cell_rows() * g.cell_cols(); ++c)
        EXPECT_EQ(g.cell_of_name(g.waypoint_name(c)), c);
}

TEST(CoverageTask, HostileIdsAreGridErrors) {
    const WaypointGrid g = make_grid(test::room9(), {test::robot("r1", 1, 4, 4, 2)}, 3);
    RobotFacts bad = coverage::robot_facts(g.robots()[0]);
    EXPECT_THROW(coverage::build_coverage_task(g, bad, {999}), GridError);
    EXPECT_THROW(coverage::build_coverage_task(g, bad, {-1}), GridError);
    EXPECT_THROW(coverage::build_coverage_task(g, bad, {g.goals()[0], g.goals()[0]}), GridError);
    EXPECT_THROW(coverage::relevant_facts(g, g.robots()[0], {12345}, 0), GridError);
    bad.edges.push_back(70000);
    EXPECT_THROW(coverage::build_coverage_task(g, bad, {}), GridError);
    EXPECT_THROW(coverage::coverage_problem_text(g, "x", {&bad}, {}), GridError);
    bad = coverage::robot_facts(g.robots()[0]);
    bad.start = -5;
    EXPECT_THROW(coverage::build_coverage_task(g, bad, {}), GridError);
    const RobotFacts good = coverage::robot_facts(g.robots()[0]);
    // A file the system refuses is a WriteError naming the file and its errno, not bad input.
    try {
        coverage::write_coverage_problem("/nonexistent-dir/x.pddl", g, "x", {&good}, {});
        ADD_FAILURE() << "no WriteError";
    } catch (const WriteError& e) {
        EXPECT_EQ(e.path(), "/nonexistent-dir/x.pddl");
        EXPECT_EQ(e.code(), ENOENT);
    }
    if (std::FILE* full = std::fopen("/dev/full", "wb")) { // Linux: every write is ENOSPC
        std::fclose(full);
        try {
            coverage::write_coverage_problem("/dev/full", g, "x", {&good}, g.goals());
            ADD_FAILURE() << "no WriteError";
        } catch (const WriteError& e) {
            EXPECT_EQ(e.code(), ENOSPC);
        }
    }
}

TEST(CoverageTask, PrunedTasksAreSolvableAndUseOnlyFullTaskOperators) {
    const WaypointGrid g = make_grid(test::doorway(), {test::robot("a", 0, 2, 2, 1)}, 1);
    // Three goals in the left room: the right room's cells can matter to no plan.
    std::vector<std::int32_t> goals = goals_of(g, 0, true);
    ASSERT_GE(goals.size(), 3u);
    goals.resize(3);
    const planning::StripsTask full =
        coverage::build_coverage_task(g, coverage::robot_facts(g.robots()[0]), goals);
    const std::set<std::string> full_ops(full.operator_names().begin(),
                                         full.operator_names().end());
    for (int margin : {0, 1}) {
        const RobotFacts facts = coverage::relevant_facts(g, g.robots()[0], goals, margin);
        EXPECT_LT(facts.edges.size(), g.robots()[0].edges.size());
        const planning::StripsTask pruned = coverage::build_coverage_task(g, facts, goals);
        for (const std::string& op : pruned.operator_names())
            EXPECT_TRUE(full_ops.count(op)) << op;
        const planning::SearchResult result = planning::solve(pruned);
        ASSERT_EQ(result.status, planning::SearchStatus::solved);
    }
}

TEST(CoverageTask, WrittenFileIsTheText) {
    const WaypointGrid g = make_grid(
        test::doorway(), {test::robot("a", 0, 2, 2, 1), test::robot("B", 1, 5, 10, 2)}, 2);
    const RobotFacts a = coverage::robot_facts(g.robots()[0]);
    const RobotFacts b = coverage::robot_facts(g.robots()[1]);
    const std::vector<const RobotFacts*> robots = {&a, &b};
    const std::string path = ::testing::TempDir() + "/coverage_task_test.pddl";
    coverage::write_coverage_problem(path, g, "two", robots, g.goals());
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    EXPECT_EQ(s.str(), coverage::coverage_problem_text(g, "two", robots, g.goals()));
    EXPECT_NE(s.str().find("    a B - robot\n"), std::string::npos);
    std::remove(path.c_str());
}

} // namespace
} // namespace actmap
