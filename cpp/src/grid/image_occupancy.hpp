#pragma once
// Internal: decoding images and turning grey levels into obstacle flags (map_server's rules).
// OpenCV stays here, behind src/.

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace actmap::grid::detail {

/// How grey levels become obstacle flags.
enum class PixelMode {
    threshold, ///< plain image: obstacle where p > occupied_thresh
    trinary,   ///< ROS trinary: obstacle where p >= free_thresh (occupied or unknown)
    scale,     ///< ROS scale: obstacle where p > occupied_thresh, or unknown by alpha
    raw        ///< ROS raw: grey is occupancy in percent; > occupied_thresh*100 or > 100
};

/// The full rule applied to every pixel.
struct PixelRule {
    PixelMode mode = PixelMode::threshold;
    bool negate = false;
    double occupied_thresh = 0.5;
    double free_thresh = 0.0;
    bool unknown_is_obstacle = true; ///< false for a costmap-filter mask (LoadOptions)
};

/// Reads an image with all its channels and depth; throws MapError naming `path` when the file
/// is missing, not a regular file, unreadable, empty or of an unsupported depth/channel count,
/// and (from its header, before decoding) when it has more than `max_pixels` pixels (0: no
/// limit).
cv::Mat read_image(const std::string& path, std::int64_t max_pixels);

/// Row-major obstacle flags (0/1) of an 8- or 16-bit image with 1 to 4 channels.
std::vector<std::uint8_t> image_occupancy(const cv::Mat& image, const PixelRule& rule);

} // namespace actmap::grid::detail
