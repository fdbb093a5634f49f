#include "actmap/actuation/waypoint_grid.hpp"

#include "actmap/errors.hpp"
#include "test_maps.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace actmap::actuation;

using actmap::test::robot;

TEST(WaypointGrid, CellsCentresAndNames) {
    const auto room = actmap::test::room9();
    const auto am = compute_actuation_map(room.view(), robot("r1", 1, 4, 4));
    // Spacing 4 on 9 px: cells [0,4) [4,8) [8,9); the last one's centre (8) is the wall.
    const auto grid = build_waypoint_grid(room.view(), {&am}, 4);
    EXPECT_EQ(grid.cell_rows(), 3);
    EXPECT_EQ(grid.cell_cols(), 3);
    EXPECT_EQ(grid.centre_pixel(0), (std::array<int, 2>{1, 1}));
    EXPECT_EQ(grid.centre_pixel(4), (std::array<int, 2>{5, 5}));
    EXPECT_EQ(grid.centre_pixel(8), (std::array<int, 2>{8, 8}));
    EXPECT_EQ(grid.cell_bounds(5), (std::array<int, 4>{4, 8, 8, 9}));
    EXPECT_EQ(grid.goals(), (std::vector<std::int32_t>{0, 1, 3, 4}));
    EXPECT_EQ(grid.waypoint_name(5), "wp_1_2");
    EXPECT_THROW(grid.waypoint_name(9), actmap::GridError);
    EXPECT_EQ(grid.cell_of_pixel(8, 3), 6);
}

TEST(WaypointGrid, RoomByHand) {
    const auto room = actmap::test::room9();
    const auto am = compute_actuation_map(room.view(), robot("r1", 1, 4, 4));
    const auto grid = build_waypoint_grid(room.view(), {&am}, 3);
    // 3 x 3 cells with centres at pixel rows/cols 1, 4, 7: all free, all goals.
    ASSERT_EQ(grid.goals().size(), 9u);
    const auto& r = grid.robots().at(0);
    EXPECT_EQ(r.name, "r1");
    EXPECT_EQ(r.start, 4);
    // L = pixels 2..6 touches every cell.
    EXPECT_EQ(r.cells, (std::vector<std::int32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
    // 8-connected 3 x 3 grid: 6 horizontal + 6 vertical + 8 diagonal edges.
    EXPECT_EQ(r.edges.size() / 2, 20u);
    // Corner centres (1, 1) are sqrt(2) from L: unfeasible for reach 1. The cost of the edge
    // centre (1, 4) is 3, so EC = ceil(3 / 3) = 1; the centre (4, 4) costs 1, EC 1.
    EXPECT_EQ(r.estimated_cost, (std::vector<std::int32_t>{-1, 1, -1, 1, 1, 1, -1, 1, -1}));
    // Task cost: (4, 4) from the start cell itself; (1, 4) from cell 1 (pixel (2, 4)), 1 step.
    EXPECT_EQ(r.task_cost, (std::vector<std::int32_t>{-1, 2, -1, 2, 1, 2, -1, 2, -1}));
    EXPECT_EQ(grid.unfeasible(), (std::vector<std::uint8_t>{1, 0, 1, 0, 0, 0, 1, 0, 1}));
    // Goal 1 (centre (1, 4)) is reached only from cell 1 (pixels (2, 3..5) are within 1).
    std::vector<std::int32_t> from_for_goal1;
    for (std::size_t i = 0; i < r.reach.size(); i += 2) {
        if (r.reach[i + 1] == 1) {
            from_for_goal1.push_back(r.reach[i]);
        }
    }
    EXPECT_EQ(from_for_goal1, (std::vector<std::int32_t>{1}));
}

TEST(WaypointGrid, FourConnectivityHasNoDiagonalEdges) {
    const auto room = actmap::test::room9();
    const auto am = compute_actuation_map(room.view(), robot("r1", 1, 4, 4), 4);
    const auto grid = build_waypoint_grid(room.view(), {&am}, 3);
    EXPECT_EQ(grid.robots()[0].edges.size() / 2, 12u);
}

TEST(WaypointGrid, EstimatedCostFeasibleIffTaskCostFeasible) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 40; ++trial) {
        const int rows = 12 + static_cast<int>(rng() % 20);
        const int cols = 12 + static_cast<int>(rng() % 20);
        actmap::test::TextMap m;
        m.rows = rows;
        m.cols = cols;
        m.cells.resize(static_cast<std::size_t>(rows) * cols);
        std::bernoulli_distribution obstacle(0.12);
        for (auto& c : m.cells) {
            c = obstacle(rng) ? 1 : 0;
        }
        const int radius = static_cast<int>(rng() % 2);
        const int act = static_cast<int>(rng() % 5);
        const int connectivity = trial % 2 == 0 ? 8 : 4;
        const int spacing = 1 + static_cast<int>(rng() % 5);
        // Start on the first pixel of C_free, if any.
        bool placed = false;
        for (int r = 0; r < rows && !placed; ++r) {
            for (int c = 0; c < cols && !placed; ++c) {
                try {
                    const auto am = compute_actuation_map(m.view(), robot("x", radius, r, c, act),
                                                          connectivity);
                    placed = true;
                    const auto grid = build_waypoint_grid(m.view(), {&am}, spacing);
                    const auto& rc = grid.robots()[0];
                    for (std::size_t k = 0; k < grid.goals().size(); ++k) {
                        ASSERT_EQ(rc.estimated_cost[k] >= 0, rc.task_cost[k] >= 0)
                            << "trial " << trial << " goal " << k;
                        // A goal's optimum in the task is at least one action.
                        ASSERT_TRUE(rc.task_cost[k] < 0 || rc.task_cost[k] >= 1);
                    }
                } catch (const actmap::RobotError&) {
                }
            }
        }
    }
}

TEST(WaypointGrid, BadArguments) {
    const auto room = actmap::test::room9();
    const auto am = compute_actuation_map(room.view(), robot("r1", 1, 4, 4));
    EXPECT_THROW(build_waypoint_grid(room.view(), {&am}, 0), actmap::GridError);
    EXPECT_THROW(build_waypoint_grid(room.view(), {&am, &am}, 3), actmap::RobotError);
    EXPECT_NO_THROW(build_waypoint_grid(room.view(), {&am, &am}, 3, {"a", "b"}));
    EXPECT_THROW(build_waypoint_grid(room.view(), {&am}, 3, {"a", "b"}), actmap::GridError);
    const auto other = actmap::test::doorway();
    EXPECT_THROW(build_waypoint_grid(other.view(), {&am}, 3), actmap::MapError);
}
