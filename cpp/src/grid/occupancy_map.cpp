#include "actmap/grid/occupancy_map.hpp"

#include "actmap/errors.hpp"

#include <cmath>

namespace actmap::grid {

OccupancyMap::OccupancyMap(int rows, int cols, std::vector<std::uint8_t> occupied,
                           double resolution, double origin_x, double origin_y, std::string source)
    : rows_(rows), cols_(cols), occupied_(std::move(occupied)), resolution_(resolution),
      origin_x_(origin_x), origin_y_(origin_y), source_(std::move(source)) {
    if (rows_ <= 0 || cols_ <= 0) {
        throw MapError(source_ + ": empty map (" + std::to_string(rows_) + " x " +
                       std::to_string(cols_) + " px)");
    }
    if (occupied_.size() != static_cast<std::size_t>(rows_) * cols_) {
        throw MapError(source_ + ": " + std::to_string(occupied_.size()) +
                       " occupancy values for a " + std::to_string(rows_) + " x " +
                       std::to_string(cols_) + " map");
    }
    if (!(resolution_ > 0.0) || !std::isfinite(resolution_)) {
        throw MapError(source_ + ": resolution must be a finite number > 0, got " +
                       std::to_string(resolution_));
    }
    if (!std::isfinite(origin_x_) || !std::isfinite(origin_y_)) {
        throw MapError(source_ + ": origin must be finite");
    }
    // Normalise to 0/1 so that views of the buffer are valid numpy booleans.
    for (auto& v : occupied_) {
        v = v != 0 ? 1 : 0;
    }
}

std::pair<long long, long long> OccupancyMap::world_to_pixel(double x, double y) const {
    const double col = std::floor((x - origin_x_) / resolution_);
    const double up = std::floor((y - origin_y_) / resolution_);
    // Converting NaN or a double beyond the range of long long is undefined behaviour (a NaN
    // start used to come out as a huge negative pixel); 2^62 leaves room for rows - 1 - up.
    constexpr double limit = 4611686018427387904.0; // 2^62
    if (!(std::fabs(col) < limit) || !(std::fabs(up) < limit)) {
        throw MapError(source_ + ": world point (" + std::to_string(x) + ", " +
                       std::to_string(y) + ") has no pixel (not finite or out of range)");
    }
    return {static_cast<long long>(rows_) - 1 - static_cast<long long>(up),
            static_cast<long long>(col)};
}

std::pair<double, double> OccupancyMap::pixel_to_world(long long row, long long col) const {
    const double x = origin_x_ + (static_cast<double>(col) + 0.5) * resolution_;
    const double up = static_cast<double>(static_cast<long long>(rows_) - 1 - row);
    return {x, origin_y_ + (up + 0.5) * resolution_};
}

} // namespace actmap::grid
