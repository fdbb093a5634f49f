#pragma once
/// \file
/// Loading occupancy maps from files: images, ROS map_server yaml, Moving AI `.map`.
///
/// Rules (map_server's, see the project's data/maps/SOURCES.md):
/// - pixel occupancy p = (max - grey) / max, where max is 255 (8-bit) or 65535 (16-bit) and grey
///   is the mean of the colour channels of RGB(A) images; `negate: 1` flips it (p = grey / max);
/// - plain images: obstacle where p > threshold (default 0.5); alpha is ignored;
/// - ROS yaml, `mode: trinary` (default): p > occupied_thresh is occupied, p < free_thresh is
///   free, anything between is unknown; unknown counts as obstacle. `mode: scale`: as trinary,
///   but pixels between the thresholds are known, partly occupied cells (free for a robot) unless
///   their alpha is below the maximum, which makes them unknown (obstacle). `mode: raw`: the grey
///   value is the occupancy in percent; values above occupied_thresh * 100 or above 100 (unknown)
///   are obstacles. The image path is relative to the yaml file; `origin: [x, y, yaw]` may carry
///   any yaw (the map is rotated by it about its lower-left corner, see occupancy_map.hpp); the
///   file is read as YAML (yaml-cpp, as map_server), so block lists work too; keys map_server
///   does not know are ignored with a warning in OccupancyMap::warnings();
/// - Moving AI `.map` (octile): '.', 'G', 'S' (swamp) are free; '@', 'O', 'T', 'W' (water) are
///   blocked; resolution 1.0 unless given, origin (0, 0).
/// Every failure throws MapError naming the file and, where there is one, the line or key.

#include "actmap/grid/load_options.hpp"
#include "actmap/grid/occupancy_map.hpp"

#include <string>

namespace actmap::grid {

/// The kinds of map file load_occupancy_map() reads.
enum class MapFormat { image, ros_yaml, moving_ai };

/// The format of `path` by its extension, case-insensitive: .png .pgm .ppm .pnm .bmp (image),
/// .yaml .yml (ROS map_server), .map (Moving AI). The one list of extensions: callers that need
/// to know a map's kind before loading it (a scenario needs a resolution for images) ask here.
/// Throws MapError naming the known extensions for any other.
MapFormat map_format(const std::string& path);

/// Loads a map file, choosing the reader by map_format(). Throws MapError on any bad input.
OccupancyMap load_occupancy_map(const std::string& path, const LoadOptions& options = {});

/// Loads an image file (grey, grey+alpha, RGB, RGBA; 8 or 16 bit) as a plain image map.
OccupancyMap load_image_map(const std::string& path, const LoadOptions& options = {});

/// Loads a ROS map_server yaml file and the image it names.
OccupancyMap load_ros_map(const std::string& path, const LoadOptions& options = {});

/// Loads a Moving AI benchmark `.map` file (octile format).
OccupancyMap load_moving_ai_map(const std::string& path, const LoadOptions& options = {});

} // namespace actmap::grid
