#include "actmap/actuation/line_of_sight.hpp"

#include <algorithm>
#include <cstdint>

namespace actmap::actuation {

namespace {

// Orientation of c relative to the directed line a -> b: sign of the cross product.
std::int64_t cross(std::int64_t ar, std::int64_t ac, std::int64_t br, std::int64_t bc,
                   std::int64_t cr, std::int64_t cc) {
    return (br - ar) * (cc - ac) - (bc - ac) * (cr - ar);
}

// Does the closed segment A-B meet the closed axis-aligned square [r0, r1] x [c0, c1]? All in
// doubled coordinates. Separating axes of a segment and a box: the box's two axes (bounding
// boxes overlap) and the segment's normal (the box's corners are not all strictly on one side).
bool segment_meets_square(std::int64_t ar, std::int64_t ac, std::int64_t br, std::int64_t bc,
                          std::int64_t r0, std::int64_t r1, std::int64_t c0, std::int64_t c1) {
    if (std::max(ar, br) < r0 || std::min(ar, br) > r1 || std::max(ac, bc) < c0 ||
        std::min(ac, bc) > c1) {
        return false;
    }
    int positive = 0;
    int negative = 0;
    for (const std::int64_t r : {r0, r1}) {
        for (const std::int64_t c : {c0, c1}) {
            const std::int64_t s = cross(ar, ac, br, bc, r, c);
            positive += s > 0 ? 1 : 0;
            negative += s < 0 ? 1 : 0;
        }
    }
    return positive != 4 && negative != 4;
}

} // namespace

bool segment_clear(const grid::OccupancyView& map, int r0, int c0, int r1, int c1) {
    if (!map.contains(r0, c0) || !map.contains(r1, c1)) {
        return false;
    }
    const std::int64_t ar = 2LL * r0;
    const std::int64_t ac = 2LL * c0;
    const std::int64_t br = 2LL * r1;
    const std::int64_t bc = 2LL * c1;
    for (int r = std::min(r0, r1); r <= std::max(r0, r1); ++r) {
        for (int c = std::min(c0, c1); c <= std::max(c0, c1); ++c) {
            if (map.occupied(r, c) &&
                segment_meets_square(ar, ac, br, bc, 2LL * r - 1, 2LL * r + 1, 2LL * c - 1,
                                     2LL * c + 1)) {
                return false;
            }
        }
    }
    return true;
}

} // namespace actmap::actuation
