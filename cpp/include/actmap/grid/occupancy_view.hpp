#pragma once
/// \file
/// A non-owning view of a row-major occupancy grid (1 = obstacle, 0 = free).
///
/// The actuation code works on views so that a caller's buffer (a numpy array, an
/// `OccupancyMap`) is read in place, never copied.

#include <cstddef>
#include <cstdint>

namespace actmap::grid {

/// Row-major H x W occupancy values, one byte per pixel: non-zero = obstacle.
struct OccupancyView {
    const std::uint8_t* data = nullptr; ///< rows * cols bytes, row-major
    int rows = 0;                       ///< image rows (H)
    int cols = 0;                       ///< image columns (W)

    /// Number of pixels.
    std::size_t size() const { return static_cast<std::size_t>(rows) * cols; }
    /// True when (row, col) lies inside the image.
    bool contains(int row, int col) const {
        return row >= 0 && row < rows && col >= 0 && col < cols;
    }
    /// True when the pixel is an obstacle; (row, col) must lie inside the image.
    bool occupied(int row, int col) const {
        return data[static_cast<std::size_t>(row) * cols + col] != 0;
    }
};

} // namespace actmap::grid
