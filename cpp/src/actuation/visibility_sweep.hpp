#pragma once
// Exact visibility from one pixel within a radius, by octant sweeps over slope intervals: the
// engine behind line of sight in the actuation map (cost) and the waypoint grid (reach). The
// rule and the (Box)/(Body) lemmas are in actmap/actuation/line_of_sight.hpp.
//
// Why this algorithm. Line of sight is exact and per viewer, and the cost of q is a minimum
// over the navigable pixels q sees, so the work is organised around the viewer q (the
// "seer" side is not prunable to L's boundary: in an open room with the start far to the left,
// the best seer of a pixel just right of L lies on the rim of q's disk, inside L). Per viewer,
// the disk is cut into 8 octants and swept row by row outward (the disk min-filter cuts it into
// rows too). A row holds the pixels at one major-axis distance u; what blocks them is a union
// of closed slope intervals, one per obstacle run of the rows before. The sweep keeps that
// union as a short sorted list of exact rationals and hands the visible stretches of each row
// (contiguous pixels) to a visitor, which scans them (a min, a mark) and may stop the sweep.
// Cost per viewer: O(runs) interval work plus the visible pixels themselves, at most O(a^2);
// an octant stops as soon as its whole slope range is blocked (behind a wall nothing is
// touched). Callers skip the viewers that provably need no sweep (see actuation_map.cpp).
//
// Octant geometry. In octant coordinates a target is (u, v) with u >= 1 the major-axis offset
// and 0 <= v <= u the minor one; eight sign/axis choices cover every offset but (0, 0) (axes
// and diagonals twice, harmless for a min or a mark). The segment from (0, 0) to (u, v) is
// x = s * y with slope s = v / u in [0, 1], y in [0, u]. In doubled coordinates an obstacle
// (ou, ov) is the square [2ou - 1, 2ou + 1] x [2ov - 1, 2ov + 1]. Cases:
// - ou >= 1 and the target's u > ou: the segment crosses the square's whole depth range, so it
//   meets the square iff the ray of slope s does: s in the closed interval
//   [lo, hi], lo = (2ov - 1) / (2ou + 1) if 2ov - 1 >= 0 else (2ov - 1) / (2ou - 1),
//   hi = (2ov + 1) / (2ou - 1) (ov >= 0 here). A run ov = v1..v2 of one row blocks the union
//   [lo(v1), hi(v2)] (consecutive intervals overlap: hi(v) >= lo(v + 1)). Only 0 <= ov <=
//   ou + 1 can reach slopes in [0, 1] (ov = -1 gives hi < 0, ov >= ou + 2 gives lo > 1).
// - same row, u = ou: the segment's part y in [u - 1/2, u] spans x in [v - v/(2u), v], which
//   meets only the target's own square, and the square of (u, v - 1) exactly when v = u (the
//   corner (u - 1/2, u - 1/2)): the diagonal corner rule.
// - ou = 0 (the viewer's own row): y in [0, 1/2] spans x in [0, s/2], which meets (0, 1)'s
//   square only at s = 1 (a corner again): the interval [1, 1].
// - rows ou > u lie beyond the segment.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace actmap::actuation::detail {

/// One visible stretch of pixels: image row `fixed`, columns [lo, hi] (along_row), or image
/// column `fixed`, rows [lo, hi].
struct Span {
    bool along_row;
    int fixed;
    int lo;
    int hi;
};

/// Sweeps over a caller's row-major occupancy grid (non-zero = obstacle), read in place.
/// Octant lines are image rows or columns; columns are read with a stride, which stays cheap
/// because one sweep touches only its (2a + 1)-square window.
class VisibilitySweep {
  public:
    VisibilitySweep(const std::uint8_t* occupied, int rows, int cols)
        : rows_(rows), cols_(cols), occ_(occupied),
          row_count_(static_cast<std::size_t>(rows) * (cols + 1), 0),
          col_count_(static_cast<std::size_t>(cols) * (rows + 1), 0) {
        blocked_.reserve(16);
        // Obstacles before each position of each row and column: a line stretch without any
        // is skipped in O(1) (most stretches, even next to a wall).
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < cols; ++c) {
                const std::int32_t o = occupied[static_cast<std::size_t>(r) * cols + c] != 0;
                row_count_[static_cast<std::size_t>(r) * (cols + 1) + c + 1] =
                    row_count_[static_cast<std::size_t>(r) * (cols + 1) + c] + o;
                col_count_[static_cast<std::size_t>(c) * (rows + 1) + r + 1] =
                    col_count_[static_cast<std::size_t>(c) * (rows + 1) + r] + o;
            }
        }
    }

    int rows() const { return rows_; }
    int cols() const { return cols_; }
    bool occupied(int r, int c) const {
        return occ_[static_cast<std::size_t>(r) * cols_ + c] != 0;
    }

    /// Calls visit(span) for the stretches of pixels within `radius` of (row, col) whose
    /// segment to the viewer meets no obstacle square other than, possibly, the target's own
    /// (its own pixel first, as a one-pixel span). So a stretch holds every seen pixel and, in
    /// addition, obstacle pixels (never seen: their own square blocks), which visitors skip
    /// because they look only at pixels of L. visit returns true to stop; sweep returns true
    /// when stopped. `half` holds disk_half_width(radius, d) for d = 0..radius. A viewer on
    /// an obstacle sees nothing.
    template <typename Visit>
    bool sweep(int row, int col, int radius, const std::vector<int>& half, Visit&& visit) {
        if (occupied(row, col)) {
            return false;
        }
        if (visit(Span{true, row, col, col})) {
            return true;
        }
        for (int octant = 0; octant < 8; ++octant) {
            if (sweep_octant(row, col, radius, half, octant, visit)) {
                return true;
            }
        }
        return false;
    }

    /// Does (r0, c0) see (r1, c1)? One exact walk along the segment's major axis, O(|dr| + |dc|):
    /// in octant form (0, 0) -> (u, v), 0 <= v <= u, line i's part of the segment,
    /// y in [i - 1/2, i + 1/2] clipped to [0, u], spans x in [v(2i - 1)/(2u), v(2i + 1)/(2u)]
    /// (clipped likewise), so it meets the squares of minor indices
    /// ceil((v(2i - 1) - u) / (2u)) .. floor((v(2i + 1) + u) / (2u)) (0 at i = 0, v at i = u).
    bool sees(int r0, int c0, int r1, int c1) const {
        const int dr = r1 - r0;
        const int dc = c1 - c0;
        const bool major_row = std::abs(dr) >= std::abs(dc);
        const int u = major_row ? std::abs(dr) : std::abs(dc);
        const int v = major_row ? std::abs(dc) : std::abs(dr);
        const int su = (major_row ? dr : dc) < 0 ? -1 : 1;
        const int sv = (major_row ? dc : dr) < 0 ? -1 : 1;
        const int length = major_row ? cols_ : rows_;
        const int line0 = major_row ? r0 : c0;
        const int base = major_row ? c0 : r0;
        const std::ptrdiff_t line_step = major_row ? cols_ : 1; // next line
        const std::ptrdiff_t pos_step = major_row ? 1 : cols_;  // next position along a line
        if (u == 0) {
            return !occupied(r0, c0);
        }
        const std::int64_t two_u = 2LL * u;
        for (int i = 0; i <= u; ++i) {
            const std::int64_t jmin = i == 0 ? 0 : ceil_div(std::int64_t{v} * (2 * i - 1) - u, two_u);
            const std::int64_t jmax =
                i == u ? v : floor_div(std::int64_t{v} * (2 * i + 1) + u, two_u);
            const std::uint8_t* line = occ_ + (line0 + su * i) * line_step;
            for (std::int64_t j = jmin; j <= jmax; ++j) {
                const std::int64_t pos = base + sv * j;
                if (pos >= 0 && pos < length && line[pos * pos_step] != 0) {
                    return false;
                }
            }
        }
        return true;
    }

  private:
    struct Frac {
        std::int64_t n;
        std::int64_t d; // > 0
    };
    static bool less(const Frac& a, const Frac& b) { return a.n * b.d < b.n * a.d; }
    static std::int64_t floor_div(std::int64_t a, std::int64_t b) { // b > 0
        return a >= 0 ? a / b : -((-a + b - 1) / b);
    }
    static std::int64_t ceil_div(std::int64_t a, std::int64_t b) { // b > 0
        return a >= 0 ? (a + b - 1) / b : -((-a) / b);
    }
    // An interval end n/d and, for the current line u, floor(n u / d) = f with remainder rem,
    // stepped to the next line without a division: slopes outside [0, 1] are clamped
    // (`open`: a lower end <= 0 blocks from v = 0, an upper end >= 1 up to v = u), so
    // 0 < n < d and one subtraction carries.
    struct End {
        Frac value;
        bool open;
        std::int64_t f;
        std::int64_t rem;
        void start(int u) {
            if (!open) {
                f = floor_div(value.n * u, value.d);
                rem = value.n * u - f * value.d;
            }
        }
        void step() {
            if (!open) {
                rem += value.n;
                if (rem >= value.d) {
                    rem -= value.d;
                    ++f;
                }
            }
        }
    };
    struct Interval {
        End lo;
        End hi;
    };

    // Adds [lo, hi] to the sorted, disjoint list of closed intervals, merging overlaps; the
    // merged ends keep their stepped state.
    void block(const End& lo_end, const End& hi_end) {
        auto& list = blocked_;
        End lo = lo_end;
        End hi = hi_end;
        std::size_t i = 0;
        while (i < list.size() && less(list[i].hi.value, lo.value)) {
            ++i;
        }
        std::size_t j = i;
        while (j < list.size() && !less(hi.value, list[j].lo.value)) {
            if (less(list[j].lo.value, lo.value)) {
                lo = list[j].lo;
            }
            if (less(hi.value, list[j].hi.value)) {
                hi = list[j].hi;
            }
            ++j;
        }
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(i),
                   list.begin() + static_cast<std::ptrdiff_t>(j));
        list.insert(list.begin() + static_cast<std::ptrdiff_t>(i), Interval{lo, hi});
    }

    // An obstacle run v1..v2 of line ou blocks [lo(v1), hi(v2)] for the lines from ou + 1 on.
    void block_run(int ou, int v1, int v2) {
        End lo{v1 >= 1 ? Frac{2LL * v1 - 1, 2LL * ou + 1} : Frac{2LL * v1 - 1, 2LL * ou - 1},
               v1 < 1, 0, 0};
        End hi{Frac{2LL * v2 + 1, 2LL * ou - 1}, 2LL * v2 + 1 >= 2LL * ou - 1, 0, 0};
        lo.start(ou + 1);
        hi.start(ou + 1);
        block(lo, hi);
    }

    bool fully_blocked() const {
        return blocked_.size() == 1 && blocked_[0].lo.open && blocked_[0].hi.open;
    }

    template <typename Visit>
    bool sweep_octant(int row, int col, int radius, const std::vector<int>& half, int octant,
                      Visit& visit) {
        const bool major_row = octant < 4;      // u runs along image rows (lines are rows)
        const int sm = (octant & 1) ? -1 : 1;   // sign of the major offset
        const int sn = (octant & 2) ? -1 : 1;   // sign of the minor offset
        const int line0 = major_row ? row : col; // the viewer's line index
        const int base = major_row ? col : row;  // the viewer's position along lines
        const int n_lines = major_row ? rows_ : cols_;
        const int length = major_row ? cols_ : rows_;
        const std::ptrdiff_t line_step = major_row ? cols_ : 1;
        const std::ptrdiff_t pos_step = major_row ? 1 : cols_;
        // Along a line, v >= 0 maps to position base + sn * v, which must stay in the image.
        const int v_room = sn > 0 ? length - 1 - base : base;
        blocked_.clear();
        // The viewer's own line: (0, 1) blocks the diagonal s = 1 by its corner.
        if (v_room >= 1 && occ_[line0 * line_step + (base + sn) * pos_step] != 0) {
            End one{Frac{1, 1}, false, 0, 0};
            one.start(1);
            block(one, End{Frac{1, 1}, true, 0, 0});
        }
        for (int u = 1; u <= radius; ++u) {
            const int line = line0 + sm * u;
            if (line < 0 || line >= n_lines) {
                return false;
            }
            const std::uint8_t* occ = occ_ + line * line_step; // position p at occ[p * pos_step]
            const int vmax = std::min({u, half[u], v_room});
            // Visible v: [0, vmax] minus the blocked intervals, minus the diagonal corner rule.
            int v = 0;
            auto emit = [&](int v0, int v1) {
                if (v0 > v1) {
                    return false;
                }
                const int p0 = base + sn * v0;
                const int p1 = base + sn * v1;
                return visit(Span{major_row, line, std::min(p0, p1), std::max(p0, p1)});
            };
            const bool diagonal_blocked =
                vmax == u && occ[(base + sn * (u - 1)) * pos_step] != 0; // corner of (u, u)
            for (const auto& iv : blocked_) {
                if (v > vmax) {
                    break;
                }
                const std::int64_t b0 = iv.lo.open ? 0 : iv.lo.f + (iv.lo.rem > 0 ? 1 : 0);
                const std::int64_t b1 = iv.hi.open ? u : iv.hi.f;
                if (b0 > b1 || b1 < v) {
                    continue;
                }
                const int end = static_cast<int>(std::min<std::int64_t>(b0 - 1, vmax));
                if (emit(v, diagonal_blocked && end == u ? end - 1 : end)) {
                    return true;
                }
                v = static_cast<int>(std::max<std::int64_t>(v, b1 + 1));
            }
            if (v <= vmax && emit(v, diagonal_blocked ? vmax - 1 : vmax)) {
                return true;
            }
            if (u == radius) {
                break;
            }
            for (auto& iv : blocked_) {
                iv.lo.step();
                iv.hi.step();
            }
            // This line's obstacle runs with 0 <= v <= u + 1 block the lines beyond.
            const int vscan = std::min(u + 1, v_room);
            const int lo = sn > 0 ? base : base - vscan;
            const int hi = sn > 0 ? base + vscan : base;
            const std::int32_t* count =
                major_row ? row_count_.data() + static_cast<std::size_t>(line) * (cols_ + 1)
                          : col_count_.data() + static_cast<std::size_t>(line) * (rows_ + 1);
            for (int p = count[hi + 1] == count[lo] ? hi + 1 : lo; p <= hi; ++p) {
                if (occ[p * pos_step] == 0) {
                    continue;
                }
                const int start = p;
                while (p + 1 <= hi && occ[(p + 1) * pos_step] != 0) {
                    ++p;
                }
                int v1 = sn * (start - base);
                int v2 = sn * (p - base);
                if (v1 > v2) {
                    std::swap(v1, v2);
                }
                block_run(u, v1, v2);
            }
            if (fully_blocked()) {
                return false;
            }
        }
        return false;
    }

    int rows_;
    int cols_;
    const std::uint8_t* occ_;
    std::vector<std::int32_t> row_count_; // per row: cols + 1 prefix counts of obstacles
    std::vector<std::int32_t> col_count_; // per column: rows + 1 prefix counts
    std::vector<Interval> blocked_;
};

} // namespace actmap::actuation::detail
