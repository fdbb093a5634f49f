#pragma once
/// \file
/// Line of sight: a reach that respects walls (issue 10; beyond the paper, whose actuation
/// space eq. 4-8 is the navigable space dilated by a disk, i.e. through walls).
///
/// The rule (pinned by tests). A pixel q sees a pixel p when no obstacle pixel's CLOSED unit
/// square meets the segment from p's centre to q's centre. Corners count: a segment that only
/// grazes an obstacle's corner is blocked, and q and p must be free themselves. Pixels outside
/// the image never block (the segment between two pixel centres of the image stays inside
/// [0, H-1] x [0, W-1], and an outside square starts half a pixel beyond). Everything is
/// decided in integer arithmetic (doubled coordinates: centres at even, square sides at odd
/// values), never in floating point.
///
/// With `RobotModel::line_of_sight`, a pixel q is actuated when some navigable pixel p has
/// |q - p| <= actuation radius (the disk of eq. 4) and p sees q; its cost is 1 + the least BFS
/// distance over such p (eq. 8 restricted to seen pixels).
///
/// Two facts the code relies on, proved here once:
///
/// (Box) An obstacle o can block the segment p-q only when o lies in the integer bounding box
///   of p and q. The segment lies in the real box [min pr, max pr] x [min pc, max pc]; o's
///   square [or - 1/2, or + 1/2] x [oc - 1/2, oc + 1/2] meets that box only when
///   min pr - 1/2 <= or <= max pr + 1/2, i.e. (integers) min pr <= or <= max pr, and the same
///   for the columns.
///
/// (Body) If p is in C_free for body radius r (no obstacle within r of p) and |q - p| <= r,
///   then p sees q: every pixel o of the box of p and q has |o - p| <= |q - p| <= r
///   componentwise, so it is free, and by (Box) nothing else can block. Hence with an actuation
///   radius a <= r line of sight changes nothing (the paper's robots, a = r, are unaffected),
///   and L dilated by the body disk is always seen.

#include "actmap/grid/occupancy_view.hpp"

#include <atomic>
#include <cstdint>
#include <vector>

namespace actmap::actuation {

/// True when pixel (r0, c0) sees pixel (r1, c1) under the rule above: both inside the image,
/// and no obstacle pixel's closed square meets the segment between their centres (so both
/// must be free). A direct test of every obstacle in the bounding box (Box), O(box area): the
/// reference the fast sweeps are checked against, and a convenience for single queries.
bool segment_clear(const grid::OccupancyView& map, int r0, int c0, int r1, int c1);

/// Eq. 8 under line of sight, the counterpart of disk_min_filter: out(q) = min{distance(p) :
/// distance(p) >= 0, |p - q| <= radius, p sees q}, -1 when there is none (q an obstacle
/// included). `distance` is row-major over the map (-1 = not in L). The minima of the disk's
/// four quarter-planes, each with the pixel attaining it (keys packed into 32 bits when the
/// distances leave room, else 64 bits; `wide_keys` forces the 64-bit form, the two give the
/// same result; tests use it), settle most pixels by one visibility test, and a quarter that
/// hides its minimum is swept exactly.
/// Throws RobotError for a negative radius, MapError for a size mismatch or a distance on an
/// obstacle pixel (L lies in C_free). Any distance field is exact (a BFS from one start, as
/// in every actuation map, is not required). `stop` (may be null) is polled once per image
/// row: raised, GeometryStopped (actuation_map.hpp).
std::vector<std::int32_t> line_of_sight_min_filter(const grid::OccupancyView& map,
                                                   const std::vector<std::int32_t>& distance,
                                                   int radius, bool wide_keys = false,
                                                   const std::atomic<bool>* stop = nullptr);

} // namespace actmap::actuation
