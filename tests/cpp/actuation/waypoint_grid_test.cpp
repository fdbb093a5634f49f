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

namespace {

void expect_same_grid(const WaypointGrid& a, const WaypointGrid& b) {
    EXPECT_EQ(a.goals(), b.goals());
    EXPECT_EQ(a.goal_pixels(), b.goal_pixels());
    EXPECT_EQ(a.unfeasible(), b.unfeasible());
    ASSERT_EQ(a.robots().size(), b.robots().size());
    for (std::size_t i = 0; i < a.robots().size(); ++i) {
        const RobotCells& x = a.robots()[i];
        const RobotCells& y = b.robots()[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.start, y.start);
        EXPECT_EQ(x.cells, y.cells);
        EXPECT_EQ(x.edges, y.edges);
        EXPECT_EQ(x.reach, y.reach);
        EXPECT_EQ(x.estimated_cost, y.estimated_cost);
        EXPECT_EQ(x.task_cost, y.task_cost);
        EXPECT_EQ(x.feasible, y.feasible);
    }
}

} // namespace

TEST(WaypointGrid, FromRobotsIsTheGridOfTheirMaps) {
    // Random maps with thin walls, teams of 1-4 robots (line of sight for some), both
    // connectivities: the grid built robot by robot is the grid of the full maps, and the
    // masks are the maps' navigable sets and actuation spaces.
    std::mt19937 rng(23);
    int compared = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const int rows = 8 + static_cast<int>(rng() % 20);
        const int cols = 8 + static_cast<int>(rng() % 20);
        std::vector<std::string> lines(rows, std::string(cols, '.'));
        for (int k = 0; k < rows * cols / 12; ++k) {
            lines[rng() % rows][rng() % cols] = '#';
        }
        const auto m = actmap::test::text_map(lines);
        const int connectivity = trial % 2 == 0 ? 8 : 4;
        const int spacing = 1 + static_cast<int>(rng() % 4);
        std::vector<RobotModel> team;
        const std::size_t size = 1 + trial % 4;
        for (int r = 0; r < rows && team.size() < size; ++r) {
            for (int c = 0; c < cols && team.size() < size; ++c) {
                if (m.view().occupied(r, c) || rng() % 7 != 0) {
                    continue;
                }
                RobotModel model =
                    robot("r" + std::to_string(team.size()), 0, r, c, static_cast<int>(rng() % 6));
                model.line_of_sight = rng() % 2 == 0;
                team.push_back(model);
            }
        }
        if (team.empty()) {
            continue;
        }
        const auto maps = compute_actuation_maps(m.view(), team, connectivity);
        std::vector<const ActuationMap*> ptrs;
        for (const auto& am : maps) {
            ptrs.push_back(&am);
        }
        std::vector<ActuationMasks> masks;
        WaypointGridTimes times;
        const auto built =
            build_waypoint_grid_of_robots(m.view(), team, spacing, connectivity, &masks, &times);
        expect_same_grid(built, build_waypoint_grid(m.view(), ptrs, spacing));
        ASSERT_EQ(masks.size(), maps.size());
        for (std::size_t i = 0; i < maps.size(); ++i) {
            EXPECT_EQ(masks[i].navigable, maps[i].navigable());
            EXPECT_EQ(masks[i].actuation, maps[i].actuation());
        }
        EXPECT_GE(times.map_seconds, 0.0);
        EXPECT_GE(times.cell_seconds, 0.0);
        ++compared;
    }
    EXPECT_GT(compared, 40);
}

TEST(WaypointGrid, FromRobotsErrors) {
    const auto room = actmap::test::room9();
    // The grid's own checks come before any map: a bad spacing wins over a bad robot.
    EXPECT_THROW(build_waypoint_grid_of_robots(room.view(), {robot("r1", 50, 4, 4)}, 0),
                 actmap::GridError);
    EXPECT_THROW(build_waypoint_grid_of_robots(room.view(), {robot("r1", 50, 4, 4)}, 3),
                 actmap::RobotError);
    EXPECT_THROW(
        build_waypoint_grid_of_robots(room.view(), {robot("a", 1, 4, 4), robot("A", 1, 4, 4)}, 3),
        actmap::RobotError);
    EXPECT_THROW(build_waypoint_grid_of_robots(room.view(), {robot("r1", 1, 0, 0)}, 3),
                 actmap::RobotError); // the start on the wall
    EXPECT_NO_THROW(build_waypoint_grid_of_robots(room.view(), {}, 3));
}

TEST(WaypointGrid, KnownMasksGiveTheGridOfMapsComputedAfresh) {
    // A replan's case: the masks of an earlier build, the robots moved to other pixels of their
    // navigable sets. With the masks as known, each robot skips its map; the grid (every
    // robot's cells, edges, reach, costs) and the masks are those computed afresh. Masks that
    // do not hold the start (another robot's, an empty set) are ignored: computed.
    std::mt19937 rng(41);
    int compared = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const int rows = 8 + static_cast<int>(rng() % 20);
        const int cols = 8 + static_cast<int>(rng() % 20);
        std::vector<std::string> lines(rows, std::string(cols, '.'));
        for (int k = 0; k < rows * cols / 10; ++k) {
            lines[rng() % rows][rng() % cols] = '#';
        }
        const auto m = actmap::test::text_map(lines);
        const int connectivity = trial % 2 == 0 ? 8 : 4;
        const int spacing = 1 + static_cast<int>(rng() % 4);
        std::vector<RobotModel> team;
        const std::size_t size = 1 + trial % 4;
        for (int r = 0; r < rows && team.size() < size; ++r) {
            for (int c = 0; c < cols && team.size() < size; ++c) {
                if (m.view().occupied(r, c) || rng() % 7 != 0) {
                    continue;
                }
                RobotModel model = robot("r" + std::to_string(team.size()), trial % 3 == 0 ? 1 : 0,
                                         r, c, static_cast<int>(rng() % 6));
                model.line_of_sight = rng() % 2 == 0;
                team.push_back(model);
            }
        }
        std::vector<ActuationMasks> masks;
        try {
            build_waypoint_grid_of_robots(m.view(), team, spacing, connectivity, &masks);
        } catch (const actmap::InputError&) {
            continue; // a start outside C_free of a robot with a body: no map to reuse
        }
        if (team.empty()) {
            continue;
        }
        std::vector<RobotModel> moved = team;
        for (std::size_t i = 0; i < moved.size(); ++i) {
            std::vector<int> pixels;
            for (int p = 0; p < rows * cols; ++p) {
                if (masks[i].navigable[static_cast<std::size_t>(p)] != 0) {
                    pixels.push_back(p);
                }
            }
            const int p = pixels[rng() % pixels.size()];
            moved[i].start_row = p / cols;
            moved[i].start_col = p % cols;
        }
        std::vector<const ActuationMasks*> known;
        for (const auto& k : masks) {
            known.push_back(&k);
        }
        const ActuationMasks empty{std::vector<std::uint8_t>(masks[0].navigable.size(), 0),
                                   std::vector<std::uint8_t>(masks[0].actuation.size(), 0)};
        std::vector<const ActuationMasks*> partly = known;
        partly[0] = trial % 2 == 0 ? &empty : nullptr;
        std::vector<ActuationMasks> afresh_masks;
        const auto afresh =
            build_waypoint_grid_of_robots(m.view(), moved, spacing, connectivity, &afresh_masks);
        for (const auto* given : {&known, &partly}) {
            std::vector<ActuationMasks> reused_masks;
            const auto reused =
                build_waypoint_grid_of_robots(m.view(), moved, spacing, connectivity, &reused_masks,
                                              nullptr, nullptr, {}, *given);
            expect_same_grid(reused, afresh);
            ASSERT_EQ(reused_masks.size(), afresh_masks.size());
            for (std::size_t i = 0; i < afresh_masks.size(); ++i) {
                EXPECT_EQ(reused_masks[i].navigable, afresh_masks[i].navigable);
                EXPECT_EQ(reused_masks[i].actuation, afresh_masks[i].actuation);
            }
        }
        std::vector<const ActuationMasks*> wrong_count = known;
        wrong_count.push_back(nullptr);
        EXPECT_THROW(build_waypoint_grid_of_robots(m.view(), moved, spacing, connectivity, nullptr,
                                                   nullptr, nullptr, {}, wrong_count),
                     actmap::GridError);
        ++compared;
    }
    EXPECT_GT(compared, 30);
}
