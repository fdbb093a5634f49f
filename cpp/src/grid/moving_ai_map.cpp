// The Moving AI grid benchmark format (Sturtevant 2012): a four-line header
// `type octile`, `height H`, `width W`, `map`, then H rows of W characters.
#include "actmap/grid/map_loader.hpp"

#include "actmap/errors.hpp"
#include "actmap/regular_file.hpp"
#include "printable.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace actmap::grid {

namespace {

std::string strip_cr(std::string s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) {
        s.pop_back();
    }
    return s;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
    throw MapError(path + ":" + std::to_string(line) + ": " + what);
}

int header_number(const std::string& path, int line_no, const std::string& line,
                  const std::string& key) {
    if (line.compare(0, key.size() + 1, key + " ") != 0) {
        fail(path, line_no,
             "expected '" + key + " <number>', got '" + detail::printable(line) + "'");
    }
    const std::string digits = line.substr(key.size() + 1);
    char* end = nullptr;
    const long v = std::strtol(digits.c_str(), &end, 10);
    if (digits.empty() || *end != '\0' || v <= 0 || v > 1000000) {
        fail(path, line_no,
             "expected a positive " + key + ", got '" + detail::printable(digits) + "'");
    }
    return static_cast<int>(v);
}

} // namespace

OccupancyMap load_moving_ai_map(const std::string& path, const LoadOptions& options) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw MapError(path + ": no such map file");
    }
    if (options.threshold) {
        throw MapError(path + ": a threshold does not apply to Moving AI maps (no grey levels)");
    }
    const double resolution = options.resolution.value_or(1.0);
    if (!(resolution > 0.0) || !std::isfinite(resolution)) {
        throw MapError(path + ": resolution must be a finite number > 0");
    }
    refuse_special_file<MapError>(path, "map file");
    std::ifstream in(path);
    if (!in) {
        throw MapError(path + ": cannot open map file for reading");
    }
    std::string line;
    int line_no = 0;
    auto next = [&](const char* expected) {
        if (!std::getline(in, line)) {
            fail(path, line_no + 1, std::string("unexpected end of file, expected ") + expected);
        }
        ++line_no;
        line = strip_cr(line);
    };
    next("'type octile'");
    if (line != "type octile") {
        fail(path, line_no, "expected 'type octile', got '" + detail::printable(line) + "'");
    }
    next("'height H'");
    const int height = header_number(path, line_no, line, "height");
    next("'width W'");
    const int width = header_number(path, line_no, line, "width");
    next("'map'");
    if (line != "map") {
        fail(path, line_no, "expected 'map', got '" + detail::printable(line) + "'");
    }
    // The header may claim up to 10^6 x 10^6 cells: check that the file holds them before
    // allocating (a 40-byte file asked for a terabyte). Small claims are left to the row loop,
    // which names the line where the file ends.
    const auto cells = static_cast<long long>(height) * width;
    const std::streamoff here = in.tellg();
    std::error_code size_error;
    const auto bytes = static_cast<long long>(std::filesystem::file_size(path, size_error));
    if (cells > (1LL << 31) ||
        (cells > (1LL << 20) && (here < 0 || size_error || bytes - here < cells))) {
        fail(path, line_no,
             "the header's " + std::to_string(height) + " x " + std::to_string(width) +
                 " cells do not fit " +
                 (cells > (1LL << 31) ? std::string("the 2^31 cell limit")
                                      : "the file (" + std::to_string(bytes) + " bytes)"));
    }
    std::vector<std::uint8_t> occupied(static_cast<std::size_t>(cells));
    for (int r = 0; r < height; ++r) {
        next("a map row");
        if (static_cast<int>(line.size()) != width) {
            fail(path, line_no,
                 "map row " + std::to_string(r) + " has " + std::to_string(line.size()) +
                     " cells, expected " + std::to_string(width));
        }
        for (int c = 0; c < width; ++c) {
            std::uint8_t blocked = 0;
            switch (line[c]) {
            case '.':
            case 'G':
            case 'S': // swamp: passable
                blocked = 0;
                break;
            case '@':
            case 'O':
            case 'T':
            case 'W': // water: blocked for ground robots
                blocked = 1;
                break;
            default:
                fail(path, line_no,
                     "unknown terrain '" + detail::printable(std::string(1, line[c])) +
                         "' in column " + std::to_string(c) + " (expected one of . G S @ O T W)");
            }
            occupied[static_cast<std::size_t>(r) * width + c] = blocked;
        }
    }
    while (std::getline(in, line)) {
        ++line_no;
        if (!strip_cr(line).empty()) {
            fail(path, line_no,
                 "unexpected text after the " + std::to_string(height) + " map rows");
        }
    }
    return OccupancyMap(height, width, std::move(occupied), resolution, 0.0, 0.0, path);
}

} // namespace actmap::grid
