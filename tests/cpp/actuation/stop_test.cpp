// Stopping the geometry: a stop flag raised before or while one actuation map (or several, or
// the waypoint grid from robots) is computed ends it with GeometryStopped; an unraised flag
// changes nothing. Bounded tests (they fail on a run that ignores the flag), not speed tests.

#include "actmap/actuation/actuation_map.hpp"
#include "actmap/actuation/line_of_sight.hpp"
#include "actmap/actuation/morphology.hpp"
#include "actmap/actuation/waypoint_grid.hpp"
#include "test_maps.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

using namespace actmap::actuation;
using actmap::test::robot;

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t) {
    return std::chrono::duration<double>(clock_type::now() - t).count();
}

/// A square map with an outer wall and single-pixel pillars every 7 px: line of sight has
/// many shadows to sweep, so one map with a long reach takes seconds.
actmap::test::TextMap pillars(int size) {
    actmap::test::TextMap m;
    m.rows = m.cols = size;
    m.cells.assign(static_cast<std::size_t>(size) * size, 0);
    for (int r = 0; r < size; ++r) {
        for (int c = 0; c < size; ++c) {
            const bool wall = r < 2 || c < 2 || r >= size - 2 || c >= size - 2;
            const bool pillar = r % 7 == 3 && c % 7 == 3;
            m.cells[static_cast<std::size_t>(r) * size + c] = wall || pillar ? 1 : 0;
        }
    }
    return m;
}

RobotModel seer(int reach) {
    RobotModel r = robot("uv", 1, 5, 5, reach);
    r.line_of_sight = true;
    return r;
}

} // namespace

TEST(GeometryStop, RaisedBeforeEveryPassThrows) {
    const auto m = actmap::test::room9();
    std::atomic<bool> stop{true};
    EXPECT_THROW(squared_distance_to_obstacles(m.view(), &stop), GeometryStopped);
    const std::vector<std::int32_t> values(m.cells.size(), 0);
    EXPECT_THROW(disk_min_filter(values.data(), m.rows, m.cols, 2, &stop), GeometryStopped);
    std::vector<std::int32_t> distance(m.cells.size(), -1);
    distance[4 * 9 + 4] = 0;
    EXPECT_THROW(line_of_sight_min_filter(m.view(), distance, 3, false, &stop), GeometryStopped);
    EXPECT_THROW(compute_actuation_map(m.view(), robot("r1", 1, 4, 4), 8, {}, &stop),
                 GeometryStopped);
    EXPECT_THROW(
        compute_actuation_maps(m.view(), {robot("a", 1, 4, 4), robot("b", 1, 3, 3)}, 8, {}, &stop),
        GeometryStopped);
    EXPECT_THROW(build_waypoint_grid_of_robots(m.view(), {robot("a", 1, 4, 4)}, 3, 8, nullptr,
                                               nullptr, &stop),
                 GeometryStopped);
    // A GeometryStopped is a PlanningError (what the bindings raise for a stop).
    EXPECT_THROW(compute_actuation_map(m.view(), robot("r1", 1, 4, 4), 8, {}, &stop),
                 actmap::PlanningError);
}

TEST(GeometryStop, UnraisedFlagChangesNothing) {
    const auto m = actmap::test::doorway();
    std::atomic<bool> stop{false};
    RobotModel r = robot("r1", 1, 2, 2, 4);
    r.line_of_sight = true;
    const ActuationMap plain = compute_actuation_map(m.view(), r);
    const ActuationMap polled = compute_actuation_map(m.view(), r, 8, {}, &stop);
    EXPECT_EQ(plain.cost(), polled.cost());
    EXPECT_EQ(plain.navigable(), polled.navigable());
    EXPECT_EQ(plain.actuation(), polled.actuation());
}

TEST(GeometryStop, RaisedWhileOneLargeMapRuns) {
    // One robot, one map: before the flag reached its passes a stop was seen only between
    // robots, i.e. after this map. Raised 100 ms in, it must end the map itself.
    const auto m = pillars(2500);
    std::atomic<bool> stop{false};
    std::thread raiser([&stop] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        stop = true;
    });
    const auto t0 = clock_type::now();
    bool stopped = false;
    try {
        (void)compute_actuation_map(m.view(), seer(60), 8, {}, &stop);
    } catch (const GeometryStopped&) {
        stopped = true;
    }
    raiser.join();
    const double seconds = seconds_since(t0);
    EXPECT_TRUE(stopped) << "the map finished in " << seconds << " s without seeing the stop";
    EXPECT_LT(seconds, 10.0); // bounded, not a speed test
}

TEST(GeometryStop, RaisedWhileTheGridOfOneRobotRuns) {
    const auto m = pillars(2500);
    std::atomic<bool> stop{false};
    std::thread raiser([&stop] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        stop = true;
    });
    EXPECT_THROW(
        build_waypoint_grid_of_robots(m.view(), {seer(60)}, 20, 8, nullptr, nullptr, &stop),
        GeometryStopped);
    raiser.join();
}
