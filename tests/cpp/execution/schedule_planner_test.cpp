#include "actmap/errors.hpp"
#include "actmap/execution/schedule_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using actmap::execution::ExecutionRobot;
using actmap::execution::plan_schedule;
using actmap::execution::ScheduleResult;
using actmap::execution::Timeline;

namespace {

// A grid drawn with '.' (navigable) and '#' (not).
struct Grid {
    explicit Grid(const std::vector<std::string>& lines)
        : rows(static_cast<int>(lines.size())), cols(static_cast<int>(lines[0].size())) {
        for (const auto& line : lines) {
            for (const char ch : line) {
                mask.push_back(ch == '.' ? 1 : 0);
            }
        }
    }
    std::int32_t id(int r, int c) const { return r * cols + c; }
    int rows;
    int cols;
    std::vector<std::uint8_t> mask;
};

ExecutionRobot robot(const Grid& g, const std::string& name, std::int32_t start,
                     std::vector<std::int32_t> stands, double radius = 1.0, double speed = 1.0) {
    ExecutionRobot r;
    r.name = name;
    r.navigable = g.mask.data();
    r.start = start;
    r.dwell.assign(stands.size(), 2.0);
    r.stands = std::move(stands);
    r.radius = radius;
    r.speed = speed;
    return r;
}

// The centre of a timeline at time t (linear between knots, parked after the last).
std::pair<double, double> position(const Timeline& tl, int cols, double t) {
    const auto& k = tl.knots;
    auto at = [&](std::size_t i) {
        return std::make_pair(double(k[i].pixel / cols), double(k[i].pixel % cols));
    };
    if (t >= k.back().time) {
        return at(k.size() - 1);
    }
    for (std::size_t i = 0; i + 1 < k.size(); ++i) {
        if (t <= k[i + 1].time) {
            const double span = k[i + 1].time - k[i].time;
            const double s = span > 0 ? (t - k[i].time) / span : 1.0;
            const auto a = at(i), b = at(i + 1);
            return {a.first + (b.first - a.first) * s, a.second + (b.second - a.second) * s};
        }
    }
    return at(k.size() - 1);
}

// An independent check of a schedule: sampled clearance, stands and dwell, speed, mask.
void expect_valid(const Grid& g, const std::vector<ExecutionRobot>& robots,
                  const ScheduleResult& result) {
    ASSERT_TRUE(result.ok) << result.reason;
    ASSERT_EQ(result.timelines.size(), robots.size());
    double end = 0.0;
    for (std::size_t i = 0; i < robots.size(); ++i) {
        const Timeline& tl = result.timelines[i];
        const ExecutionRobot& r = robots[i];
        ASSERT_FALSE(tl.knots.empty());
        EXPECT_EQ(tl.knots.front().pixel, r.start);
        EXPECT_EQ(tl.knots.front().time, 0.0);
        ASSERT_EQ(tl.arrivals.size(), r.stands.size());
        for (std::size_t s = 0; s < r.stands.size(); ++s) {
            const auto a = static_cast<std::size_t>(tl.arrivals[s]);
            ASSERT_LT(a + 1, tl.knots.size());
            EXPECT_EQ(tl.knots[a].pixel, r.stands[s]);
            EXPECT_EQ(tl.knots[a + 1].pixel, r.stands[s]);
            EXPECT_NEAR(tl.knots[a + 1].time - tl.knots[a].time, r.dwell[s], 1e-9);
            if (s > 0) {
                EXPECT_GT(a, static_cast<std::size_t>(tl.arrivals[s - 1]));
            }
        }
        for (std::size_t k = 0; k + 1 < tl.knots.size(); ++k) {
            const auto& a = tl.knots[k];
            const auto& b = tl.knots[k + 1];
            ASSERT_GE(b.time, a.time);
            const double dist = std::hypot(b.pixel / g.cols - a.pixel / g.cols,
                                           b.pixel % g.cols - a.pixel % g.cols);
            EXPECT_LE(dist, r.speed * (b.time - a.time) + 1e-9) << "too fast";
            // Every pixel of a straight run is navigable.
            const int n = static_cast<int>(std::max(std::abs(b.pixel / g.cols - a.pixel / g.cols),
                                                    std::abs(b.pixel % g.cols - a.pixel % g.cols)));
            for (int j = 0; j <= n; ++j) {
                const double s = n ? double(j) / n : 0.0;
                const int row = static_cast<int>(
                    std::lround(a.pixel / g.cols + (b.pixel / g.cols - a.pixel / g.cols) * s));
                const int col = static_cast<int>(
                    std::lround(a.pixel % g.cols + (b.pixel % g.cols - a.pixel % g.cols) * s));
                EXPECT_TRUE(g.mask[static_cast<std::size_t>(g.id(row, col))]) << row << "," << col;
            }
        }
        end = std::max(end, tl.knots.back().time);
    }
    for (double t = 0.0; t <= end + 1.0; t += 0.01) {
        for (std::size_t i = 0; i < robots.size(); ++i) {
            for (std::size_t j = i + 1; j < robots.size(); ++j) {
                const auto p = position(result.timelines[i], g.cols, t);
                const auto q = position(result.timelines[j], g.cols, t);
                EXPECT_GE(std::hypot(p.first - q.first, p.second - q.second) + 1e-9,
                          robots[i].radius + robots[j].radius)
                    << "overlap of " << robots[i].name << " and " << robots[j].name
                    << " at t=" << t;
            }
        }
    }
}

// A corridor (row 4) with a dead-end bay going up at col 24.
const std::vector<std::string> kBay = {
    "########################.###############", "########################.###############",
    "########################.###############", "########################.###############",
    "........................................", "########################################",
};

} // namespace

TEST(SchedulePlanner, HeadOnInACorridorOneRobotStepsIntoTheBay) {
    const Grid g(kBay);
    const std::vector<ExecutionRobot> robots = {
        robot(g, "a", g.id(4, 2), {g.id(4, 38)}),
        robot(g, "b", g.id(4, 30), {g.id(4, 6)}),
    };
    const ScheduleResult result = plan_schedule(g.rows, g.cols, robots);
    expect_valid(g, robots, result);
    // Someone left the corridor row: a detour, not only waits.
    bool detour = false;
    for (const auto& tl : result.timelines) {
        for (const auto& k : tl.knots) {
            detour |= k.pixel / g.cols < 4;
        }
    }
    EXPECT_TRUE(detour);
}

TEST(SchedulePlanner, RobotsOfUnequalSizeKeepTheSumOfTheirRadiiApart) {
    // a (radius 3) dwells long in the middle of an open room while b (radius 1.5) crosses the
    // room through that spot, and the other way round. A separation of max(r_a, r_b) = 3 (plus
    // the planner's margin) would let the shortest detour pass 4 px from a's centre; the check
    // asks for r_a + r_b = 4.5.
    const Grid g(std::vector<std::string>(21, std::string(21, '.')));
    for (const bool big_rests : {true, false}) {
        std::vector<ExecutionRobot> robots = {
            robot(g, "a", g.id(10, 10), {g.id(10, 10)}, big_rests ? 3.0 : 1.5),
            robot(g, "b", g.id(10, 1), {g.id(10, 19)}, big_rests ? 1.5 : 3.0),
        };
        robots[0].dwell = {200.0};
        const ScheduleResult result = plan_schedule(g.rows, g.cols, robots);
        expect_valid(g, robots, result);
    }
}

TEST(SchedulePlanner, ARobotParkedInTheCorridorGoesLast) {
    // a ends in the middle of the corridor; b must pass it first, so b gets the priority.
    const Grid g({"..............................", "##############################"});
    const std::vector<ExecutionRobot> robots = {
        robot(g, "a", g.id(0, 2), {g.id(0, 15)}, 1.0),
        robot(g, "b", g.id(0, 6), {g.id(0, 28)}, 1.0, 0.5),
    };
    const ScheduleResult result = plan_schedule(g.rows, g.cols, robots);
    expect_valid(g, robots, result);
    EXPECT_EQ(result.priority.front(), 1);
}

TEST(SchedulePlanner, ASwapInAOnePixelCorridorIsReportedNotLooped) {
    const Grid g({"....................", "####################"});
    const std::vector<ExecutionRobot> robots = {
        robot(g, "a", g.id(0, 1), {g.id(0, 18)}),
        robot(g, "b", g.id(0, 18 - 10), {g.id(0, 1)}),
    };
    const ScheduleResult result = plan_schedule(g.rows, g.cols, robots);
    EXPECT_FALSE(result.ok);
    EXPECT_NE(result.reason.find("robot '"), std::string::npos) << result.reason;
    EXPECT_GE(result.orders_tried, 2);
}

TEST(SchedulePlanner, ARobotWithoutStandsGetsOutOfTheWay) {
    // b has nothing to do and stands on a's straight way: planned last, it steps aside, and a
    // drives as if b were not there (it used to fail: "stays at its start, which an earlier
    // robot's path crosses", or make a go round).
    const Grid g({"..........", "..........", "..........", "..........", ".........."});
    const std::vector<ExecutionRobot> robots = {
        robot(g, "b", g.id(0, 5), {}, 1.0),
        robot(g, "a", g.id(0, 0), {g.id(0, 9)}, 1.0),
    };
    const ScheduleResult result = plan_schedule(g.rows, g.cols, robots);
    expect_valid(g, robots, result);
    EXPECT_EQ(result.priority, (std::vector<int>{1, 0}));
    const ScheduleResult alone = plan_schedule(g.rows, g.cols, {robots[1]});
    ASSERT_TRUE(alone.ok);
    ASSERT_EQ(result.timelines[1].knots.size(), alone.timelines[0].knots.size());
    for (std::size_t k = 0; k < alone.timelines[0].knots.size(); ++k) {
        EXPECT_EQ(result.timelines[1].knots[k].pixel, alone.timelines[0].knots[k].pixel);
        EXPECT_EQ(result.timelines[1].knots[k].time, alone.timelines[0].knots[k].time);
    }
    EXPECT_NE(result.timelines[0].knots.back().pixel, g.id(0, 5)) << "b did not move";
}

TEST(SchedulePlanner, ARobotEndsAtItsFinish) {
    const Grid g({"..........", "..........", ".........."});
    auto a = robot(g, "a", g.id(1, 0), {g.id(1, 9)});
    a.finish = g.id(2, 2);
    const ScheduleResult result = plan_schedule(g.rows, g.cols, {a});
    expect_valid(g, {a}, result);
    const auto& last = result.timelines[0].knots.back();
    EXPECT_EQ(last.pixel, g.id(2, 2));
    // 9 px there and 7 px (one diagonal: 6 + sqrt 2) back at 1 px/s, 2 s of dwell.
    EXPECT_NEAR(last.time, 9.0 + 2.0 + 6.0 + std::sqrt(2.0), 1e-9);
}

TEST(SchedulePlanner, FourConnectedMotionTakesOnlyAxisSteps) {
    const Grid g({"..........", "..........", "..........", "..........", ".........."});
    const auto a = robot(g, "a", g.id(0, 0), {g.id(4, 9)});
    actmap::execution::ScheduleOptions options;
    options.connectivity = 4;
    const ScheduleResult result = plan_schedule(g.rows, g.cols, {a}, options);
    expect_valid(g, {a}, result);
    const auto& k = result.timelines[0].knots;
    for (std::size_t i = 0; i + 1 < k.size(); ++i) {
        const bool rows = k[i].pixel / g.cols != k[i + 1].pixel / g.cols;
        const bool cols = k[i].pixel % g.cols != k[i + 1].pixel % g.cols;
        EXPECT_FALSE(rows && cols) << "a diagonal step at knot " << i;
    }
    EXPECT_NEAR(k[result.timelines[0].arrivals[0]].time, 13.0, 1e-9); // 4 + 9 axis steps
    options.connectivity = 6;
    EXPECT_THROW(plan_schedule(g.rows, g.cols, {a}, options), actmap::InputError);
}

TEST(SchedulePlanner, BadInputIsATypedError) {
    const Grid g({".....", "##..."});
    auto r = robot(g, "a", g.id(0, 0), {g.id(1, 0)});
    EXPECT_THROW(plan_schedule(g.rows, g.cols, {r}), actmap::InputError);
    r = robot(g, "a", g.id(0, 0), {g.id(0, 4)});
    r.speed = 0.0;
    EXPECT_THROW(plan_schedule(g.rows, g.cols, {r}), actmap::InputError);
    r = robot(g, "a", g.id(0, 0), {g.id(0, 4)});
    r.dwell = {-1.0};
    EXPECT_THROW(plan_schedule(g.rows, g.cols, {r}), actmap::InputError);
    r.dwell = {0.0}; // a stop that takes no time is one (actuation_time 0)
    EXPECT_TRUE(plan_schedule(g.rows, g.cols, {r}).ok);
    r.finish = g.id(1, 0);
    EXPECT_THROW(plan_schedule(g.rows, g.cols, {r}), actmap::InputError);
}

TEST(SchedulePlanner, RobotsParkingOnEachOthersStandsAreSeenBeforeAnySearch) {
    // a ends on (2, 30), next to b's first stand; b ends on (2, 11), next to a's first stand:
    // in every priority order the robot planned first would park on the other's stand. The
    // planner sees it from the stands alone and sends that robot home in its first attempt
    // instead of failing every order first.
    const Grid g(std::vector<std::string>(5, std::string(40, '.')));
    const std::vector<ExecutionRobot> robots = {
        robot(g, "a", g.id(0, 0), {g.id(2, 10), g.id(2, 30)}),
        robot(g, "b", g.id(4, 39), {g.id(2, 29), g.id(2, 11)}),
    };
    actmap::execution::ScheduleOptions options;
    options.polish_orders = 0; // the first attempt is the one that must work
    const ScheduleResult result = plan_schedule(g.rows, g.cols, robots, options);
    expect_valid(g, robots, result);
    EXPECT_EQ(result.orders_tried, 1);
    const Timeline& first = result.timelines[static_cast<std::size_t>(result.priority.front())];
    EXPECT_EQ(first.knots.back().pixel,
              robots[static_cast<std::size_t>(result.priority.front())].start);
}

TEST(SchedulePlanner, ARobotCutOffByARestingRobotIsRaisedAboveIt) {
    // A left room, a one-lane corridor (row 4, cols 12-27), a right room. a has the longer
    // route (first in the first order) and ends in the corridor; b works in the left room
    // first (long dwells), then needs the right room: by then a rests in its way for good.
    // The stands alone do not show it (a rests far from b's stands); the failed leg does,
    // and the next order raises b above a instead of trying unrelated orders.
    std::vector<std::string> lines(9, std::string(40, '.'));
    for (int r = 0; r < 9; ++r) {
        for (int c = 12; c < 28; ++c) {
            lines[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = r == 4 ? '.' : '#';
        }
    }
    const Grid g(lines);
    auto a = robot(g, "a", g.id(0, 0), {g.id(8, 39), g.id(0, 39), g.id(4, 20)}, 1.0);
    auto b = robot(g, "b", g.id(8, 0), {g.id(0, 8), g.id(8, 8), g.id(4, 35)}, 1.0);
    b.dwell = {40.0, 40.0, 2.0};
    const std::vector<ExecutionRobot> robots = {a, b};
    // One fixed order only, a first (b takes longer in seconds, so the planner's own order
    // would put b first and never meet the cut-off): the second attempt can only be the
    // repair (the fixed orders' fallbacks would be other variants, with a driving home).
    actmap::execution::ScheduleOptions options;
    options.max_orders = 1;
    options.first_order = {0, 1};
    options.polish_orders = 0;
    const ScheduleResult result = plan_schedule(g.rows, g.cols, robots, options);
    expect_valid(g, robots, result);
    EXPECT_EQ(result.orders_tried, 2);
    EXPECT_EQ(result.priority, (std::vector<int>{1, 0}));
    options.first_order = {0};
    EXPECT_THROW(plan_schedule(g.rows, g.cols, robots, options), actmap::InputError);
}

TEST(SchedulePlanner, ALongWaitOutgrowsTheFirstTimeWindow) {
    // Two rooms joined by a one-lane corridor (row 2, cols 8-21). a (planned first: the longer
    // route) stands in the corridor for 600 s, its actuation, then goes back; b must cross to
    // the left room. b's leg is far longer than its first time window (twice its travel +
    // 30 s), so the search must grow the window rather than report no way.
    std::vector<std::string> lines(5, std::string(30, '.'));
    for (int r = 0; r < 5; ++r) {
        for (int c = 8; c < 22; ++c) {
            lines[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = r == 2 ? '.' : '#';
        }
    }
    const Grid g(lines);
    auto a = robot(g, "a", g.id(2, 2), {g.id(2, 14), g.id(0, 2)}, 1.0);
    a.dwell = {600.0, 1.0};
    const auto b = robot(g, "b", g.id(2, 24), {g.id(2, 5)}, 1.0);
    const std::vector<ExecutionRobot> robots = {a, b};
    const ScheduleResult result = plan_schedule(g.rows, g.cols, robots);
    expect_valid(g, robots, result);
    EXPECT_EQ(result.priority, (std::vector<int>{0, 1}));
    const Timeline& tb = result.timelines[1];
    EXPECT_GT(tb.knots[static_cast<std::size_t>(tb.arrivals[0])].time, 600.0);
}

TEST(SchedulePlanner, AGoalTakenPastTheWindowsIsReachedByWaitingWhereTheRobotStands) {
    // An open 40 x 40 room. a starts on b's only stand and actuates there for 2,000 s, far
    // beyond b's first time windows (about 70, 290 and 1,150 s); then it drives off to (2, 2)
    // at 1 px/s, so the stand is free for b from about t = 2,002.7 s. Searching b's leg from
    // t = 0 floods every state of the room it reaches by then (6,361 expansions with every
    // window searched, 1,606 with the windows that cannot hold the goal skipped). b waits on
    // its start instead and leaves in time: a search over the last seconds, whose arrival is
    // within 1 % of the wait of the earliest possible one.
    const Grid g(std::vector<std::string>(40, std::string(40, '.')));
    auto a = robot(g, "a", g.id(20, 20), {g.id(20, 20), g.id(2, 2)}, 1.0);
    a.dwell = {2000.0, 1.0};
    const auto b = robot(g, "b", g.id(37, 37), {g.id(20, 20)}, 1.0);
    const std::vector<ExecutionRobot> robots = {a, b};
    actmap::execution::ScheduleOptions options;
    options.polish_orders = 0; // the expansions of the one search that works
    const ScheduleResult result = plan_schedule(g.rows, g.cols, robots, options);
    expect_valid(g, robots, result);
    EXPECT_EQ(result.priority, (std::vector<int>{0, 1}));
    const Timeline& tb = result.timelines[1];
    const double arrival = tb.knots[static_cast<std::size_t>(tb.arrivals[0])].time;
    EXPECT_GT(arrival, 2000.0);
    EXPECT_LT(arrival, 2002.7 + 1.0 + 0.01 * 2002.7);
    // b stood on its start until it left: its first knot after t = 0 is there.
    ASSERT_GE(tb.knots.size(), 2u);
    EXPECT_EQ(tb.knots[1].pixel, g.id(37, 37));
    EXPECT_GT(tb.knots[1].time, 1900.0);
    EXPECT_LT(result.expansions, 10u * 40u); // a few times the 24 px path, not the room
}

// Fixed paths (ExecutionRobot::fixed): kept exactly where they stand among the kept paths
// before them, planned again where they would collide, the others timed around them; a
// malformed one is a typed error.
TEST(SchedulePlanner, AFixedPathIsKeptWhereItStandsAndPlannedAgainWhereNot) {
    const Grid g(kBay);
    // a drives along the corridor row to column 38 at 1 px/s and dwells 2 s there.
    Timeline drive;
    drive.knots = {{g.id(4, 2), 0.0}, {g.id(4, 38), 36.0}, {g.id(4, 38), 38.0}};
    drive.arrivals = {1};
    auto a = robot(g, "a", g.id(4, 2), {g.id(4, 38)});
    a.fixed = drive;
    // b's fixed path drives head-on into a's along the same row: it cannot stand.
    Timeline head_on;
    head_on.knots = {{g.id(4, 30), 0.0}, {g.id(4, 6), 24.0}, {g.id(4, 6), 26.0}};
    head_on.arrivals = {1};
    auto b = robot(g, "b", g.id(4, 30), {g.id(4, 6)});
    b.fixed = head_on;
    const std::vector<ExecutionRobot> robots = {a, b};
    const ScheduleResult result = plan_schedule(g.rows, g.cols, robots);
    expect_valid(g, robots, result);
    ASSERT_EQ(result.kept.size(), 2U);
    EXPECT_TRUE(result.kept[0]);
    EXPECT_FALSE(result.kept[1]);
    ASSERT_EQ(result.timelines[0].knots.size(), drive.knots.size());
    for (std::size_t i = 0; i < drive.knots.size(); ++i) {
        EXPECT_EQ(result.timelines[0].knots[i].pixel, drive.knots[i].pixel);
        EXPECT_EQ(result.timelines[0].knots[i].time, drive.knots[i].time);
    }
    EXPECT_EQ(result.priority.front(), 0);

    // Malformed: not from the start, an arrival off its stand, a jump that is no straight run.
    auto bad = a;
    bad.fixed->knots.front().time = 1.0;
    EXPECT_THROW(plan_schedule(g.rows, g.cols, {bad}), actmap::InputError);
    bad = a;
    bad.fixed->arrivals = {0};
    EXPECT_THROW(plan_schedule(g.rows, g.cols, {bad}), actmap::InputError);
    bad = a;
    bad.fixed->knots[1].pixel = g.id(2, 20);
    bad.fixed->knots[2].pixel = g.id(2, 20);
    EXPECT_THROW(plan_schedule(g.rows, g.cols, {bad}), actmap::InputError);
}
