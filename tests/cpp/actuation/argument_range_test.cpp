// Integers at the edges of their range: the cell and disk arithmetic must refuse (typed error) or
// give the correct result, never overflow. Spacing 2147483647 used to crash the waypoint grid and
// 2147483600 to give an empty one.
#include "actmap/actuation/actuation_map.hpp"
#include "actmap/actuation/waypoint_grid.hpp"

#include "actmap/errors.hpp"
#include "test_maps.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace actmap::actuation;

using actmap::test::robot;

namespace {
constexpr int int_max = std::numeric_limits<int>::max();
constexpr int int_min = std::numeric_limits<int>::min();
} // namespace

TEST(ArgumentRange, SpacingThatWouldOverflowIsAGridError) {
    const auto room = actmap::test::room9(); // 81 px
    const auto am = compute_actuation_map(room.view(), robot("r1", 1, 4, 4));
    for (const int spacing : {int_max, int_max - 40, 2147483600, int_max - 81 + 1}) {
        try {
            (void)build_waypoint_grid(room.view(), {&am}, spacing);
            ADD_FAILURE() << "spacing " << spacing << " accepted";
        } catch (const actmap::GridError& e) {
            EXPECT_NE(std::string(e.what()).find(std::to_string(spacing)), std::string::npos)
                << e.what();
        }
    }
    EXPECT_THROW(WaypointGrid(int_max, 9, 9, {}, {}, {}, {}), actmap::GridError);
}

TEST(ArgumentRange, LargestAcceptedSpacingGivesOneCorrectCell) {
    const auto room = actmap::test::room9();
    const auto am = compute_actuation_map(room.view(), robot("r1", 1, 4, 4));
    // 81 + spacing < 2^31: one cell covering the map, its centre (4, 4) free, so one goal, and
    // eq. 9 gives ceil(AM / s) = 1 (AM(centre) = 1, the start).
    for (const int spacing : {int_max - 81, 1000, 10, 9}) {
        const auto grid = build_waypoint_grid(room.view(), {&am}, spacing);
        EXPECT_EQ(grid.cell_rows(), 1);
        EXPECT_EQ(grid.cell_cols(), 1);
        EXPECT_EQ(grid.cell_bounds(0), (std::array<int, 4>{0, 9, 0, 9}));
        ASSERT_EQ(grid.goals(), (std::vector<std::int32_t>{0}));
        EXPECT_EQ(grid.robots().at(0).estimated_cost, (std::vector<std::int32_t>{1}));
        EXPECT_EQ(grid.robots().at(0).task_cost, (std::vector<std::int32_t>{1}));
    }
}

TEST(ArgumentRange, ExtremeRadiiAndStartsAreRobotErrorsOrExact) {
    const auto room = actmap::test::room9();
    EXPECT_THROW(compute_actuation_map(room.view(), robot("r", int_max, 4, 4)), actmap::RobotError);
    EXPECT_THROW(compute_actuation_map(room.view(), robot("r", int_min, 4, 4)), actmap::RobotError);
    EXPECT_THROW(compute_actuation_map(room.view(), robot("r", 1, 4, 4, int_min)),
                 actmap::RobotError);
    for (const auto& [row, col] : {std::pair{int_max, 4}, std::pair{4, int_max},
                                   std::pair{int_min, 4}, std::pair{4, int_min}}) {
        EXPECT_THROW(compute_actuation_map(room.view(), robot("r", 1, row, col)),
                     actmap::RobotError);
    }
    // A reach beyond the image acts like one as wide as the image: every pixel is actuated, at
    // the cost of the one step from the start (every free pixel is within reach of it).
    const auto far = compute_actuation_map(room.view(), robot("r", 1, 4, 4, int_max));
    const auto wide = compute_actuation_map(room.view(), robot("r", 1, 4, 4, 18));
    EXPECT_EQ(far.actuation(), wide.actuation());
    EXPECT_EQ(far.cost(), wide.cost());
    EXPECT_EQ(far.actuation_count(), 81u);
}
