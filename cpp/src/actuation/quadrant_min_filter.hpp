#pragma once
// The disk min-filter of eq. 8 split into the disk's four closed quarter-planes, so that line
// of sight can certify or skip each quarter of a viewer's disk on its own (line_of_sight.cpp).
//
// Why. A pixel whose disk minimum lies behind a wall needs a sweep; but behind a wall usually
// only the quarters facing the wall hide their minimum, while the others (the viewer's own
// room) have a seen minimum, which is then exact for that quarter and bounds the rest. The
// four quarter minima cost about two disk filters, and their minimum is the disk's (the
// quarters cover the disk), so they replace it.

#include <array>
#include <cstdint>
#include <functional>

namespace actmap::actuation::detail {

/// The four closed quarters of a disk around a pixel (dr, dc the offset of a pixel of it):
/// up-left (dr <= 0, dc <= 0), up-right (dr <= 0, dc >= 0), down-left, down-right. The axes
/// belong to two quarters, the centre to all four.
enum Quadrant : int { up_left = 0, up_right = 1, down_left = 2, down_right = 3 };

/// The minima by rows: for each image row t in order, on_row(t, quarters) with quarters[k]
/// pointing at the row's `cols` values of quarter k, out[k][t * cols + c] = min{values[p] :
/// values[p] >= 0, |p - q| <= radius, p in quarter k of q's disk} for q = (t, c), the type's
/// maximum when there is none (values < 0 are absent; a caller's keys stay below the
/// maximum, and then a minimum over quarters needs no test for "none"). The rows live in a
/// ring of 2 radius + 1 rows per quarter (a row is complete once the source row radius
/// below it is folded in), valid during the call only: 4 x (2a + 1) rows instead of four
/// full images, which stay in cache for the caller, who reads each row right after it is
/// made, and need no fresh pages. radius >= 0; a radius beyond the image behaves like
/// rows + cols. O(pixels x radius), vectorised like disk_min_filter.
using QuadrantRow32 = std::function<void(int, const std::array<const std::int32_t*, 4>&)>;
using QuadrantRow64 = std::function<void(int, const std::array<const std::int64_t*, 4>&)>;
void quadrant_min_filter(const std::int32_t* values, int rows, int cols, int radius,
                         const QuadrantRow32& on_row);
/// The same over 64-bit keys.
void quadrant_min_filter(const std::int64_t* values, int rows, int cols, int radius,
                         const QuadrantRow64& on_row);

} // namespace actmap::actuation::detail
