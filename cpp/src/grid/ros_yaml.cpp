#include "ros_yaml.hpp"

#include "actmap/errors.hpp"
#include "actmap/regular_file.hpp"
#include "printable.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace actmap::grid::detail {

namespace {

// yaml-cpp marks are 0-based; messages count lines from 1, as editors do.
std::string where(const std::string& path, const YAML::Mark& mark) {
    return mark.is_null() ? path : path + ":" + std::to_string(mark.line + 1);
}

class KeyError {
  public:
    KeyError(const std::string& path, const YAML::Node& node, const std::string& key)
        : where_(where(path, node.Mark()) + " (key '" + printable(key) + "')") {}
    [[noreturn]] void fail(const std::string& what) const { throw MapError(where_ + ": " + what); }

  private:
    std::string where_;
};

std::string scalar(const YAML::Node& value, const KeyError& err) {
    if (!value.IsScalar()) {
        err.fail("expected a single value");
    }
    return value.Scalar();
}

// Numbers as map_server reads them (yaml-cpp's as<double>), but strict: the whole scalar must
// be a finite number.
double to_number(const YAML::Node& value, const KeyError& err) {
    if (!value.IsScalar()) {
        err.fail("expected a number");
    }
    const std::string t = value.Scalar();
    if (t.empty()) {
        err.fail("expected a number, got nothing");
    }
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) {
        err.fail("expected a number, got '" + printable(t) + "'");
    }
    return v;
}

std::string read_text(const std::string& path) {
    refuse_special_file<MapError>(path, "map yaml");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw MapError(path + ": cannot open map yaml for reading");
    }
    // A map_server file is a few hundred bytes; a huge one is not a map file and is not read.
    constexpr std::uintmax_t max_bytes = 1u << 20;
    std::error_code size_error;
    const std::uintmax_t bytes = std::filesystem::file_size(path, size_error);
    if (!size_error && bytes > max_bytes) {
        throw MapError(path + ": map yaml of " + std::to_string(bytes) +
                       " bytes is larger than the 1 MiB limit");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

RosMapSpec parse_ros_yaml(const std::string& path) {
    const std::string text = read_text(path);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw MapError(where(path, e.mark) + ": not valid YAML: " + printable(e.msg));
    }
    if (!root.IsMap()) {
        throw MapError(where(path, root.Mark()) +
                       ": expected a mapping of 'key: value' lines (image, resolution, origin, "
                       "...)");
    }
    RosMapSpec spec;
    std::set<std::string> seen;
    // Iterating the node (not indexing it) sees every pair, so a repeated key is caught.
    for (const auto& pair : root) {
        if (!pair.first.IsScalar()) {
            throw MapError(where(path, pair.first.Mark()) + ": expected a plain key");
        }
        const std::string key = pair.first.Scalar();
        const YAML::Node& value = pair.second;
        const KeyError err(path, pair.first, key);
        if (!seen.insert(key).second) {
            err.fail("key given twice");
        }
        if (value.IsNull()) {
            err.fail("missing value");
        }
        if (key == "image") {
            spec.image = scalar(value, err);
            if (spec.image.empty()) {
                err.fail("empty image path");
            }
            // The path reappears in every later message about the image.
            if (!is_printable(spec.image)) {
                err.fail("image path is not UTF-8 text without control characters: '" +
                         printable(spec.image) + "'");
            }
        } else if (key == "resolution") {
            spec.resolution = to_number(value, err);
            if (!(spec.resolution > 0.0)) {
                err.fail("resolution must be > 0");
            }
        } else if (key == "origin") {
            if (!value.IsSequence()) {
                err.fail("expected a list [x, y, yaw] (a flow list or '- ' lines), got '" +
                         (value.IsScalar() ? printable(value.Scalar()) : std::string("a mapping")) +
                         "'");
            }
            std::vector<double> items;
            for (const auto& item : value) {
                items.push_back(to_number(item, err));
            }
            if (items.size() != 3) {
                err.fail("expected 3 numbers [x, y, yaw], got " + std::to_string(items.size()));
            }
            spec.origin_x = items[0];
            spec.origin_y = items[1];
            spec.origin_yaw = items[2];
        } else if (key == "negate") {
            const std::string v = scalar(value, err);
            if (v == "0" || v == "false" || v == "False") {
                spec.negate = false;
            } else if (v == "1" || v == "true" || v == "True") {
                spec.negate = true;
            } else {
                err.fail("expected 0 or 1, got '" + printable(v) + "'");
            }
        } else if (key == "mode") {
            spec.mode = scalar(value, err);
            if (spec.mode != "trinary" && spec.mode != "scale" && spec.mode != "raw") {
                err.fail("expected trinary, scale or raw, got '" + printable(spec.mode) + "'");
            }
        } else if (key == "free_thresh" || key == "occupied_thresh") {
            const double v = to_number(value, err);
            if (v < 0.0 || v > 1.0) {
                err.fail("threshold must lie in [0, 1]");
            }
            (key == "free_thresh" ? spec.free_thresh : spec.occupied_thresh) = v;
        } else {
            // map_server reads only the keys it knows; files from other tools carry more.
            spec.warnings.push_back(where(path, pair.first.Mark()) + ": unknown key '" +
                                    printable(key) +
                                    "' ignored (known: image, resolution, origin, negate, mode, "
                                    "occupied_thresh, free_thresh)");
        }
    }
    for (const char* required : {"image", "resolution", "origin"}) {
        if (seen.count(required) == 0) {
            throw MapError(path + ": missing required key '" + required + "'");
        }
    }
    if (spec.free_thresh > spec.occupied_thresh) {
        throw MapError(path + ": free_thresh (" + std::to_string(spec.free_thresh) +
                       ") is above occupied_thresh (" + std::to_string(spec.occupied_thresh) + ")");
    }
    const std::filesystem::path image(spec.image);
    if (image.is_relative()) {
        spec.image =
            (std::filesystem::path(path).parent_path() / image).lexically_normal().string();
    }
    return spec;
}

} // namespace actmap::grid::detail
