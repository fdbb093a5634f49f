#include "actmap/execution/schedule_planner.hpp"

#include "actmap/errors.hpp"
#include "obstacle_index.hpp"
#include "sipp_planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <random>
#include <utility>

namespace actmap::execution {

namespace {

using detail::Interval;
using detail::kForever;
using detail::ObstacleIndex;

// The single-robot search (Planner, Workspace, Deadline and their constants).
using namespace detail;

// Drops the knots inside straight runs of equal steps (same direction, same duration), never
// an arrival: the motion is the same, the timeline much shorter.
void compress(Timeline& tl, int cols) {
    auto& k = tl.knots;
    if (k.size() < 3) {
        return;
    }
    std::vector<char> keep(k.size(), 1);
    for (const auto a : tl.arrivals) {
        keep[static_cast<std::size_t>(a)] = 2; // pinned
    }
    auto step = [&](std::size_t i) {
        return std::make_pair(k[i + 1].pixel / cols - k[i].pixel / cols,
                              k[i + 1].pixel % cols - k[i].pixel % cols);
    };
    for (std::size_t i = 1; i + 1 < k.size(); ++i) {
        if (keep[i] == 2) {
            continue;
        }
        const auto in = step(i - 1), out = step(i);
        const double din = k[i].time - k[i - 1].time, dout = k[i + 1].time - k[i].time;
        if (in == out && (in.first != 0 || in.second != 0) &&
            std::abs(din - dout) <= 1e-12 * std::max(1.0, din)) {
            keep[i] = 0;
        }
    }
    std::vector<Knot> kept;
    std::vector<std::int32_t> new_index(k.size(), -1);
    for (std::size_t i = 0; i < k.size(); ++i) {
        if (keep[i] != 0) {
            new_index[i] = static_cast<std::int32_t>(kept.size());
            kept.push_back(k[i]);
        }
    }
    for (auto& a : tl.arrivals) {
        a = new_index[static_cast<std::size_t>(a)];
    }
    k = std::move(kept);
}

struct Attempt {
    bool ok = false;
    bool out_of_time = false;
    std::string reason;
    std::vector<Timeline> timelines;
    std::vector<char> kept;    // per robot: its fixed path kept (ExecutionRobot::fixed)
    int failed = -1;           // the robot that found no way (input index), if one did
    std::vector<int> blockers; // earlier robots whose resting places cut it off (input indices)
};

// The earlier robots whose resting places cut `robot` off from `goal` for good: on the robot's
// navigable pixels without the disks (clearance r_i + r_j + margin) of every resting place,
// the pixels connected to the goal and those connected to where the robot is; the resting
// robots bordering both are the separators. Empty when the two are connected (then the
// failure was one of timing, not of parking). Prioritised planning's classic failure is a
// finished robot resting in a doorway or a one-lane aisle that a later robot must pass
// (Cap et al., "Prioritized planning algorithms for trajectory coordination of multiple
// mobile robots", 2015): seeing which ones lets the planner raise the blocked robot above them
// instead of trying unrelated orders.
std::vector<int> separators(int rows, int cols, const ExecutionRobot& robot, std::int32_t at,
                            std::int32_t goal, const std::vector<int>& resting_robot,
                            const std::vector<std::int32_t>& resting_pixel,
                            const std::vector<double>& resting_radius, Workspace& ws) {
    const std::size_t n = resting_robot.size();
    const std::uint32_t paint = ++ws.mark_epoch;
    for (std::size_t k = 0; k < n; ++k) {
        const double clear = robot.radius + resting_radius[k] + kMargin;
        const int reach = static_cast<int>(std::ceil(clear));
        const int pr = resting_pixel[k] / cols, pc = resting_pixel[k] % cols;
        for (int r = std::max(0, pr - reach); r <= std::min(rows - 1, pr + reach); ++r) {
            for (int c = std::max(0, pc - reach); c <= std::min(cols - 1, pc + reach); ++c) {
                if ((r - pr) * (r - pr) + (c - pc) * (c - pc) < clear * clear) {
                    const auto s = static_cast<std::size_t>(r) * cols + c;
                    ws.blocked[s] = paint;
                    ws.owner[s] = static_cast<std::int32_t>(k);
                }
            }
        }
    }
    // Breadth-first flood from `source`; marks the resting robots met on its border.
    auto flood = [&](std::int32_t source, std::vector<char>& touched, std::int32_t other) {
        touched.assign(n, 0);
        const auto src = static_cast<std::size_t>(source);
        if (ws.blocked[src] == paint) {
            touched[static_cast<std::size_t>(ws.owner[src])] = 1;
            return false;
        }
        const std::uint32_t seen = ++ws.mark_epoch;
        ws.queue.clear();
        ws.queue.push_back(source);
        ws.seen[src] = seen;
        bool met = false;
        for (std::size_t head = 0; head < ws.queue.size(); ++head) {
            const std::int32_t p = ws.queue[head];
            met |= p == other;
            const int r = p / cols, c = p % cols;
            for (int k = 0; k < ws.moves; ++k) {
                const int nr = r + kDr[k], nc = c + kDc[k];
                if (nr < 0 || nr >= rows || nc < 0 || nc >= cols) {
                    continue;
                }
                const auto q = static_cast<std::size_t>(nr) * cols + nc;
                if (robot.navigable[q] == 0 || ws.seen[q] == seen) {
                    continue;
                }
                if (ws.blocked[q] == paint) {
                    touched[static_cast<std::size_t>(ws.owner[q])] = 1;
                    continue;
                }
                ws.seen[q] = seen;
                ws.queue.push_back(static_cast<std::int32_t>(q));
            }
        }
        return met;
    };
    std::vector<char> from_goal, from_here;
    if (flood(goal, from_goal, at)) {
        return {};
    }
    flood(at, from_here, goal);
    std::vector<int> out, bordering;
    for (std::size_t k = 0; k < n; ++k) {
        if (from_goal[k] != 0) {
            bordering.push_back(resting_robot[k]);
            if (from_here[k] != 0) {
                out.push_back(resting_robot[k]);
            }
        }
    }
    return out.empty() ? bordering : out;
}

// Where a robot goes when it is done.
enum class Home {
    never,    // parks at its last stand (or the nearest place safe for good)
    blockers, // drives back to its start only when it would park on a later robot's stand
    always,   // every robot drives back to its start
};

// How robots of one attempt treat the robots after them and where they end.
struct Variant {
    bool avoid_later_starts = false; // later robots' starts are obstacles for all time
    Home home = Home::never;
};

// blocks[j][i]: robot j parked where it ends (its finish; else its last stand, its start when
// it has none) overlaps a stand
// of robot i (clearance r_i + r_j + kMargin), so i can never reach that stand once j is parked:
// i must be planned before j, or j must park elsewhere. The planner's most frequent failure on
// crowded maps, cheap to see before any search.
std::vector<std::vector<char>> parking_blocks(const std::vector<ExecutionRobot>& robots, int cols) {
    const std::size_t n = robots.size();
    std::vector<std::vector<char>> blocks(n, std::vector<char>(n, 0));
    for (std::size_t j = 0; j < n; ++j) {
        const auto& rj = robots[j];
        const std::int32_t park =
            rj.finish >= 0 ? rj.finish : (rj.stands.empty() ? rj.start : rj.stands.back());
        for (std::size_t i = 0; i < n; ++i) {
            if (i == j) {
                continue;
            }
            const double clear = robots[i].radius + rj.radius + kMargin;
            for (const auto s : robots[i].stands) {
                if (std::hypot(s / cols - park / cols, s % cols - park % cols) < clear) {
                    blocks[j][i] = 1;
                    break;
                }
            }
        }
    }
    return blocks;
}

// Timelines already planned, by priority prefix (with each robot's end and the variant's
// obstacles): a robot's timeline depends only on the robots before it (their timelines), the
// set after it (their starts) and where it ends, so an order sharing a prefix with a failed one
// re-plans only from where they differ.
// (With each timeline: whether it is the robot's fixed path, kept.)
using PrefixMemo = std::map<std::vector<int>, std::pair<Timeline, bool>>;

Attempt plan_in_order(int rows, int cols, const std::vector<ExecutionRobot>& robots,
                      const std::vector<int>& order, Variant variant,
                      const std::vector<std::vector<char>>& blocks, PrefixMemo& memo, Workspace& ws,
                      std::size_t max_expansions, const Deadline& deadline,
                      std::size_t& expansions) {
    Attempt out;
    out.timelines.resize(robots.size());
    out.kept.assign(robots.size(), 0);
    // The robots planned so far, added one by one: one index for the whole order, not one per
    // robot rebuilt from all before it. Only the variant that also avoids later robots' starts
    // needs a fresh index per robot (the set of later robots shrinks).
    ObstacleIndex planned(rows, cols);
    // The memo key of a prefix: the variant's obstacles, then each robot with where it ends.
    std::vector<int> memo_key = {variant.avoid_later_starts ? 1 : 0};
    for (std::size_t rank = 0; rank < order.size(); ++rank) {
        const auto me = static_cast<std::size_t>(order[rank]);
        const ExecutionRobot& robot = robots[me];
        bool return_home = variant.home == Home::always;
        if (variant.home == Home::blockers) {
            for (std::size_t l = rank + 1; l < order.size(); ++l) {
                return_home |= blocks[me][static_cast<std::size_t>(order[l])] != 0;
            }
        }
        // Where the robot must end when done, if anywhere: its finish in every variant (the
        // scenario's dock, or its start), else its start when the variant sends it home.
        const std::int32_t home = robot.finish >= 0 ? robot.finish : return_home ? robot.start : -1;
        memo_key.push_back(2 * order[rank] + (return_home ? 1 : 0));
        if (const auto hit = memo.find(memo_key); hit != memo.end()) {
            out.timelines[me] = hit->second.first;
            out.kept[me] = hit->second.second ? 1 : 0;
            planned.add(out.timelines[me], robot.radius);
            continue;
        }
        if (robot.fixed) {
            // A fixed reservation, kept when it stands among the robots before it (the other
            // kept paths: they come first); else planned below like any other.
            Planner check(rows, cols, robot, planned, ws, max_expansions, deadline, expansions);
            if (check.keeps(*robot.fixed)) {
                memo.emplace(memo_key, std::make_pair(*robot.fixed, true));
                planned.add(*robot.fixed, robot.radius);
                out.timelines[me] = *robot.fixed;
                out.kept[me] = 1;
                continue;
            }
        }
        std::optional<ObstacleIndex> with_starts;
        if (variant.avoid_later_starts) {
            with_starts.emplace(rows, cols);
            for (std::size_t h = 0; h < rank; ++h) {
                const auto other = static_cast<std::size_t>(order[h]);
                with_starts->add(out.timelines[other], robots[other].radius);
            }
            for (std::size_t l = rank + 1; l < order.size(); ++l) {
                const auto& later = robots[static_cast<std::size_t>(order[l])];
                with_starts->add_static(later.start, later.radius);
            }
        }
        const ObstacleIndex& index = with_starts ? *with_starts : planned;
        Planner planner(rows, cols, robot, index, ws, max_expansions, deadline, expansions);
        Timeline tl;
        tl.knots.push_back({robot.start, 0.0});
        if (!planner.safe_at(robot.start, 0.0)) {
            out.reason = "robot '" + robot.name + "': its start is not clear at time 0";
            return out;
        }
        std::int32_t at = robot.start;
        double now = 0.0;
        // A robot without stops and without a finish stays at its start when nobody planned
        // before it crosses it later; otherwise it gets out of their way at once, to the
        // nearest place (in time) where it can stay for good. Robots without stops come last
        // in every order (plan_schedule), so nobody after them needs where they rest.
        bool parking = robot.stands.empty() && home < 0 && !planner.safe_from(robot.start, 0.0);
        // Backtracking over legs. Each leg takes the earliest arrival at its stand, which can
        // be a trap: the dwell ends just before an earlier robot passes close by, too late to
        // step away (a move takes 1/speed s), so the next leg has no way out from where it
        // begins, however the map is connected (warehouse-10: a 16 px robot dwelling 19 px
        // from a small robot's lane, 0.08 s of safety left). A later arrival in the same safe
        // interval only shortens the time left to leave, and the next leg already tried every
        // departure from it; so the previous leg is searched again for an arrival in a later
        // safe interval of its stand (`after`), and so on backwards, within a budget.
        const std::size_t stands = robot.stands.size();
        std::vector<double> after(stands, -kForever);
        std::vector<std::size_t> knots_before(stands, 0);
        std::vector<std::int32_t> at_before(stands, 0);
        std::vector<double> now_before(stands, 0.0);
        int backtracks = 0;
        const int max_backtracks = 64;
        for (std::size_t s = 0; s < stands; ++s) {
            knots_before[s] = tl.knots.size();
            at_before[s] = at;
            now_before[s] = now;
            const bool last = s + 1 == robot.stands.size() && home < 0;
            LegOutcome leg;
            // Parking at the last stand is only searched for when no earlier robot crosses it
            // after the leg begins: otherwise the search for a place it can never keep floods
            // the whole time window (and then a longer one) before giving up; that was 94 % of
            // all expansions of a 10-robot warehouse.
            const bool forever = last && planner.safe_from(robot.stands[s], now);
            auto blocked_by_resting = [&]() {
                std::vector<int> who;
                std::vector<std::int32_t> where;
                std::vector<double> size;
                for (std::size_t h = 0; h < rank; ++h) {
                    const auto other = static_cast<std::size_t>(order[h]);
                    who.push_back(order[h]);
                    where.push_back(out.timelines[other].knots.back().pixel);
                    size.push_back(robots[other].radius);
                }
                return separators(rows, cols, robot, at, robot.stands[s], who, where, size, ws);
            };
            const double want = forever ? kForever : robot.dwell[s];
            leg = planner.leg(at, now, robot.stands[s], want, 0, 1, after[s]);
            if (!leg.ok && !leg.out_of_time) {
                // Cut off for good by robots resting in its way: fail now, naming them, rather
                // than search the longer windows of a map it cannot cross.
                out.blockers = blocked_by_resting();
                if (out.blockers.empty()) {
                    leg = planner.leg(at, now, robot.stands[s], want, 1, 4, after[s]);
                }
            }
            if (!leg.ok && forever && !leg.out_of_time && out.blockers.empty()) {
                // It cannot keep its last stand: actuate there, then drive on to the nearest
                // place where it can park for good.
                leg = planner.leg(at, now, robot.stands[s], robot.dwell[s], 0, 4, after[s]);
            }
            if (!leg.ok && !leg.out_of_time && out.blockers.empty() && s > 0 &&
                backtracks < max_backtracks) {
                // Trapped where the previous stop ended? Re-plan that stop into a later safe
                // interval of its stand (none when the stand is safe for good: then the
                // failure is not this one).
                const double until = planner.safe_until(at, now);
                if (until != kForever && until >= now) {
                    ++backtracks;
                    --s;
                    after[s] = until;
                    std::fill(after.begin() + static_cast<long>(s) + 1, after.end(), -kForever);
                    tl.knots.resize(knots_before[s]);
                    tl.arrivals.resize(s);
                    at = at_before[s];
                    now = now_before[s];
                    --s; // the loop's ++s plans stand s again
                    continue;
                }
            }
            parking = leg.ok && last && !forever;
            if (!leg.ok) {
                out.out_of_time = leg.out_of_time;
                out.failed = order[rank];
                const std::int32_t p = robot.stands[s];
                out.reason = "robot '" + robot.name + "': " +
                             (leg.out_of_time ? std::string("time limit reached")
                                              : std::string("no collision-free way")) +
                             " to stand " + std::to_string(s) + " (pixel row " +
                             std::to_string(p / cols) + ", col " + std::to_string(p % cols) +
                             ") after t = " + std::to_string(now) + " s" +
                             (last ? " where it can park" : "");
                return out;
            }
            // Already there (no knots): the arrival is the current knot itself (the start, or
            // the end of the previous stop, which then ends one stop and begins the next).
            tl.knots.insert(tl.knots.end(), leg.knots.begin(), leg.knots.end());
            tl.arrivals.push_back(static_cast<std::int32_t>(tl.knots.size() - 1));
            at = robot.stands[s];
            now = leg.arrival + robot.dwell[s];
            tl.knots.push_back({at, now});
        }
        // Driving to where it must end. (Already there and safe there for good, as a robot
        // without stops sent home is when nobody crosses its start: no knots.)
        if (home >= 0) {
            LegOutcome way = planner.leg(at, now, home, kForever);
            if (!way.ok) {
                out.out_of_time = way.out_of_time;
                out.reason = "robot '" + robot.name + "': no way to " +
                             (robot.finish >= 0 ? std::string("its finish (pixel row ") +
                                                      std::to_string(home / cols) + ", col " +
                                                      std::to_string(home % cols) + ")"
                                                : std::string("its start")) +
                             " to park";
                return out;
            }
            tl.knots.insert(tl.knots.end(), way.knots.begin(), way.knots.end());
        }
        if (parking) {
            LegOutcome park = planner.leg(at, now, -1, kForever);
            if (!park.ok) {
                out.out_of_time = park.out_of_time;
                out.reason = "robot '" + robot.name + "': no place to park " +
                             (robot.stands.empty() ? "out of the way" : "after its last stand");
                return out;
            }
            tl.knots.insert(tl.knots.end(), park.knots.begin(), park.knots.end());
        }
        compress(tl, cols);
        memo.emplace(memo_key, std::make_pair(tl, false));
        planned.add(tl, robot.radius);
        out.timelines[me] = std::move(tl);
    }
    out.ok = true;
    return out;
}

// The priority order (robot indices) with the fewest pairs "j before i while j parks on a
// stand of i" (those j must drive home instead, a longer schedule); among equals the first in
// the lexicographic order of positions in `preferred`. All orders up to 7 robots, greedily
// beyond (the robot blocking fewest of the rest next).
std::vector<int> parking_order(const std::vector<std::vector<char>>& blocks,
                               const std::vector<int>& preferred) {
    const std::size_t n = preferred.size();
    auto cost = [&](const std::vector<int>& o) {
        int c = 0;
        for (std::size_t a = 0; a < n; ++a) {
            for (std::size_t b = a + 1; b < n; ++b) {
                c += blocks[static_cast<std::size_t>(o[a])][static_cast<std::size_t>(o[b])];
            }
        }
        return c;
    };
    if (n <= 7) {
        std::vector<int> pos(n);
        std::iota(pos.begin(), pos.end(), 0);
        std::vector<int> best = preferred, o(n);
        int best_cost = cost(best);
        while (best_cost > 0 && std::next_permutation(pos.begin(), pos.end())) {
            for (std::size_t k = 0; k < n; ++k) {
                o[k] = preferred[static_cast<std::size_t>(pos[k])];
            }
            const int c = cost(o);
            if (c < best_cost) {
                best_cost = c;
                best = o;
            }
        }
        return best;
    }
    std::vector<int> rest = preferred, out;
    while (!rest.empty()) {
        std::size_t pick = 0;
        int fewest = -1;
        for (std::size_t k = 0; k < rest.size(); ++k) {
            int c = 0;
            for (const int other : rest) {
                c += blocks[static_cast<std::size_t>(rest[k])][static_cast<std::size_t>(other)];
            }
            if (fewest < 0 || c < fewest) {
                fewest = c;
                pick = k;
            }
        }
        out.push_back(rest[pick]);
        rest.erase(rest.begin() + static_cast<long>(pick));
    }
    return out;
}

// A robot's time alone: straight-line drive through its stands (and to its finish) at its
// speed, plus its dwell. The robot that takes longest is the one no one should make wait.
double route_seconds(const ExecutionRobot& robot, int cols) {
    double length = 0.0;
    std::int32_t at = robot.start;
    auto drive_to = [&](std::int32_t p) {
        length += std::hypot(p / cols - at / cols, p % cols - at % cols);
        at = p;
    };
    for (const auto s : robot.stands) {
        drive_to(s);
    }
    if (robot.finish >= 0) {
        drive_to(robot.finish);
    }
    double dwell = 0.0;
    for (const double d : robot.dwell) {
        dwell += d;
    }
    return length / robot.speed + dwell;
}

double schedule_end(const std::vector<Timeline>& timelines) {
    double end = 0.0;
    for (const auto& t : timelines) {
        if (!t.knots.empty()) {
            end = std::max(end, t.knots.back().time);
        }
    }
    return end;
}

} // namespace

// A fixed path's shape (ExecutionRobot::fixed): InputError when it is not one.
template <class CheckPixel>
void check_fixed(const ExecutionRobot& r, const Timeline& tl, int cols, CheckPixel& check_pixel,
                 const std::string& who) {
    const auto& k = tl.knots;
    const std::string what = who + ": fixed path";
    if (k.empty() || k.front().pixel != r.start || k.front().time != 0.0) {
        throw InputError(what + " must begin on the start at time 0");
    }
    for (std::size_t i = 0; i < k.size(); ++i) {
        check_pixel(k[i].pixel, "fixed path knot " + std::to_string(i));
        if (!std::isfinite(k[i].time) || (i > 0 && k[i].time < k[i - 1].time)) {
            throw InputError(what + ": knot times must be finite and non-decreasing");
        }
        if (i > 0 && k[i].pixel != k[i - 1].pixel) {
            const int dr = std::abs(k[i].pixel / cols - k[i - 1].pixel / cols);
            const int dc = std::abs(k[i].pixel % cols - k[i - 1].pixel % cols);
            if (dr != 0 && dc != 0 && dr != dc) {
                throw InputError(what + ": knots " + std::to_string(i - 1) + " and " +
                                 std::to_string(i) + " are not one straight run of steps");
            }
            // Every pixel of the run navigable (its ends are checked above).
            const int n = std::max(dr, dc);
            const int sr = (k[i].pixel / cols > k[i - 1].pixel / cols) -
                           (k[i].pixel / cols < k[i - 1].pixel / cols);
            const int sc = (k[i].pixel % cols > k[i - 1].pixel % cols) -
                           (k[i].pixel % cols < k[i - 1].pixel % cols);
            for (int step = 1; step < n; ++step) {
                check_pixel(k[i - 1].pixel + step * (sr * cols + sc),
                            "fixed path pixel between knots " + std::to_string(i - 1) + " and " +
                                std::to_string(i));
            }
        }
    }
    if (tl.arrivals.size() != r.stands.size()) {
        throw InputError(what + ": one arrival per stand expected");
    }
    for (std::size_t s = 0; s < r.stands.size(); ++s) {
        const auto a = tl.arrivals[s];
        if (a < 0 || static_cast<std::size_t>(a) + 1 >= k.size() ||
            (s > 0 && a <= tl.arrivals[s - 1]) ||
            k[static_cast<std::size_t>(a)].pixel != r.stands[s] ||
            k[static_cast<std::size_t>(a) + 1].pixel != r.stands[s] ||
            k[static_cast<std::size_t>(a) + 1].time - k[static_cast<std::size_t>(a)].time <
                r.dwell[s] - 1e-6 * std::max(1.0, r.dwell[s])) {
            throw InputError(what + ": arrival " + std::to_string(s) +
                             " is not a stop of its dwell at its stand");
        }
    }
    if (r.finish >= 0 && k.back().pixel != r.finish) {
        throw InputError(what + " must end on the finish");
    }
}

ScheduleResult plan_schedule(int rows, int cols, const std::vector<ExecutionRobot>& robots,
                             const ScheduleOptions& options) {
    const auto t_start = Clock::now();
    if (rows <= 0 || cols <= 0) {
        throw InputError("plan_schedule: empty grid");
    }
    const std::int64_t pixels = static_cast<std::int64_t>(rows) * cols;
    for (const auto& r : robots) {
        const std::string who = "plan_schedule: robot '" + r.name + "'";
        if (r.navigable == nullptr) {
            throw InputError(who + ": no navigable mask");
        }
        if (!(r.speed > 0.0) || !std::isfinite(r.speed)) {
            throw InputError(who + ": speed must be > 0");
        }
        if (!(r.radius >= 0.0) || !std::isfinite(r.radius)) {
            throw InputError(who + ": radius must be >= 0");
        }
        if (r.dwell.size() != r.stands.size()) {
            throw InputError(who + ": one dwell time per stand expected");
        }
        auto check_pixel = [&](std::int32_t p, const std::string& what) {
            if (p < 0 || p >= pixels || r.navigable[static_cast<std::size_t>(p)] == 0) {
                throw InputError(who + ": " + what + " is not a navigable pixel");
            }
        };
        check_pixel(r.start, "start");
        if (r.finish != -1) {
            check_pixel(r.finish, "finish");
        }
        for (std::size_t s = 0; s < r.stands.size(); ++s) {
            check_pixel(r.stands[s], "stand " + std::to_string(s));
            if (!(r.dwell[s] >= 0.0) || !std::isfinite(r.dwell[s])) {
                throw InputError(who + ": dwell of stand " + std::to_string(s) + " must be >= 0");
            }
        }
        if (r.fixed) {
            check_fixed(r, *r.fixed, cols, check_pixel, who);
        }
    }
    if (options.connectivity != 4 && options.connectivity != 8) {
        throw InputError("plan_schedule: connectivity must be 4 or 8, got " +
                         std::to_string(options.connectivity));
    }
    ScheduleResult result;
    const Deadline deadline{
        t_start + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(std::max(0.0, options.time_limit))),
        options.stop};
    const std::size_t max_expansions =
        options.max_expansions ? options.max_expansions : static_cast<std::size_t>(4 * pixels);

    // Priority orders: first the one that parks fewest robots on later robots' stands (among
    // equals the closest to longest first), then as given, the longest first, the reverse of
    // both, then shuffles (fixed seed: the same input gives the same schedule). "Longest" is in
    // seconds alone (drive at the robot's speed plus dwell): on a mixed fleet a slow robot with
    // few stands is the one that ends last, and the one that must not wait for others.
    const int n = static_cast<int>(robots.size());
    const auto blocks = parking_blocks(robots, cols);
    std::vector<std::vector<int>> orders;
    auto add_order = [&](const std::vector<int>& o) {
        if (std::find(orders.begin(), orders.end(), o) == orders.end()) {
            orders.push_back(o);
        }
    };
    std::vector<int> given(static_cast<std::size_t>(n));
    std::iota(given.begin(), given.end(), 0);
    std::vector<int> longest = given;
    std::stable_sort(longest.begin(), longest.end(), [&](int a, int b) {
        return route_seconds(robots[static_cast<std::size_t>(a)], cols) >
               route_seconds(robots[static_cast<std::size_t>(b)], cols);
    });
    // Robots without stops come last in every order: planned after everyone who works, such a
    // robot gets out of their way (plan_in_order), and no one planned after it needs where it
    // rests. (A team where none is idle keeps its orders exactly.)
    // Robots with a fixed path come before all, in the order's own sequence (a first_order
    // that is the earlier schedule's priority checks the kept paths in the order they were
    // planned in): the reservations the others are timed around.
    auto idle_last = [&](std::vector<int> o) {
        std::stable_partition(o.begin(), o.end(), [&](int i) {
            const auto& r = robots[static_cast<std::size_t>(i)];
            return !r.stands.empty() || r.finish >= 0;
        });
        std::stable_partition(o.begin(), o.end(), [&](int i) {
            return robots[static_cast<std::size_t>(i)].fixed.has_value();
        });
        return o;
    };
    if (!options.first_order.empty()) {
        std::vector<int> sorted = options.first_order;
        std::sort(sorted.begin(), sorted.end());
        if (sorted != given) {
            throw InputError("plan_schedule: first_order must be a permutation of the " +
                             std::to_string(n) + " robots");
        }
        add_order(idle_last(options.first_order));
    }
    add_order(idle_last(parking_order(blocks, longest)));
    add_order(idle_last(given));
    add_order(idle_last(longest));
    add_order(idle_last(std::vector<int>(longest.rbegin(), longest.rend())));
    add_order(idle_last(std::vector<int>(given.rbegin(), given.rend())));
    std::mt19937 rng(12345);
    for (int tries = 0; tries < 64 && static_cast<int>(orders.size()) < options.max_orders;
         ++tries) {
        std::vector<int> o = given;
        std::shuffle(o.begin(), o.end(), rng);
        add_order(idle_last(o));
    }
    if (static_cast<int>(orders.size()) > std::max(1, options.max_orders)) {
        orders.resize(static_cast<std::size_t>(std::max(1, options.max_orders)));
    }

    std::string first_reason;
    // Variants, least constrained first: robots that would park on a later robot's stand
    // drive back to their start, the others park at their last stand (or the nearest safe
    // place); every robot parks at its last stand; the same avoiding later robots' starts;
    // every robot back to its start when done.
    const Variant variants[] = {
        {false, Home::blockers}, {false, Home::never}, {true, Home::never}, {false, Home::always}};
    PrefixMemo memo;
    const auto query_blocks =
        static_cast<std::size_t>((rows + ObstacleIndex::kBlock - 1) / ObstacleIndex::kBlock) *
        static_cast<std::size_t>((cols + ObstacleIndex::kBlock - 1) / ObstacleIndex::kBlock);
    Workspace workspace(static_cast<std::size_t>(pixels), query_blocks);
    workspace.moves = options.connectivity;
    // Each variant walks its orders from a worklist: when a robot was cut off by the resting
    // places of earlier robots (Attempt::blockers), the next order tried is the same with that
    // robot raised to just above the highest of them, before the remaining fixed orders. A
    // repaired order keeps the prefix above the raised robot, so the memo re-plans only from
    // there. Orders are never tried twice, and repairs are bounded (3 per robot and variant).
    const int max_repairs = 3 * n;
    double best_end = 0.0;
    int polished = 0;
    for (const Variant& variant : variants) {
        if (result.ok) {
            break;
        }
        std::vector<std::vector<int>> work(orders.rbegin(), orders.rend()); // a stack
        std::vector<std::vector<int>> tried;
        int repairs = 0;
        while (!work.empty()) {
            const std::vector<int> order = work.back();
            work.pop_back();
            if (std::find(tried.begin(), tried.end(), order) != tried.end()) {
                continue;
            }
            tried.push_back(order);
            ++result.orders_tried;
            Attempt attempt = plan_in_order(rows, cols, robots, order, variant, blocks, memo,
                                            workspace, max_expansions, deadline, result.expansions);
            if (attempt.ok) {
                const double end = schedule_end(attempt.timelines);
                if (!result.ok || end < best_end) {
                    best_end = end;
                    result.timelines = std::move(attempt.timelines);
                    result.kept = std::move(attempt.kept);
                    result.priority = order;
                }
                result.ok = true;
                // Polishing: more orders of this variant while the count and half the time
                // limit allow (the deadline stays the guard of the whole search).
                if (polished++ >= options.polish_orders || work.empty() ||
                    Clock::now() - t_start > (deadline.at - t_start) / 2 || deadline.passed()) {
                    break;
                }
                continue;
            }
            if (result.ok) {
                // A polishing order that fails costs nothing: the schedule kept stands.
                if (attempt.out_of_time || deadline.passed()) {
                    break;
                }
                continue;
            }
            if (first_reason.empty()) {
                first_reason = attempt.reason;
            }
            if (options.stop != nullptr && options.stop->load()) {
                result.reason = "stopped on request";
                result.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
                return result;
            }
            if (attempt.out_of_time || deadline.passed()) {
                result.reason = "no collision-free schedule within the time limit (" +
                                std::to_string(options.time_limit) + " s, " +
                                std::to_string(result.orders_tried) +
                                " priority orders tried); first failure: " + first_reason;
                result.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
                return result;
            }
            if (!attempt.blockers.empty() && repairs < max_repairs) {
                std::vector<int> repaired = order;
                repaired.erase(std::find(repaired.begin(), repaired.end(), attempt.failed));
                auto above = repaired.end();
                for (const int b : attempt.blockers) {
                    above = std::min(above, std::find(repaired.begin(), repaired.end(), b));
                }
                repaired.insert(above, attempt.failed);
                ++repairs;
                work.push_back(std::move(repaired));
            }
        }
    }
    if (!result.ok) {
        result.reason = "no collision-free schedule in " + std::to_string(result.orders_tried) +
                        " priority orders; first failure: " + first_reason;
    }
    result.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
    return result;
}

} // namespace actmap::execution
