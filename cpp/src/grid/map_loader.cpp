#include "actmap/grid/map_loader.hpp"

#include "actmap/errors.hpp"
#include "image_occupancy.hpp"
#include "ros_yaml.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace actmap::grid {

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return ext;
}

double checked_resolution(const std::string& path, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
        throw MapError(path + ": resolution must be a finite number > 0, got " +
                       std::to_string(value));
    }
    return value;
}

double checked_threshold(const std::string& path, double value) {
    if (!(value >= 0.0 && value <= 1.0)) {
        throw MapError(path + ": threshold must lie in [0, 1], got " + std::to_string(value));
    }
    return value;
}

OccupancyMap from_image(const cv::Mat& image, const detail::PixelRule& rule, double resolution,
                        double ox, double oy, const std::string& source, double yaw = 0.0) {
    return OccupancyMap(image.rows, image.cols, detail::image_occupancy(image, rule), resolution,
                        ox, oy, source, yaw);
}

} // namespace

OccupancyMap load_image_map(const std::string& path, const LoadOptions& options) {
    const double resolution = checked_resolution(path, options.resolution.value_or(1.0));
    detail::PixelRule rule;
    rule.mode = detail::PixelMode::threshold;
    rule.occupied_thresh = checked_threshold(path, options.threshold.value_or(0.5));
    const cv::Mat image = detail::read_image(path, options.max_pixels);
    return from_image(image, rule, resolution, 0.0, 0.0, path);
}

OccupancyMap load_ros_map(const std::string& path, const LoadOptions& options) {
    const detail::RosMapSpec spec = detail::parse_ros_yaml(path);
    detail::PixelRule rule;
    rule.mode = spec.mode == "scale" ? detail::PixelMode::scale
                : spec.mode == "raw" ? detail::PixelMode::raw
                                     : detail::PixelMode::trinary;
    rule.negate = spec.negate;
    rule.unknown_is_obstacle = !options.filter_mask;
    rule.occupied_thresh =
        options.threshold ? checked_threshold(path, *options.threshold) : spec.occupied_thresh;
    rule.free_thresh = std::min(spec.free_thresh, rule.occupied_thresh);
    const double resolution =
        options.resolution ? checked_resolution(path, *options.resolution) : spec.resolution;
    cv::Mat image;
    try {
        image = detail::read_image(spec.image, options.max_pixels);
    } catch (const MapError& e) {
        throw MapError(path + ": image '" + spec.image + "': " + e.what());
    }
    OccupancyMap map =
        from_image(image, rule, resolution, spec.origin_x, spec.origin_y, path, spec.origin_yaw);
    for (const auto& warning : spec.warnings) {
        map.add_warning(warning);
    }
    return map;
}

MapFormat map_format(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".yaml" || ext == ".yml") {
        return MapFormat::ros_yaml;
    }
    if (ext == ".map") {
        return MapFormat::moving_ai;
    }
    if (ext == ".png" || ext == ".pgm" || ext == ".ppm" || ext == ".pnm" || ext == ".bmp") {
        return MapFormat::image;
    }
    throw MapError(path + ": unknown map format '" + ext +
                   "' (expected .png, .pgm, .ppm, .pnm, .bmp, .yaml, .yml or .map)");
}

OccupancyMap load_occupancy_map(const std::string& path, const LoadOptions& options) {
    switch (map_format(path)) {
    case MapFormat::ros_yaml:
        return load_ros_map(path, options);
    case MapFormat::moving_ai:
        return load_moving_ai_map(path, options);
    case MapFormat::image:
        break;
    }
    return load_image_map(path, options);
}

} // namespace actmap::grid
