#pragma once
// Internal: one robot's search of the schedule planner: A* over (pixel, safe interval) states
// (SIPP) on the robot's navigable pixels, among the robots already planned (ObstacleIndex),
// leg by leg between its stands, under the schedule's deadline. Used by schedule_planner.cpp
// only; its prioritised planning (orders, parking, fixed paths) stays there.

#include "sipp_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace actmap::execution::detail {

class Planner {
  public:
    Planner(int rows, int cols, const ExecutionRobot& robot, const ObstacleIndex& index,
            Workspace& ws, std::size_t max_expansions, const Deadline& deadline,
            std::size_t& expansions)
        : rows_(rows), cols_(cols), robot_(robot), index_(index), ws_(ws),
          cache_(index, ws, robot.radius, cols), distance_(rows, cols, ws),
          max_expansions_(max_expansions), deadline_(deadline), expansions_(expansions) {}

    // True when the robot may stand at `pixel` from time t for good.
    bool safe_from(std::int32_t pixel, double t) const {
        return index_.safe_from(pixel, robot_.radius, kMargin, t);
    }
    // True when the robot may stand at `pixel` at time t.
    bool safe_at(std::int32_t pixel, double t) {
        cache_.reset(t, t);
        int count = 0;
        cache_.get(pixel, count);
        return count > 0;
    }
    // The end of the safe interval of `pixel` that contains time t (kForever when it never
    // ends; -1 when the pixel is not safe at t).
    double safe_until(std::int32_t pixel, double t) {
        cache_.reset(t, kForever);
        int count = 0;
        const Interval* first = cache_.get(pixel, count);
        return count > 0 && first[0].begin <= t ? first[0].end : -1.0;
    }

    // True when the robot may stand at `pixel` over the whole of [lo, hi].
    bool safe_over(std::int32_t pixel, double lo, double hi) {
        cache_.reset(lo, hi);
        int count = 0;
        const Interval* iv = cache_.get(pixel, count);
        for (int i = 0; i < count; ++i) {
            if (iv[i].begin <= lo + kTimeSlack && iv[i].end >= hi - kTimeSlack) {
                return true;
            }
        }
        return false;
    }

    // True when the robot may follow `tl` as it is among the robots of the index: every wait
    // and every step of it (a knot pair's straight run, split into its equal steps) safe over
    // its time at both its pixels, as a searched move is, and its last knot safe for good.
    bool keeps(const Timeline& tl) {
        const auto& k = tl.knots;
        for (std::size_t i = 1; i < k.size(); ++i) {
            const Knot a = k[i - 1], b = k[i];
            if (a.pixel == b.pixel) {
                if (!safe_over(a.pixel, a.time, b.time)) {
                    return false;
                }
                continue;
            }
            const int ra = a.pixel / cols_, ca = a.pixel % cols_;
            const int dr = b.pixel / cols_ - ra, dc = b.pixel % cols_ - ca;
            const int n = std::max(std::abs(dr), std::abs(dc));
            const int sr = (dr > 0) - (dr < 0), sc = (dc > 0) - (dc < 0);
            for (int step = 0; step < n; ++step) {
                const double s0 = a.time + (b.time - a.time) * step / n;
                const double s1 = a.time + (b.time - a.time) * (step + 1) / n;
                const std::int32_t u = (ra + step * sr) * cols_ + ca + step * sc;
                const std::int32_t v = u + sr * cols_ + sc;
                if (!safe_over(u, s0, s1) || !safe_over(v, s0, s1)) {
                    return false;
                }
            }
        }
        return safe_over(k.front().pixel, 0.0, 0.0) && safe_from(k.back().pixel, k.back().time);
    }

    // Earliest arrival at `goal` from `from` (standing there at `t0`) such that the robot can
    // then stay `stay` seconds (kForever: for good). goal = -1: the nearest pixel (in time)
    // where it can stay for good (a parking place).
    //
    // The search sees the other robots only within a time window [t0, hi]: a leg takes
    // seconds to a few minutes of a schedule of hours, and the window bounds the traffic each
    // pixel's safe intervals are computed from. The window's end counts as unsafe, which can
    // only lose solutions, never admit a collision; when it did cut the search (a wait or a
    // stay ran into it), the leg is searched again with a window four times longer, and
    // finally unbounded, so the leg's outcome is the unbounded search's.
    //
    // `after`: only a safe interval of the goal that ends later than this counts as an arrival
    // (the caller's backtracking, see plan_in_order: the interval that ends by `after` was
    // already found to be a trap).
    //
    // `rounds` = 1 runs only the first window, with the expansions capped by the leg's length
    // (a leg that has a way rarely needs more; one that has none would flood the map): the
    // caller then looks at why before paying for the longer windows (`leg` again with
    // first_round = 1).
    LegOutcome leg(std::int32_t from, double t0, std::int32_t goal, double stay,
                   int first_round = 0, int rounds = 4, double after = -kForever) {
        double travel = 0.0;
        if (goal >= 0) {
            distance_.reset(robot_.navigable, goal, from);
            const double d = distance_.exact(from);
            if (d == kForever) {
                return {}; // the mask does not connect them (validated input never does this)
            }
            travel = d / robot_.speed;
        }
        const double window = 2.0 * travel + (stay == kForever ? 0.0 : stay) + 30.0;
        for (int round = first_round;; ++round) {
            const double hi = round < 3 ? t0 + window * std::pow(4.0, round) : kForever;
            const std::size_t expansions_before = expansions_;
            bool clipped = false;
            const std::size_t cap =
                round == 0
                    ? std::min(max_expansions_,
                               std::max<std::size_t>(
                                   50000, static_cast<std::size_t>(200.0 * travel * robot_.speed)))
                    : max_expansions_;
            LegOutcome out = search(from, t0, goal, stay, hi, cap, clipped, after);
            if (round == 0 && goal_unavailable_ && goal != from) {
                LegOutcome late = wait_then_go(from, t0, goal, stay, travel, window, after);
                if (late.ok) {
                    return late;
                }
            }
            if (round + 1 - first_round >= rounds && !out.ok) {
                return out;
            }
            if (out.ok || out.out_of_time || !clipped || hi == kForever) {
                return out;
            }
            // A longer window that a flood of this size (a good part of the map) could not
            // cross is not flooded again at 16 times the window: the leg is searched once,
            // unbounded, whose outcome it takes anyway. (Capping the windowed rounds at this
            // size instead made a later building-20 input slower: legs that a 4x window solved
            // with more than 1 M expansions went unbounded, 6.4 M -> 7.4 M expansions.)
            // building-20: a robot waiting 4,300 s for its last stand flooded 3.8 M and 4.6 M
            // states in the two longer windows before the unbounded search's 5.4 M (three
            // quarters of the schedule's 18 M expansions).
            if (round >= 1 && expansions_ - expansions_before >= kFloodBeforeUnbounded) {
                round = 2; // the loop's ++round makes it the unbounded round
            }
        }
    }

  private:
    LegOutcome search(std::int32_t from, double t0, std::int32_t goal, double stay, double hi,
                      std::size_t cap, bool& clipped, double after) {
        LegOutcome out;
        nodes_.clear();
        open_ = {};
        cache_.reset(t0, hi);
        goal_unavailable_ = false;
        auto heuristic = [&](std::int32_t p) {
            return goal < 0 ? 0.0 : distance_(p) / robot_.speed;
        };
        {
            int count = 0;
            const Interval* first = cache_.get(from, count);
            if (count == 0 || first[0].begin > t0) {
                return out; // not safe where it stands (cannot happen for a planned knot)
            }
        }
        goal_unavailable_ = goal >= 0 && !goal_can_end_leg(goal, stay, hi, after);
        if (goal_unavailable_) {
            // No safe interval of the goal in this window lets the leg end there, so no path
            // can, and the search would only flood every (pixel, interval) it reaches before
            // giving up: on building-20 a robot driving back to its start, whose way stays
            // taken for 1,100 s, flooded 4.3 M states in its first two windows before a longer
            // one found the way (a third of the schedule's search). A longer window may hold
            // such an interval.
            clipped = hi != kForever;
            return out;
        }
        nodes_.push_back({from, 0, t0, t0, -1});
        set_best(cache_.slot(from), t0);
        open_.push({t0 + heuristic(from), t0, 0});
        std::size_t local = 0;
        while (!open_.empty()) {
            const Entry top = open_.top();
            open_.pop();
            const Node node = nodes_[static_cast<std::size_t>(top.node)];
            int count = 0;
            const Interval* intervals = cache_.get(node.pixel, count);
            if (node.arrival > best(cache_.slot(node.pixel) + node.interval)) {
                continue; // stale entry
            }
            const Interval here = intervals[node.interval];
            const bool cut = here.end == hi && hi != kForever; // the window cut this interval
            if (goal >= 0 && node.pixel == goal && here.end <= after) {
                clipped |= cut; // the window ends before a later interval could begin
            }
            if (goal < 0 || (node.pixel == goal && here.end > after)) {
                bool stays = false;
                if (stay == kForever) {
                    stays = here.end == kForever || (cut && safe_from(node.pixel, hi));
                } else {
                    stays = here.end - node.arrival >= stay;
                    clipped |= !stays && cut;
                }
                if (stays) {
                    out.ok = true;
                    out.arrival = node.arrival;
                    std::vector<std::int32_t> chain;
                    for (std::int32_t n = top.node; n > 0;
                         n = nodes_[static_cast<std::size_t>(n)].parent) {
                        chain.push_back(n);
                    }
                    std::reverse(chain.begin(), chain.end());
                    for (const std::int32_t n : chain) {
                        const Node& cur = nodes_[static_cast<std::size_t>(n)];
                        const Node& par = nodes_[static_cast<std::size_t>(cur.parent)];
                        if (cur.depart_parent > par.arrival) {
                            out.knots.push_back({par.pixel, cur.depart_parent}); // waited there
                        }
                        out.knots.push_back({cur.pixel, cur.arrival});
                    }
                    return out;
                }
            }
            if (++local > cap) {
                clipped = true; // a larger budget may find it
                return out;
            }
            if ((++expansions_ & 4095u) == 0 && deadline_.passed()) {
                out.out_of_time = true;
                return out;
            }
            const int r = node.pixel / cols_, c = node.pixel % cols_;
            for (int k = 0; k < ws_.moves; ++k) {
                const int nr = r + kDr[k], nc = c + kDc[k];
                if (nr < 0 || nr >= rows_ || nc < 0 || nc >= cols_) {
                    continue;
                }
                const std::int32_t q = nr * cols_ + nc;
                if (robot_.navigable[static_cast<std::size_t>(q)] == 0) {
                    continue;
                }
                const double h = heuristic(q);
                if (h == kForever) {
                    continue;
                }
                const double dt = (k < 4 ? 1.0 : kSqrt2) / robot_.speed;
                int qcount = 0;
                const Interval* qint = cache_.get(q, qcount);
                if (hi != kForever && (qcount == 0 || qint[qcount - 1].end < hi)) {
                    clipped = true; // q is taken at the window's end: it may free up after it
                }
                // Intervals are ascending and disjoint: skip those over before the arrival by
                // binary search.
                const Interval* open_after =
                    std::upper_bound(qint, qint + qcount, node.arrival,
                                     [](double t, const Interval& iv) { return t < iv.end; });
                for (int i = static_cast<int>(open_after - qint); i < qcount; ++i) {
                    const Interval& iq = qint[i];
                    const double depart = std::max(node.arrival, iq.begin);
                    if (depart + dt > here.end) {
                        clipped |= cut; // a longer wait here might have reached it
                        break;          // later intervals start later still
                    }
                    const double arrival = depart + dt;
                    if (arrival > iq.end) {
                        continue;
                    }
                    const std::int64_t id = cache_.slot(q) + i;
                    if (best(id) <= arrival) {
                        continue;
                    }
                    set_best(id, arrival);
                    nodes_.push_back({q, i, arrival, depart, top.node});
                    open_.push(
                        {arrival + h, arrival, static_cast<std::int32_t>(nodes_.size() - 1)});
                }
            }
        }
        return out;
    }

    // Called when no safe interval of the goal in the leg's first window can end it. The goal
    // can end the leg only from `ready` on, and the search from t0 would flood every state it
    // can reach in the meantime (building-20: 4.5 M states, a third of the schedule's search,
    // for a robot whose start, where it parks, lies in another robot's way for 1,200 s). This
    // tries waiting where the robot stands and leaving in time to arrive at `ready`. No plan
    // enters the goal before ready + 1 / speed (one step into the interval), so an arrival
    // within `slack` of ready (a diagonal step, or 1 % of the leg's wait if longer) is at most
    // that much later than the best, and is kept (building-20: 2.7 s late on a 1,242 s leg).
    // Traffic on the way makes a try late; the next one leaves that much earlier (at most
    // three tries, each a search over a few seconds of slack). Not ok: search as before.
    LegOutcome wait_then_go(std::int32_t from, double t0, std::int32_t goal, double stay,
                            double travel, double window, double after) {
        const double ready = goal_ready(goal, t0, stay, after);
        const double until = safe_until(from, t0);
        double depart = ready - travel;
        const double slack = std::max(kSqrt2 / robot_.speed, 0.01 * (ready - t0));
        for (int attempt = 0; attempt < 3 && ready != kForever && ready > t0 + window &&
                              depart > t0 && until >= depart;
             ++attempt) {
            LegOutcome late = leg(from, depart, goal, stay, 0, 4, after);
            if (!late.ok) {
                break;
            }
            if (late.arrival <= ready + slack + 1e-9) {
                late.knots.insert(late.knots.begin(), Knot{from, depart}); // waited
                return late;
            }
            depart -= late.arrival - ready;
        }
        return {};
    }

    // The earliest time from which the goal can end a leg that begins at t0: the begin of its
    // first safe interval, over all time, that passes goal_can_end_leg's test without a
    // window; kForever when none does.
    double goal_ready(std::int32_t goal, double t0, double stay, double after) {
        cache_.reset(t0, kForever);
        int count = 0;
        const Interval* at_goal = cache_.get(goal, count);
        for (int i = 0; i < count; ++i) {
            const Interval& iv = at_goal[i];
            if (iv.end > after &&
                (stay == kForever ? iv.end == kForever : iv.end - iv.begin >= stay)) {
                return iv.begin;
            }
        }
        return kForever;
    }

    // Whether some safe interval of the goal in the current window [t0, hi] lets a robot
    // arriving in it end the leg: the test `search` applies on reaching the goal (for a finite
    // stay, an interval at least that long; for good, one without end, or one the window cut
    // whose pixel stays safe after it).
    bool goal_can_end_leg(std::int32_t goal, double stay, double hi, double after) {
        int count = 0;
        const Interval* at_goal = cache_.get(goal, count);
        for (int i = 0; i < count; ++i) {
            const Interval& iv = at_goal[i];
            if (iv.end <= after) {
                continue;
            }
            if (stay == kForever
                    ? iv.end == kForever || (iv.end == hi && hi != kForever && safe_from(goal, hi))
                    : iv.end - iv.begin >= stay) {
                return true;
            }
        }
        return false;
    }

    struct Entry {
        std::int64_t f; // arrival + heuristic, in whole microseconds (f_key)
        double g;
        std::int32_t node;
        Entry(double f_seconds, double g_seconds, std::int32_t n)
            : f(f_key(f_seconds)), g(g_seconds), node(n) {}
        bool operator<(const Entry& o) const { // max-heap: invert; ties: deeper first, then id
            if (f != o.f) {
                return f > o.f;
            }
            if (g != o.g) {
                return g < o.g;
            }
            return node > o.node;
        }
    };
    // Best arrival of a (pixel, interval) slot in this search (kForever when not reached yet).
    double best(std::int64_t slot) const {
        const auto s = static_cast<std::size_t>(slot);
        return s < ws_.best_stamp.size() && ws_.best_stamp[s] == ws_.cache_epoch ? ws_.best[s]
                                                                                 : kForever;
    }
    void set_best(std::int64_t slot, double arrival) {
        const auto s = static_cast<std::size_t>(slot);
        if (s >= ws_.best_stamp.size()) {
            const std::size_t size = std::max(cache_.slots(), 2 * ws_.best_stamp.size());
            ws_.best_stamp.resize(size, 0);
            ws_.best.resize(size, kForever);
        }
        ws_.best_stamp[s] = ws_.cache_epoch;
        ws_.best[s] = arrival;
    }

    int rows_;
    int cols_;
    const ExecutionRobot& robot_;
    const ObstacleIndex& index_;
    Workspace& ws_;
    IntervalCache cache_;
    GoalDistance distance_;
    std::size_t max_expansions_;
    Deadline deadline_;
    std::size_t& expansions_;
    std::vector<Node> nodes_;
    std::priority_queue<Entry> open_;
    bool goal_unavailable_ = false; // the last search's window held no way to end its leg
};

} // namespace actmap::execution::detail
