#include "actmap/execution/schedule_planner.hpp"

#include "actmap/errors.hpp"
#include "obstacle_index.hpp"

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

// During a move between neighbouring pixels the centre stays within half a diagonal of one of
// them; the extra micro-pixel absorbs rounding in the interval arithmetic.
const double kMargin = std::sqrt(2.0) / 2.0 + 1e-6;
const double kSqrt2 = std::sqrt(2.0);
// Seconds of rounding a fixed path's knot times may carry (they come back from a file).
constexpr double kTimeSlack = 1e-9;
// Expansions of a failed longer windowed round (not the first) after which the leg goes
// straight to the unbounded window (Planner::leg).
constexpr std::size_t kFloodBeforeUnbounded = 1000000;
constexpr int kDr[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
constexpr int kDc[8] = {0, 0, -1, 1, -1, 1, -1, 1};

using Clock = std::chrono::steady_clock;

// The schedule's time limit and its stop flag (ScheduleOptions::stop): either ends the search
// the same way, as "out of time".
struct Deadline {
    Clock::time_point at;
    const std::atomic<bool>* stop = nullptr;
    bool passed() const {
        return (stop != nullptr && stop->load(std::memory_order_relaxed)) || Clock::now() > at;
    }
};

// A* priority key: f in whole micro-units. With an exact heuristic every pixel on any shortest
// path has the same f, but the sums that make f differ in their last bits, so the tie-break
// towards the deepest node (which walks one shortest path) never applied and the search
// expanded the whole parallelogram of shortest 8-connected paths (38,000 states for a 47 s
// leg). Rounding makes those ties exact; the order among f values more than a microsecond
// apart is unchanged, and arrival times stay exact.
std::int64_t f_key(double f) { return static_cast<std::int64_t>(std::llround(f * 1e6)); }

// Flat arrays shared by every robot and leg of a schedule, sized once to the map: stamps mark
// what belongs to the current search, so nothing is cleared or allocated per pixel.
struct Workspace {
    Workspace(std::size_t pixels, std::size_t blocks)
        : dist(pixels, 0.0), dist_stamp(pixels, 0), closed_stamp(pixels, 0), offset(pixels, 0),
          count(pixels, 0), cache_stamp(pixels, 0), block_stamp(blocks, 0), block_offset(blocks, 0),
          block_count(blocks, 0), blocked(pixels, 0), owner(pixels, 0), seen(pixels, 0) {}
    // Neighbours a robot moves to in one step: the first 4 of kDr/kDc (4-connected motion) or
    // all 8 (ScheduleOptions::connectivity); the same for every robot of the schedule.
    int moves = 8;
    // Reverse resumable A* (GoalDistance).
    std::vector<double> dist;
    std::vector<std::uint32_t> dist_stamp;
    std::vector<std::uint32_t> closed_stamp;
    std::uint32_t dist_epoch = 0;
    // Safe intervals of the pixels the current search looked at (IntervalCache).
    std::vector<std::int64_t> offset;
    std::vector<std::int32_t> count;
    std::vector<std::uint32_t> cache_stamp;
    std::uint32_t cache_epoch = 0;
    std::vector<Interval> pool;
    // Candidate pieces per query block of the current search (IntervalCache).
    std::vector<std::uint32_t> block_stamp;
    std::vector<std::size_t> block_offset;
    std::vector<std::size_t> block_count;
    std::vector<ObstacleIndex::Piece> pieces;
    // Best arrival per (pixel, interval) slot of the current search.
    std::vector<double> best;
    std::vector<std::uint32_t> best_stamp;
    // The parking analysis (separators): painted disks, their owners, a flood's visits.
    std::vector<std::uint32_t> blocked;
    std::vector<std::int32_t> owner;
    std::vector<std::uint32_t> seen;
    std::uint32_t mark_epoch = 0;
    std::vector<std::int32_t> queue;
};

// The exact static distance (px, 8-connected, diagonals sqrt 2) from any navigable pixel to the
// leg's goal, ignoring the other robots: reverse resumable A* (Silver 2005, the heuristic of
// cooperative A*), a backward A* from the goal towards the leg's origin that is resumed only
// as far as the forward search asks. With it the time-space search expands about the pixels
// of its path when nobody is in the way, instead of flooding every aisle that the straight
// line heuristic points into (a leg round a shelf block expanded thousands of states).
class GoalDistance {
  public:
    GoalDistance(int rows, int cols, Workspace& ws) : rows_(rows), cols_(cols), ws_(ws) {}
    void reset(const std::uint8_t* navigable, std::int32_t goal, std::int32_t origin) {
        navigable_ = navigable;
        origin_ = origin;
        goal_ = goal;
        ++ws_.dist_epoch;
        heap_.clear();
        set(goal, 0.0);
        heap_.push_back({f_key(octile(goal)), 0.0, goal, octile(goal)});
    }
    // A lower bound on the distance (px) from p to the goal, exact where the backward search
    // has been: for a pixel it has not closed, A*'s invariant (every open or unseen pixel has
    // g + octile to the origin >= the smallest f in the open list) bounds the distance from
    // below by that f minus the octile distance to the origin, which is exact along shortest
    // paths through open floor. Resuming the backward search for every pixel the forward
    // search looks at (plain RRA*) closed the whole parallelogram of shortest 8-connected paths
    // of every long leg; the bound needs no resuming. It may be inconsistent; the forward
    // search re-opens states whose arrival improves, so it stays optimal.
    double operator()(std::int32_t p) const {
        const auto s = static_cast<std::size_t>(p);
        if (ws_.closed_stamp[s] == ws_.dist_epoch) {
            return ws_.dist[s];
        }
        if (heap_.empty()) {
            return kForever; // everything that reaches the goal is closed
        }
        const double dr = std::abs(p / cols_ - goal_ / cols_);
        const double dc = std::abs(p % cols_ - goal_ % cols_);
        const double to_goal = std::max(dr, dc) + (kSqrt2 - 1.0) * std::min(dr, dc);
        return std::max(to_goal, heap_.front().f_exact - octile(p));
    }
    // The exact distance (px) from p to the goal, resuming the backward search until p is
    // closed; kForever when p cannot reach the goal.
    double exact(std::int32_t p) {
        const auto s = static_cast<std::size_t>(p);
        if (ws_.closed_stamp[s] == ws_.dist_epoch) {
            return ws_.dist[s];
        }
        while (!heap_.empty()) {
            std::pop_heap(heap_.begin(), heap_.end());
            const Entry e = heap_.back();
            heap_.pop_back();
            const auto q = static_cast<std::size_t>(e.pixel);
            if (ws_.closed_stamp[q] == ws_.dist_epoch || e.g > ws_.dist[q]) {
                continue;
            }
            ws_.closed_stamp[q] = ws_.dist_epoch;
            const int r = e.pixel / cols_, c = e.pixel % cols_;
            for (int k = 0; k < ws_.moves; ++k) {
                const int nr = r + kDr[k], nc = c + kDc[k];
                if (nr < 0 || nr >= rows_ || nc < 0 || nc >= cols_) {
                    continue;
                }
                const std::int32_t n = nr * cols_ + nc;
                const auto ns = static_cast<std::size_t>(n);
                if (navigable_[ns] == 0 || ws_.closed_stamp[ns] == ws_.dist_epoch) {
                    continue;
                }
                const double g = e.g + (k < 4 ? 1.0 : kSqrt2);
                if (ws_.dist_stamp[ns] != ws_.dist_epoch || g < ws_.dist[ns]) {
                    set(n, g);
                    heap_.push_back({f_key(g + octile(n)), g, n, g + octile(n)});
                    std::push_heap(heap_.begin(), heap_.end());
                }
            }
            if (e.pixel == p) {
                return e.g;
            }
        }
        return kForever;
    }

  private:
    struct Entry {
        std::int64_t f; // f_key of g + octile
        double g;
        std::int32_t pixel;
        double f_exact;
        bool operator<(const Entry& o) const { // min-heap; ties: deeper first
            return f != o.f ? f > o.f : g < o.g;
        }
    };
    double octile(std::int32_t p) const {
        const double dr = std::abs(p / cols_ - origin_ / cols_);
        const double dc = std::abs(p % cols_ - origin_ % cols_);
        return std::max(dr, dc) + (kSqrt2 - 1.0) * std::min(dr, dc);
    }
    void set(std::int32_t p, double g) {
        const auto s = static_cast<std::size_t>(p);
        ws_.dist_stamp[s] = ws_.dist_epoch;
        ws_.dist[s] = g;
    }

    int rows_;
    int cols_;
    Workspace& ws_;
    const std::uint8_t* navigable_ = nullptr;
    std::int32_t origin_ = 0;
    std::int32_t goal_ = 0;
    std::vector<Entry> heap_;
};

// Safe intervals, within the search's time window, of the pixels the search looked at,
// computed on first use; slot(p) + interval index names one (pixel, interval) state.
class IntervalCache {
  public:
    IntervalCache(const ObstacleIndex& index, Workspace& ws, double radius, int cols)
        : index_(index), ws_(ws), radius_(radius), cols_(cols) {}
    void reset(double lo, double hi) {
        lo_ = lo;
        hi_ = hi;
        ++ws_.cache_epoch;
        ws_.pool.clear();
        ws_.pieces.clear();
    }
    const Interval* get(std::int32_t pixel, int& count) {
        const auto s = static_cast<std::size_t>(pixel);
        if (ws_.cache_stamp[s] != ws_.cache_epoch) {
            const int cols = index_.block_cols();
            const auto block =
                static_cast<std::size_t>((pixel / cols_) / ObstacleIndex::kBlock * cols +
                                         (pixel % cols_) / ObstacleIndex::kBlock);
            if (ws_.block_stamp[block] != ws_.cache_epoch) {
                index_.candidates(static_cast<std::int32_t>(block), radius_, kMargin, lo_, hi_,
                                  scratch_pieces_);
                ws_.block_stamp[block] = ws_.cache_epoch;
                ws_.block_offset[block] = ws_.pieces.size();
                ws_.block_count[block] = scratch_pieces_.size();
                ws_.pieces.insert(ws_.pieces.end(), scratch_pieces_.begin(), scratch_pieces_.end());
            }
            index_.safe_intervals_among(ws_.pieces.data() + ws_.block_offset[block],
                                        ws_.block_count[block], pixel, radius_, kMargin, lo_, hi_,
                                        scratch_);
            ws_.cache_stamp[s] = ws_.cache_epoch;
            ws_.offset[s] = static_cast<std::int64_t>(ws_.pool.size());
            ws_.count[s] = static_cast<std::int32_t>(scratch_.size());
            ws_.pool.insert(ws_.pool.end(), scratch_.begin(), scratch_.end());
        }
        count = ws_.count[s];
        return ws_.pool.data() + ws_.offset[s];
    }
    std::int64_t slot(std::int32_t pixel) const {
        return ws_.offset[static_cast<std::size_t>(pixel)];
    }
    std::size_t slots() const { return ws_.pool.size(); }
    double hi() const { return hi_; }

  private:
    const ObstacleIndex& index_;
    Workspace& ws_;
    double radius_;
    int cols_;
    double lo_ = 0.0;
    double hi_ = kForever;
    std::vector<Interval> scratch_;
    std::vector<ObstacleIndex::Piece> scratch_pieces_;
};

struct Node {
    std::int32_t pixel;
    std::int32_t interval;
    double arrival;
    double depart_parent; // when the robot left the parent pixel
    std::int32_t parent;
};

struct LegOutcome {
    bool ok = false;
    bool out_of_time = false;
    std::vector<Knot> knots; // after the leg's first position, up to the arrival
    double arrival = 0.0;
};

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
