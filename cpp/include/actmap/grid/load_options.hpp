#pragma once
/// \file
/// Options of `load_occupancy_map`.

#include <cstdint>
#include <optional>

namespace actmap::grid {

/// What the caller may override when loading a map file.
struct LoadOptions {
    /// Metres per pixel. Images and Moving AI maps: 1.0 when not given. ROS yaml: the file's
    /// `resolution` unless given here.
    std::optional<double> resolution;
    /// Occupancy threshold in [0, 1]: a pixel is an obstacle when its occupancy p is above it.
    /// Images: 0.5 when not given. ROS yaml: overrides the file's `occupied_thresh`. Moving AI
    /// maps have no grey levels: giving a threshold for them is a MapError.
    std::optional<double> threshold;
    /// Read the file as a costmap-filter mask (Nav2's convention, e.g. a keepout mask), not as
    /// a map: a pixel is set where its occupancy exceeds occupied_thresh, in every mode, and
    /// unknown pixels (trinary's between the thresholds, scale's transparent ones, raw's above
    /// 100) are not set. A map instead counts unknown as obstacle.
    bool filter_mask = false;
    /// Images (and a ROS yaml's image): the most pixels (width x height, read from the header
    /// before decoding) an image may have; larger ones are a MapError. Decoding and the
    /// actuation maps need tens of bytes per pixel and robot, so an unbounded image could take
    /// all memory. 0: no limit.
    std::int64_t max_pixels = default_max_pixels;
    /// The default of `max_pixels`: 25 Mpx (e.g. 5000 x 5000).
    static constexpr std::int64_t default_max_pixels = 25'000'000;
};

} // namespace actmap::grid
