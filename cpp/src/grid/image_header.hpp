#pragma once
// Internal: an image's width and height read from its header alone, so that an image too large
// to decode is refused before its pixels are allocated (a 466 KB PNG can decode to 400 Mpx).

#include <cstdint>
#include <optional>
#include <string>

namespace actmap::grid::detail {

/// Width and height of an image file.
struct ImageSize {
    std::int64_t width = 0;
    std::int64_t height = 0;
};

/// The size a PNG, BMP or PNM (P1-P6) file's header declares; nullopt when the header is not
/// one of these or is cut short (the decoder then reports the file itself).
std::optional<ImageSize> image_header_size(const std::string& path);

} // namespace actmap::grid::detail
