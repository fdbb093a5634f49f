#pragma once
// Internal: what the schedule planner's single-robot search works on: its deadline, the flat
// arrays shared by every robot and leg (Workspace), the exact distance to a leg's goal
// (GoalDistance), a pixel's safe intervals for the current window (IntervalCache) and the
// search's nodes. Used by sipp_planner.hpp.

#include "actmap/execution/schedule_planner.hpp"
#include "obstacle_index.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace actmap::execution::detail {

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
inline std::int64_t f_key(double f) { return static_cast<std::int64_t>(std::llround(f * 1e6)); }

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

} // namespace actmap::execution::detail
