#include "actmap/actuation/actuation_map.hpp"

#include "actmap/errors.hpp"
#include "test_maps.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace actmap::actuation;
using actmap::RobotError;

namespace {

using actmap::test::robot;

template <typename T> int at(const std::vector<T>& v, int cols, int r, int c) {
    return static_cast<int>(v[static_cast<std::size_t>(r) * cols + c]);
}

template <typename F> void expect_robot_error(F&& f, std::initializer_list<std::string> parts) {
    try {
        f();
        FAIL() << "no RobotError thrown";
    } catch (const RobotError& e) {
        for (const auto& part : parts) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
                << "'" << e.what() << "' does not mention '" << part << "'";
        }
    }
}

} // namespace

TEST(ActuationMap, RoomWithEightConnectivity) {
    const auto room = actmap::test::room9();
    const auto am = compute_actuation_map(room.view(), robot("r1", 1, 4, 4));
    EXPECT_EQ(am.navigable_count(), 25u);
    // 8-connected BFS distance in the 5 x 5 navigable square is the Chebyshev distance.
    EXPECT_EQ(at(am.distance(), 9, 4, 4), 0);
    EXPECT_EQ(at(am.distance(), 9, 2, 2), 2);
    EXPECT_EQ(at(am.distance(), 9, 6, 5), 2);
    EXPECT_EQ(at(am.distance(), 9, 1, 4), -1);
    // A = L plus the 1-pixel ring around it without its four corners (sqrt(2) > 1).
    EXPECT_EQ(am.actuation_count(), 25u + 20u);
    EXPECT_EQ(at(am.cost(), 9, 4, 4), 1);
    EXPECT_EQ(at(am.cost(), 9, 1, 4), 3); // 1 + distance of (2, 4)
    EXPECT_EQ(at(am.cost(), 9, 1, 2), 3); // 1 + distance of (2, 2)
    EXPECT_EQ(at(am.cost(), 9, 1, 1), -1);
    EXPECT_EQ(at(am.cost(), 9, 0, 4), -1); // the wall is 2 px from L
}

TEST(ActuationMap, RoomWithFourConnectivityAndLongerReach) {
    const auto room = actmap::test::room9();
    const auto am = compute_actuation_map(room.view(), robot("r1", 1, 4, 4, 2), 4);
    EXPECT_EQ(at(am.distance(), 9, 2, 2), 4); // Manhattan
    EXPECT_EQ(at(am.distance(), 9, 2, 4), 2);
    // Reach 2: the corner (1, 1) is sqrt(2) from (2, 2); cheapest actuator within 2 of it is
    // (2, 2) (distance 4), (3, 1)? not navigable; (2, 3) is sqrt(5) > 2 away.
    EXPECT_EQ(at(am.cost(), 9, 1, 1), 5);
    // The wall pixel (0, 4) is 2 px from (2, 4): 1 + 2.
    EXPECT_EQ(at(am.cost(), 9, 0, 4), 3);
    // The corner (0, 0) is sqrt(8) from the nearest navigable pixel: not actuated.
    EXPECT_EQ(at(am.cost(), 9, 0, 0), -1);
}

TEST(ActuationMap, DoorwayNarrowerThanTheRobot) {
    const auto map = actmap::test::doorway();
    const auto small = compute_actuation_map(map.view(), robot("small", 0, 4, 3));
    const auto big = compute_actuation_map(map.view(), robot("big", 1, 4, 3));
    const int cols = 15;
    // The radius-0 robot passes the doorway: both rooms (2 x 42 pixels) plus the door.
    EXPECT_EQ(small.navigable_count(), 85u);
    EXPECT_EQ(at(small.distance(), cols, 4, 8), 5);
    // The radius-1 robot cannot stand in the doorway (walls 1 px above and below it).
    EXPECT_EQ(at(big.free(), cols, 4, 7), 0);
    EXPECT_EQ(at(big.distance(), cols, 4, 10), -1);
    // Rows 2..6 x cols 2..5 of the left room, plus (4, 6) whose 4-neighbours are all free.
    EXPECT_EQ(big.navigable_count(), 21u);
    // It reaches through the doorway to (4, 7) from (4, 6), 3 steps from its start, but not
    // beyond: (4, 8) is 2 px from the nearest navigable pixel.
    EXPECT_EQ(at(big.free(), cols, 4, 6), 1);
    EXPECT_EQ(at(big.cost(), cols, 4, 7), 4);
    EXPECT_EQ(at(big.cost(), cols, 4, 8), -1);
    // Nested: the bigger robot's navigable set lies inside the smaller one's.
    for (std::size_t i = 0; i < big.navigable().size(); ++i) {
        EXPECT_LE(big.navigable()[i], small.navigable()[i]);
    }
}

TEST(ActuationMap, FourVersusEightConnectivity) {
    // Free pixels that touch only diagonally.
    const auto m = actmap::test::text_map({"####", "#.##", "##.#", "####"});
    const auto eight = compute_actuation_map(m.view(), robot("r", 0, 1, 1), 8);
    const auto four = compute_actuation_map(m.view(), robot("r", 0, 1, 1), 4);
    EXPECT_EQ(eight.navigable_count(), 2u);
    EXPECT_EQ(at(eight.distance(), 4, 2, 2), 1);
    EXPECT_EQ(four.navigable_count(), 1u);
    EXPECT_EQ(at(four.distance(), 4, 2, 2), -1);
    // Radius-0 actuation covers exactly the navigable pixels.
    EXPECT_EQ(four.actuation_count(), 1u);
}

TEST(ActuationMap, BadRobotsNameThemselves) {
    const auto room = actmap::test::room9();
    expect_robot_error([&] { compute_actuation_map(room.view(), robot("neg", -1, 4, 4)); },
                       {"robot 'neg'", "radius"});
    expect_robot_error([&] { compute_actuation_map(room.view(), robot("huge", 5, 4, 4)); },
                       {"robot 'huge'", "larger than"});
    expect_robot_error([&] { compute_actuation_map(room.view(), robot("out", 1, 9, 4)); },
                       {"robot 'out'", "outside the 9 x 9 image"});
    expect_robot_error([&] { compute_actuation_map(room.view(), robot("wall", 1, 0, 4)); },
                       {"robot 'wall'", "obstacle"});
    expect_robot_error([&] { compute_actuation_map(room.view(), robot("tight", 2, 1, 4)); },
                       {"robot 'tight'", "C_free"});
    expect_robot_error([&] { compute_actuation_map(room.view(), robot("fat", 4, 4, 4)); },
                       {"robot 'fat'", "C_free"});
    expect_robot_error([&] { compute_actuation_map(room.view(), robot("act", 1, 4, 4, -3)); },
                       {"robot 'act'", "actuation radius"});
    expect_robot_error([&] { compute_actuation_map(room.view(), robot("c6", 1, 4, 4), 6); },
                       {"robot 'c6'", "connectivity"});
}

TEST(ActuationMaps, ParallelMatchesSequentialAndCarriesErrors) {
    const auto map = actmap::test::doorway();
    const std::vector<RobotModel> robots = {robot("a", 0, 4, 3), robot("b", 1, 4, 3),
                                            robot("c", 1, 4, 11, 3), robot("d", 0, 4, 12)};
    const auto maps = compute_actuation_maps(map.view(), robots);
    ASSERT_EQ(maps.size(), robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) {
        const auto one = compute_actuation_map(map.view(), robots[i]);
        EXPECT_EQ(maps[i].robot().name, robots[i].name);
        EXPECT_EQ(maps[i].cost(), one.cost());
        EXPECT_EQ(maps[i].distance(), one.distance());
        // The robots share one distance transform: C_free must still be each robot's own.
        EXPECT_EQ(maps[i].free(), one.free());
        EXPECT_EQ(maps[i].navigable(), one.navigable());
        EXPECT_EQ(maps[i].actuation(), one.actuation());
    }
    auto bad = robots;
    bad[2] = robot("stuck", 1, 4, 7);
    expect_robot_error([&] { compute_actuation_maps(map.view(), bad); }, {"robot 'stuck'"});
    auto twice = robots;
    twice[3].name = "a";
    expect_robot_error([&] { compute_actuation_maps(map.view(), twice); },
                       {"robot 'a'", "duplicate"});
}
