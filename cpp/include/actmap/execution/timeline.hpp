#pragma once
/// \file
/// A robot's timed motion on its pixel grid, as the schedule planner produces it.
///
/// Concepts:
/// - a knot is (pixel, time): the robot's centre is at the centre of `pixel` (row-major id
///   row * cols + col) at `time` seconds;
/// - between consecutive knots the centre moves on the straight line at constant speed; two
///   consecutive knots on the same pixel are a stop (a wait, or an actuation);
/// - before the first knot (time 0) the robot is at its start, after the last knot it stays
///   where it is for ever (parked).

#include <cstdint>
#include <vector>

namespace actmap::execution {

/// The robot's centre at a pixel at a time.
struct Knot {
    std::int32_t pixel = 0; ///< row * cols + col
    double time = 0.0;      ///< seconds from the start of the schedule
};

/// One robot's motion: knots in time order and where each of its stands is reached.
struct Timeline {
    /// Knots, times non-decreasing, the first at time 0 on the start pixel.
    std::vector<Knot> knots;
    /// Per stand (visit order): the index of the knot at which the robot arrives there; the
    /// next knot is on the same pixel, `dwell` seconds later (the actuation).
    std::vector<std::int32_t> arrivals;
};

} // namespace actmap::execution
