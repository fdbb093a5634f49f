#pragma once
/// \file
/// The timed, collision-free schedule of a team (the execution layer's hot part).
///
/// Each robot drives through its stands in a fixed order (the validated plan's stops, never
/// changed here), stopping `dwell` seconds at each (its actuations), on the pixels it may stand
/// on (its navigable set L), 8-connected, at its speed. The planner times the whole team so
/// that no two robots ever overlap: at every instant the distance between two centres is at
/// least the sum of their radii.
///
/// Method: prioritised planning with safe-interval path planning (SIPP, Phillips & Likhachev
/// 2011). Robots are planned one after another; each treats the robots planned before it as
/// moving obstacles known for all time (parked for ever after their last knot) and finds, leg
/// by leg, the earliest arrival at its next stand with A* over (pixel, safe interval) states,
/// so it waits or detours as needed. A pixel is safe for robot i at time t when every earlier
/// robot j's centre lies at least r_i + r_j + sqrt(2)/2 px away: during a move between two
/// neighbouring pixels the centre stays within sqrt(2)/2 px of one of them, and a move is only
/// made while both are safe, so the continuous motion keeps the clearance, not only its knots.
/// A robot parks at its last stand when that is safe for ever; otherwise it actuates there and
/// drives on to the nearest (in time) pixel that is (the timeline's knots after the last
/// arrival's dwell). Before any search the planner looks at the stands alone: a robot whose
/// last stand lies next to a stand of another would block it for ever once parked, so the
/// first priority order is the one with fewest such pairs (closest to longest route first),
/// and in the first variant only the robots that would still park on a later robot's stand
/// drive back to their start (starts never overlap). When a leg has no solution, other orders
/// are tried, then three variants of all of them: every robot parks at its last stand; robots
/// also avoid the starts of robots planned after them; every robot drives back to its start to
/// park when done. A robot's timeline depends only on the robots before it, so orders sharing
/// a prefix re-plan only from where they differ. The result says which order worked, or why
/// none did. The search is complete for each leg within its limits, so it never loops.

#include "actmap/execution/timeline.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace actmap::execution {

/// One robot as the schedule planner sees it (pixel units, seconds).
struct ExecutionRobot {
    std::string name;                     ///< for messages
    const std::uint8_t* navigable = nullptr; ///< rows * cols bytes, non-zero = may stand there
    std::int32_t start = 0;               ///< start pixel id (must be navigable)
    std::vector<std::int32_t> stands;     ///< pixel ids to stop at, in order (navigable)
    std::vector<double> dwell;            ///< seconds at each stand (> 0), one per stand
    double radius = 0.0;                  ///< body radius in pixels (exact, not rounded)
    double speed = 1.0;                   ///< pixels per second (> 0)
};

/// Limits of the planner.
struct ScheduleOptions {
    double time_limit = 60.0;      ///< seconds for the whole schedule, all orders together
    int max_orders = 8;            ///< priority orders tried at most (each in four variants)
    std::size_t max_expansions = 0; ///< per leg; 0 = 4 x the pixels of the map
};

/// What the planner produced. When `ok`, `timelines[i]` is robot i's motion (input order).
struct ScheduleResult {
    bool ok = false;
    std::string reason;              ///< why no schedule was found (empty when ok)
    std::vector<Timeline> timelines; ///< input order
    std::vector<int> priority;       ///< the order that worked (robot indices, first = highest)
    int orders_tried = 0;            ///< priority orders (with variants) attempted
    std::size_t expansions = 0;      ///< SIPP states expanded, all attempts
    double seconds = 0.0;            ///< wall time
};

/// Plans the team's schedule on a rows x cols grid. Throws InputError for malformed input
/// (sizes, a non-navigable start or stand, non-positive speed or dwell, negative radius); an
/// infeasible team is a normal result (ok = false with the reason).
ScheduleResult plan_schedule(int rows, int cols, const std::vector<ExecutionRobot>& robots,
                             const ScheduleOptions& options = {});

} // namespace actmap::execution
