#pragma once
/// \file
/// The timed, collision-free schedule of a team (the execution layer's hot part).
///
/// Each robot drives through its stands in a fixed order (the validated plan's stops, never
/// changed here), stopping `dwell` seconds at each (its actuations), on the pixels it may stand
/// on (its navigable set L), 8- or 4-connected (ScheduleOptions::connectivity), at its speed,
/// and, when it has a finish, drives there after its last stand and ends there. The planner
/// times the whole team so that no two robots ever overlap: at every instant the distance
/// between two centres is at least the sum of their radii (a caller that wants a safety margin
/// passes body + clearance as the radius: then two robots keep r_i + r_j + c_i + c_j).
///
/// A robot without stands (and without a finish) never breaks a schedule: it comes last in
/// every priority order, so no one planned after it needs where it rests, and when a robot
/// planned before it crosses its start later, it leaves at once for the nearest place (in
/// time) where it can stay for good.
///
/// Method: prioritised planning with safe-interval path planning (SIPP, Phillips & Likhachev
/// 2011). Robots are planned one after another; each treats the robots planned before it as
/// moving obstacles known for all time (parked for ever after their last knot) and finds, leg
/// by leg, the earliest arrival at its next stand with A* over (pixel, safe interval) states,
/// so it waits or detours as needed. A pixel is safe for robot i at time t when every earlier
/// robot j's centre lies at least r_i + r_j + sqrt(2)/2 px away: during a move between two
/// neighbouring pixels the centre stays within sqrt(2)/2 px of one of them, and a move is only
/// made while both are safe, so the continuous motion keeps the clearance, not only its knots.
/// A robot parks at its last stand when no earlier robot crosses it afterwards; otherwise it
/// actuates there and drives on to the nearest (in time) pixel where it can stay for good.
///
/// What makes it fast at fleet scale (40 robots, 1700 x 1000 px, 7,000 stands: under a few
/// seconds):
/// - the robots planned so far live in one space-time index, each added once; a leg reads only
///   the traffic of its own time window (seconds to minutes of a schedule of hours), so the
///   work of a query does not grow with the fleet or the makespan; when the window's end cut
///   a wait or a stay short, the leg is searched again in a longer window, finally unbounded;
/// - the heuristic is the static distance to the stand: exact where a backward A* from the
///   stand has been, a lower bound from that search's frontier elsewhere; priority ties are
///   exact, so an unobstructed leg expands about its own path;
/// - a last stand that some earlier robot crosses later is not searched as a parking place.
///
/// What makes it succeed: the classic failure of prioritised planning is a finished robot
/// resting where a later one must pass (Cap et al., "Prioritized planning algorithms for
/// trajectory coordination of multiple mobile robots", IEEE T-ASE 2015; their remedy, parking
/// at one's start while avoiding the starts of lower-priority robots, is complete only where
/// starts block nobody, which the warehouse's starts in one-lane aisles do not satisfy: on it
/// every robot driving home failed). So robots rest at their last stand, and a failure is
/// repaired where it happens: when a leg finds no way, two floods over the robot's pixels
/// without the resting places' disks tell whether earlier robots' resting places cut it off,
/// and which ones; the robot is then raised to just above the highest of them and the order
/// re-planned from there (a robot's timeline depends only on the robots before it, so a
/// shared prefix is reused). A leg's earliest arrival can also be a trap: the stop ends just
/// before an earlier robot passes close by, too late to step away; then the stop is planned
/// again into a later safe interval of its stand, backwards leg by leg within a budget, in the
/// same order. Before any search the stands alone give the first order: a robot
/// whose last stand lies next to a stand of another would block it for ever once parked, so
/// the first order is the one with fewest such pairs (closest to longest route first), and in
/// the first variant only the robots that would still park on a later robot's stand drive
/// back to their start. When an order fails for another reason, other orders are tried, then
/// three variants of all of them: every robot parks at its last stand; robots also avoid the
/// starts of robots planned after them; every robot drives back to its start to park when
/// done. The result says which order worked, or why none did. Each leg's search is complete
/// within its limits, and repairs are bounded, so it never loops.

#include "actmap/execution/timeline.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace actmap::execution {

/// One robot as the schedule planner sees it (pixel units, seconds).
struct ExecutionRobot {
    std::string name;                        ///< for messages
    const std::uint8_t* navigable = nullptr; ///< rows * cols bytes, non-zero = may stand there
    std::int32_t start = 0;                  ///< start pixel id (must be navigable)
    std::vector<std::int32_t> stands;        ///< pixel ids to stop at, in order (navigable)
    std::vector<double> dwell;               ///< seconds at each stand (>= 0), one per stand
    double radius = 0.0;                     ///< body radius in pixels (exact, not rounded)
    double speed = 1.0;                      ///< pixels per second (> 0)
    /// Pixel id where the robot must end, after its last stand (its dock, or its start); -1 =
    /// anywhere (it rests at its last stand, or the nearest place it can keep).
    std::int32_t finish = -1;
    /// A timed path to keep as it is (a fixed reservation: e.g. a replanned robot whose route
    /// did not change keeps its timed path of the earlier schedule). Its first knot is the
    /// start at time 0, each pair of knots one stop or one straight run of equal steps on
    /// navigable pixels, `arrivals[s]` the knot at stands[s], the next knot there at least
    /// dwell[s] later, the last knot on the finish when there is one (InputError otherwise).
    /// Robots with a fixed path come first in every priority order (in that order's sequence:
    /// ScheduleOptions::first_order, the earlier schedule's priority, checks them in the order
    /// they were planned in); each
    /// path is checked against those before it (every wait and step safe over its time, the
    /// last knot safe for good): one that is not is planned like any other robot
    /// (ScheduleResult::kept says which paths were kept).
    std::optional<Timeline> fixed;
};

/// Limits of the planner.
struct ScheduleOptions {
    double time_limit = 60.0; ///< seconds for the whole schedule, all orders together
    int max_orders = 8; ///< fixed priority orders (each in four variants); repairs come on top
    /// After the first order that works, up to this many more orders of the same variant are
    /// planned and the schedule that ends first is kept (prioritised planning's result depends
    /// on the order; the order that works first is the likeliest to work, not the fastest).
    /// Stops early once half the time limit has passed. 0 = the first schedule found.
    int polish_orders = 4;
    /// A priority order to try before the planner's own (robot indices, first = highest; a
    /// permutation of all robots, or empty): e.g. the order of an earlier schedule of the team.
    std::vector<int> first_order;
    std::size_t max_expansions = 0; ///< per leg; 0 = 4 x the pixels of the map
    /// When set and raised (from another thread), the search ends within a few thousand
    /// expansions: ok = false, reason "stopped on request".
    const std::atomic<bool>* stop = nullptr;
    /// The robots' motion: 8 (a step to any of the 8 neighbours, diagonals sqrt 2 px) or 4
    /// (orthogonal steps only), as the scenario's actuation maps and cell graph use.
    int connectivity = 8;
};

/// What the planner produced. When `ok`, `timelines[i]` is robot i's motion (input order).
struct ScheduleResult {
    bool ok = false;
    std::string reason;              ///< why no schedule was found (empty when ok)
    std::vector<Timeline> timelines; ///< input order
    std::vector<int> priority;       ///< the order that worked (robot indices, first = highest)
    std::vector<char> kept;          ///< per robot (input order): its fixed path was kept
    int orders_tried = 0;            ///< priority orders (with variants) attempted
    std::size_t expansions = 0;      ///< SIPP states expanded, all attempts
    double seconds = 0.0;            ///< wall time
};

/// Plans the team's schedule on a rows x cols grid. Throws InputError for malformed input
/// (sizes, a non-navigable start, stand or finish, non-positive speed, negative dwell or radius,
/// connectivity not 4 or 8); an
/// infeasible team is a normal result (ok = false with the reason).
ScheduleResult plan_schedule(int rows, int cols, const std::vector<ExecutionRobot>& robots,
                             const ScheduleOptions& options = {});

} // namespace actmap::execution
