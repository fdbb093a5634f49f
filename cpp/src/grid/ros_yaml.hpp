#pragma once
// Internal: a strict reader of the flat YAML subset of ROS map_server map files.

#include <string>

namespace actmap::grid::detail {

/// The keys of a map_server yaml file, with map_server's defaults for the optional ones.
struct RosMapSpec {
    std::string image;       ///< image path, resolved against the yaml's directory
    double resolution = 0.0; ///< metres per pixel (required)
    double origin_x = 0.0;   ///< origin: [x, y, yaw] (required; yaw must be 0)
    double origin_y = 0.0;
    bool negate = false;           ///< default 0
    double occupied_thresh = 0.65; ///< default 0.65
    double free_thresh = 0.196;    ///< default 0.196
    std::string mode = "trinary";  ///< trinary | scale | raw
};

/// Parses `path`: one `key: value` per line, `#` comments, blank lines; scalars may be quoted;
/// `origin` is a flow list `[x, y, yaw]`. Unknown or repeated keys, missing required keys and
/// malformed values throw MapError naming the file, line and key.
RosMapSpec parse_ros_yaml(const std::string& path);

} // namespace actmap::grid::detail
