// Keepout and goal-area masks (area_masks.hpp): keepout leaves L, is no obstacle for the reach
// or the line of sight; the goal area limits the goals; EC and the task agree throughout.
#include "actmap/actuation/area_masks.hpp"
#include "actmap/actuation/waypoint_grid.hpp"

#include "actmap/errors.hpp"
#include "test_maps.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

using namespace actmap::actuation;

using actmap::test::robot;
using actmap::test::text_map;

namespace {

// A mask of the map's shape from text: 'k' set, anything else not.
actmap::test::TextMap mask_of(const std::vector<std::string>& lines) {
    actmap::test::TextMap m;
    m.rows = static_cast<int>(lines.size());
    m.cols = static_cast<int>(lines.front().size());
    for (const auto& line : lines) {
        for (const char ch : line) {
            m.cells.push_back(ch == 'k' ? 1 : 0);
        }
    }
    return m;
}

// The component of `open` holding `start`, by a plain flood fill (the reference).
std::vector<std::uint8_t> flood(const std::vector<std::uint8_t>& open, int rows, int cols,
                                int start, int connectivity) {
    std::vector<std::uint8_t> seen(open.size(), 0);
    std::vector<int> stack{start};
    seen[start] = 1;
    while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        for (int dr = -1; dr <= 1; ++dr) {
            for (int dc = -1; dc <= 1; ++dc) {
                if ((dr == 0 && dc == 0) || (connectivity == 4 && dr != 0 && dc != 0)) {
                    continue;
                }
                const int r = u / cols + dr, c = u % cols + dc;
                if (r < 0 || c < 0 || r >= rows || c >= cols) {
                    continue;
                }
                const int v = r * cols + c;
                if (open[v] != 0 && seen[v] == 0) {
                    seen[v] = 1;
                    stack.push_back(v);
                }
            }
        }
    }
    return seen;
}

} // namespace

TEST(AreaMasks, KeepoutLeavesNavigableButNotReach) {
    // A keepout column splits the room's west from its east; the robot starts in the west.
    const auto room = text_map({"###########", "#.........#", "#.........#", "#.........#",
                                "#.........#", "#.........#", "###########"});
    const auto keep = mask_of({"...........", ".....k.....", ".....k.....", ".....k.....",
                               ".....k.....", ".....k.....", "..........."});
    const auto am = compute_actuation_map(room.view(), robot("r", 0, 3, 2, 1), 8, keep.view());
    const auto plain = compute_actuation_map(room.view(), robot("r", 0, 3, 2, 1), 8);
    EXPECT_EQ(am.free(), plain.free()); // C_free is the obstacles' (eq. 2), keepout is not one
    for (int r = 0; r < room.rows; ++r) {
        for (int c = 0; c < room.cols; ++c) {
            const std::size_t i = static_cast<std::size_t>(r) * room.cols + c;
            EXPECT_EQ(am.navigable()[i], c < 5 && room.cells[i] == 0 ? 1 : 0) << r << "," << c;
        }
    }
    // The keepout column itself is actuated from beside it (reach 1), the far side is not.
    EXPECT_EQ(am.actuation()[3 * room.cols + 5], 1);
    EXPECT_EQ(am.actuation()[3 * room.cols + 7], 0);
    EXPECT_EQ(am.cost()[3 * room.cols + 5], am.distance()[3 * room.cols + 4] + 1);
}

TEST(AreaMasks, KeepoutIsNoObstacleForLineOfSight) {
    const auto room = text_map({"#########", "#.......#", "#.......#", "#.......#", "#.......#",
                                "#.......#", "#########"});
    const auto keep = mask_of({".........", ".........", "...kkk...", "...kkk...", "...kkk...",
                               ".........", "........."});
    RobotModel seeing = robot("r", 0, 3, 1, 6);
    seeing.line_of_sight = true;
    const auto am = compute_actuation_map(room.view(), seeing, 8, keep.view());
    // The far side, behind the keepout block, is seen through it and reached.
    EXPECT_EQ(am.navigable()[3 * room.cols + 4], 0);
    EXPECT_EQ(am.actuation()[3 * room.cols + 6], 1);
}

TEST(AreaMasks, Errors) {
    const auto room = actmap::test::room9();
    const auto keep = mask_of({".........", ".........", ".........", ".........", "....k....",
                               ".........", ".........", ".........", "........."});
    EXPECT_THROW(compute_actuation_map(room.view(), robot("r", 0, 4, 4), 8, keep.view()),
                 actmap::RobotError);
    const auto small = mask_of({"...", "..."});
    EXPECT_THROW(compute_actuation_map(room.view(), robot("r", 0, 2, 2), 8, small.view()),
                 actmap::MapError);
    AreaMasks areas;
    areas.goal_area = small.view();
    EXPECT_THROW(build_waypoint_grid_of_robots(room.view(), {robot("r", 0, 2, 2)}, 3, 8, nullptr,
                                               nullptr, nullptr, areas),
                 actmap::MapError);
}

TEST(AreaMasks, RandomMapsAgreeWithReferenceAndKeepTheEquivalence) {
    std::mt19937 rng(24);
    int compared = 0;
    for (int trial = 0; trial < 120; ++trial) {
        const int rows = 8 + static_cast<int>(rng() % 18), cols = 8 + static_cast<int>(rng() % 18);
        actmap::test::TextMap m{rows, cols, std::vector<std::uint8_t>(rows * cols, 0)};
        actmap::test::TextMap keep{rows, cols, std::vector<std::uint8_t>(rows * cols, 0)};
        actmap::test::TextMap area{rows, cols, std::vector<std::uint8_t>(rows * cols, 0)};
        for (auto& v : m.cells) {
            v = rng() % 6 == 0;
        }
        for (auto& v : keep.cells) {
            v = rng() % 4 == 0;
        }
        for (auto& v : area.cells) {
            v = rng() % 3 != 0;
        }
        std::vector<RobotModel> team;
        for (int i = 0; i < rows * cols && team.size() < 3; ++i) {
            if (m.cells[i] == 0 && keep.cells[i] == 0 && rng() % 9 == 0) {
                RobotModel model = robot("r" + std::to_string(team.size()), 0, i / cols, i % cols,
                                         static_cast<int>(rng() % 4));
                model.line_of_sight = rng() % 2 == 0;
                team.push_back(model);
            }
        }
        if (team.empty()) {
            continue;
        }
        const int connectivity = rng() % 2 == 0 ? 4 : 8;
        const int spacing = 1 + static_cast<int>(rng() % 4);
        AreaMasks areas{keep.view(), area.view()};
        std::vector<ActuationMasks> masks;
        const auto grid = build_waypoint_grid_of_robots(m.view(), team, spacing, connectivity,
                                                        &masks, nullptr, nullptr, areas);
        // Goals: cells whose centre is free and in the goal area, nothing else.
        std::size_t expected_goals = 0;
        for (int cell = 0; cell < grid.cell_rows() * grid.cell_cols(); ++cell) {
            const auto centre = grid.centre_pixel(cell);
            const int i = centre[0] * cols + centre[1];
            expected_goals += m.cells[i] == 0 && area.cells[i] != 0;
        }
        ASSERT_EQ(grid.goals().size(), expected_goals);
        for (std::size_t g = 0; g < grid.goals().size(); ++g) {
            const int i = grid.goal_pixels()[2 * g] * cols + grid.goal_pixels()[2 * g + 1];
            EXPECT_NE(area.cells[i], 0);
        }
        for (std::size_t k = 0; k < team.size(); ++k) {
            // L = the component of (C_free minus keepout) holding the start (radius 0: C_free
            // is the free pixels).
            std::vector<std::uint8_t> open(rows * cols);
            for (int i = 0; i < rows * cols; ++i) {
                open[i] = m.cells[i] == 0 && keep.cells[i] == 0;
            }
            const auto expected =
                flood(open, rows, cols, team[k].start_row * cols + team[k].start_col, connectivity);
            EXPECT_EQ(masks[k].navigable, expected);
            const auto& cells = grid.robots()[k];
            for (std::size_t g = 0; g < grid.goals().size(); ++g) {
                EXPECT_EQ(cells.estimated_cost[g] >= 0, cells.task_cost[g] >= 0);
            }
        }
        ++compared;
    }
    EXPECT_GT(compared, 60);
}
