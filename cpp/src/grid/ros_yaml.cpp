#include "ros_yaml.hpp"

#include "actmap/errors.hpp"
#include "printable.hpp"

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

std::string trim(const std::string& s) {
    const auto begin = s.find_first_not_of(" \t\r");
    if (begin == std::string::npos) {
        return "";
    }
    const auto end = s.find_last_not_of(" \t\r");
    return s.substr(begin, end - begin + 1);
}

// Removes a trailing comment: a '#' at the start or after whitespace, outside quotes.
std::string strip_comment(const std::string& s) {
    char quote = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char ch = s[i];
        if (quote != 0) {
            if (ch == quote) {
                quote = 0;
            }
        } else if (ch == '"' || ch == '\'') {
            quote = ch;
        } else if (ch == '#' && (i == 0 || s[i - 1] == ' ' || s[i - 1] == '\t')) {
            return s.substr(0, i);
        }
    }
    return s;
}

class LineError {
  public:
    LineError(const std::string& path, int line, const std::string& key)
        : where_(path + ":" + std::to_string(line) + (key.empty() ? "" : " (key '" + printable(key) + "')")) {}
    [[noreturn]] void fail(const std::string& what) const { throw MapError(where_ + ": " + what); }

  private:
    std::string where_;
};

std::string unquote(const std::string& value, const LineError& err) {
    if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'')) {
        if (value.back() != value.front()) {
            err.fail("unterminated quoted string");
        }
        return value.substr(1, value.size() - 2);
    }
    if (!value.empty() && (value.front() == '"' || value.front() == '\'')) {
        err.fail("unterminated quoted string");
    }
    return value;
}

// The reader takes flat `key: value` lines only, so YAML syntax that would span lines or needs a
// full YAML parser is reported here, on its own line, as what it is: without this, `image:
// [unclosed` was taken as an image path and the file was then reported as "missing key
// resolution", pointing at the wrong problem.
void check_value_syntax(const std::string& value, const LineError& err) {
    const char first = value.front();
    if (first == '&' || first == '*') {
        err.fail("YAML syntax not supported: anchors and aliases ('" + std::string(1, first) +
                 "')");
    }
    if (first == '|' || first == '>') {
        err.fail("YAML syntax not supported: block scalars ('" + std::string(1, first) +
                 "'); write the value on this line");
    }
    if (first == '!') {
        err.fail("YAML syntax not supported: tags ('!')");
    }
    std::string open; // the flow brackets still open, innermost last
    char quote = 0;
    for (const char ch : value) {
        if (quote != 0) {
            quote = ch == quote ? 0 : quote;
        } else if (ch == '"' || ch == '\'') {
            quote = ch;
        } else if (ch == '[' || ch == '{') {
            open.push_back(ch);
        } else if (ch == ']' || ch == '}') {
            const char want = ch == ']' ? '[' : '{';
            if (open.empty() || open.back() != want) {
                err.fail(std::string("YAML syntax error: '") + ch + "' without a matching '" +
                         want + "'");
            }
            open.pop_back();
        }
    }
    if (!open.empty()) {
        err.fail(std::string("YAML syntax error: '") + open.back() +
                 "' is not closed on this line (flow collections must fit on one line)");
    }
}

double to_number(const std::string& text, const LineError& err) {
    const std::string t = trim(text);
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

} // namespace

RosMapSpec parse_ros_yaml(const std::string& path) {
    std::ifstream in(path);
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
    static const std::set<std::string> known = {"image", "resolution",  "origin",         "negate",
                                                "mode",  "free_thresh", "occupied_thresh"};
    RosMapSpec spec;
    std::set<std::string> seen;
    std::string raw;
    int line_no = 0;
    while (std::getline(in, raw)) {
        ++line_no;
        if (line_no == 1 && raw.size() >= 3 && raw.compare(0, 3, "\xEF\xBB\xBF") == 0) {
            raw.erase(0, 3); // UTF-8 byte order mark
        }
        const std::string line = trim(strip_comment(raw));
        if (line.empty() || line == "---") {
            continue;
        }
        if (raw.find_first_not_of(" \t") != 0) {
            LineError(path, line_no, "")
                .fail("indented line: only flat 'key: value' lines are "
                      "supported");
        }
        const auto colon = line.find(':');
        if (colon == std::string::npos) {
            LineError(path, line_no, "").fail("expected 'key: value', got '" + printable(line) + "'");
        }
        const std::string key = trim(line.substr(0, colon));
        const std::string value = trim(line.substr(colon + 1));
        const LineError err(path, line_no, key);
        if (known.count(key) == 0) {
            err.fail("unknown key (expected one of image, resolution, origin, negate, mode, "
                     "occupied_thresh, free_thresh)");
        }
        if (!seen.insert(key).second) {
            err.fail("key given twice");
        }
        if (value.empty()) {
            err.fail("missing value");
        }
        check_value_syntax(value, err);
        if (key == "image") {
            if (value.front() == '[' || value.front() == '{') {
                err.fail("expected an image file path, got a flow collection '" + printable(value) + "'");
            }
            spec.image = unquote(value, err);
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
            if (value.front() != '[' || value.back() != ']') {
                err.fail("expected a flow list [x, y, yaw], got '" + printable(value) + "'");
            }
            std::vector<double> items;
            std::stringstream list(value.substr(1, value.size() - 2));
            std::string item;
            while (std::getline(list, item, ',')) {
                items.push_back(to_number(item, err));
            }
            if (items.size() != 3) {
                err.fail("expected 3 numbers [x, y, yaw], got " + std::to_string(items.size()));
            }
            if (items[2] != 0.0) {
                err.fail("a rotated origin (yaw != 0) is not supported");
            }
            spec.origin_x = items[0];
            spec.origin_y = items[1];
        } else if (key == "negate") {
            const std::string v = unquote(value, err);
            if (v == "0" || v == "false" || v == "False") {
                spec.negate = false;
            } else if (v == "1" || v == "true" || v == "True") {
                spec.negate = true;
            } else {
                err.fail("expected 0 or 1, got '" + printable(v) + "'");
            }
        } else if (key == "mode") {
            spec.mode = unquote(value, err);
            if (spec.mode != "trinary" && spec.mode != "scale" && spec.mode != "raw") {
                err.fail("expected trinary, scale or raw, got '" + printable(spec.mode) + "'");
            }
        } else {
            const double v = to_number(value, err);
            if (v < 0.0 || v > 1.0) {
                err.fail("threshold must lie in [0, 1]");
            }
            (key == "free_thresh" ? spec.free_thresh : spec.occupied_thresh) = v;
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
