#pragma once
/// \file
/// An occupancy map: a boolean obstacle grid with its place in the world.
///
/// Concepts:
/// - pixels are addressed (row, col), row 0 at the top of the image, row-major storage;
/// - `resolution` is metres per pixel, `origin` the world (x, y) of the lower-left corner of the
///   lower-left pixel (ROS map_server convention: x to the right, y up) and `yaw` the rotation of
///   the image about that corner (radians, counter-clockwise; map_server's `origin: [x, y, yaw]`);
/// - the image frame: a point's local coordinates (u, v) are metres from the lower-left corner
///   along the image's columns and up its rows; world = T * (u, v), T the 2-D rigid transform
///   (Eigen::Isometry2d) of rotation yaw and translation origin. It is held here, once: every
///   world output of the project goes through pixel_to_world / world_to_pixel;
/// - pinned conversion: the world point p lies in pixel
///   col = floor(u / res), row = H - 1 - floor(v / res), (u, v) = T^-1 * p;
///   with yaw = 0 this is col = floor((x - ox) / res), row = H - 1 - floor((y - oy) / res)
///   exactly (same floating-point operations); a pixel's world point is its centre.

#include "actmap/grid/occupancy_view.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace actmap::grid {

/// A boolean obstacle grid (true = obstacle) with resolution, origin and source description.
class OccupancyMap {
  public:
    /// Builds a map from row-major obstacle flags (non-zero = obstacle); throws MapError when
    /// the grid is empty, `occupied` has not rows * cols entries, the resolution is not > 0 or
    /// the origin or yaw is not finite.
    OccupancyMap(int rows, int cols, std::vector<std::uint8_t> occupied, double resolution = 1.0,
                 double origin_x = 0.0, double origin_y = 0.0, std::string source = "array",
                 double yaw = 0.0);

    /// Image rows (H).
    int rows() const { return rows_; }
    /// Image columns (W).
    int cols() const { return cols_; }
    /// Metres per pixel.
    double resolution() const { return resolution_; }
    /// World x of the lower-left corner of the map.
    double origin_x() const { return origin_x_; }
    /// World y of the lower-left corner of the map.
    double origin_y() const { return origin_y_; }
    /// Rotation of the image about its lower-left corner, radians (counter-clockwise).
    double yaw() const { return yaw_; }
    /// The map -> world rigid transform: world = map_to_world() * (u, v), (u, v) in metres from
    /// the lower-left corner along the image's columns and rows.
    const Eigen::Isometry2d& map_to_world() const { return map_to_world_; }
    /// Messages about the file that did not stop loading it (e.g. unknown ROS yaml keys, which
    /// map_server ignores too); library code never prints, the caller decides.
    const std::vector<std::string>& warnings() const { return warnings_; }
    /// Appends a warning (see warnings()).
    void add_warning(std::string message) { warnings_.push_back(std::move(message)); }
    /// Where the map came from (a file path, or "array").
    const std::string& source() const { return source_; }
    /// Row-major obstacle flags, 0 or 1, rows * cols bytes.
    const std::vector<std::uint8_t>& occupied() const { return occupied_; }
    /// True when the pixel is an obstacle; (row, col) must lie inside the map.
    bool is_occupied(int row, int col) const {
        return occupied_[static_cast<std::size_t>(row) * cols_ + col] != 0;
    }
    /// True when (row, col) lies inside the map.
    bool contains(int row, int col) const {
        return row >= 0 && row < rows_ && col >= 0 && col < cols_;
    }
    /// A non-owning view of the obstacle grid, valid while this map lives.
    OccupancyView view() const { return OccupancyView{occupied_.data(), rows_, cols_}; }

    /// The pixel (row, col) holding the world point (x, y) (pinned rule in the file overview);
    /// the result may lie outside the map (check with contains()). Throws MapError when x or y
    /// is not finite or the pixel lies beyond +-2^62.
    std::pair<long long, long long> world_to_pixel(double x, double y) const;
    /// The world point (x, y) of the centre of pixel (row, col).
    std::pair<double, double> pixel_to_world(long long row, long long col) const;
    /// The world point of fractional image coordinates (row, col), pixel centres at integers
    /// (a point on a path between two centres); pixel_to_world is its integer case.
    std::pair<double, double> image_point_to_world(double row, double col) const;

  private:
    int rows_;
    int cols_;
    std::vector<std::uint8_t> occupied_;
    double resolution_;
    double origin_x_;
    double origin_y_;
    double yaw_;
    Eigen::Isometry2d map_to_world_;
    std::string source_;
    std::vector<std::string> warnings_;
};

} // namespace actmap::grid
