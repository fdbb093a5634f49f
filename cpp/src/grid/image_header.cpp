#include "image_header.hpp"

#include <array>
#include <cctype>
#include <cstring>
#include <fstream>

namespace actmap::grid::detail {

namespace {

std::uint32_t big_endian32(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
           std::uint32_t(p[3]);
}

std::int32_t little_endian32(const unsigned char* p) {
    const std::uint32_t u = std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) |
                            (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
    std::int32_t s;
    std::memcpy(&s, &u, sizeof s);
    return s;
}

/// The next decimal number of a PNM header, skipping white space and '#' comments.
std::optional<std::int64_t> pnm_number(std::istream& in) {
    int c = in.get();
    while (c != EOF) {
        if (c == '#') {
            while (c != EOF && c != '\n' && c != '\r')
                c = in.get();
        } else if (std::isspace(c)) {
            c = in.get();
        } else {
            break;
        }
    }
    if (c == EOF || !std::isdigit(c))
        return std::nullopt;
    std::int64_t value = 0;
    int digits = 0;
    while (c != EOF && std::isdigit(c)) {
        if (++digits > 12)
            return std::nullopt;
        value = value * 10 + (c - '0');
        c = in.get();
    }
    return value;
}

} // namespace

std::optional<ImageSize> image_header_size(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return std::nullopt;
    std::array<unsigned char, 26> head{};
    in.read(reinterpret_cast<char*>(head.data()), head.size());
    const std::streamsize got = in.gcount();
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (got >= 24 && std::memcmp(head.data(), png, 8) == 0 &&
        std::memcmp(head.data() + 12, "IHDR", 4) == 0) {
        return ImageSize{big_endian32(head.data() + 16), big_endian32(head.data() + 20)};
    }
    if (got >= 26 && head[0] == 'B' && head[1] == 'M') {
        const std::int64_t width = little_endian32(head.data() + 18);
        const std::int64_t height = little_endian32(head.data() + 22); // negative: top-down
        return ImageSize{width < 0 ? -width : width, height < 0 ? -height : height};
    }
    if (got >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6') {
        in.clear();
        in.seekg(2);
        const auto width = pnm_number(in);
        const auto height = width ? pnm_number(in) : std::nullopt;
        if (width && height)
            return ImageSize{*width, *height};
    }
    return std::nullopt;
}

} // namespace actmap::grid::detail
