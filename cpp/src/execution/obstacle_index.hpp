#pragma once
// Internal: the robots already planned, as moving disks, and the safe intervals they leave at
// a pixel for the robot being planned.

#include "actmap/execution/timeline.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace actmap::execution::detail {

constexpr double kForever = std::numeric_limits<double>::infinity();

/// A closed time interval [begin, end]; end may be kForever.
struct Interval {
    double begin = 0.0;
    double end = kForever;
};

/// Moving disks in a bucket grid: each timeline becomes linear pieces (a -> b during [t0, t1],
/// or parked at a from t0 for ever), split so that no piece is longer than a bucket.
class ObstacleIndex {
  public:
    ObstacleIndex(int rows, int cols);

    /// Adds a planned robot of radius `radius` (px) moving along `timeline`.
    void add(const Timeline& timeline, double radius);
    /// Adds a robot of radius `radius` standing at `pixel` for all time.
    void add_static(std::int32_t pixel, double radius);
    /// The safe intervals of `pixel` for a robot of radius `radius`: the times at which every
    /// indexed centre lies at least radius + its radius + `margin` away, ascending, disjoint.
    void safe_intervals(std::int32_t pixel, double radius, double margin,
                        std::vector<Interval>& out) const;
    /// True when nothing is indexed.
    bool empty() const { return pieces_.empty(); }

  private:
    struct Piece {
        double ar, ac, br, bc; // endpoints (row, col) in pixels
        double t0, t1;         // t1 = kForever for a parked piece (then a == b)
        double radius;
    };
    void insert(const Piece& piece);

    int rows_;
    int cols_;
    int bucket_;
    int bucket_rows_;
    int bucket_cols_;
    double max_radius_ = 0.0;
    std::vector<Piece> pieces_;
    std::vector<std::vector<std::int32_t>> buckets_;
    mutable std::vector<Interval> scratch_;
};

} // namespace actmap::execution::detail
