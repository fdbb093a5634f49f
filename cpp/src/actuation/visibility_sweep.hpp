#pragma once
// Exact visibility from one pixel within a radius, by half-plane sweeps over slope intervals:
// the engine behind line of sight in the actuation map (cost) and the waypoint grid (reach).
// The rule and the (Box)/(Body) lemmas are in actmap/actuation/line_of_sight.hpp.
//
// Why this algorithm. Line of sight is exact and per viewer, and the cost of q is a minimum
// over the navigable pixels q sees, so the work is organised around the viewer q (the "seer"
// side is not prunable to L's boundary: in an open room with the start far to the left, the
// best seer of a pixel just right of L lies on the rim of q's disk, inside L; a test pins it).
// Per viewer, the disk is cut into 4 quarter-planes, one per direction of the major axis
// (|v| <= u), and each is swept line by line outward (the disk min-filter cuts the disk into
// rows too). A line holds the pixels at one major-axis distance u; what blocks them is a union
// of closed slope intervals, one per obstacle run of the lines before. The sweep keeps that
// union as a short sorted list of exact rationals and hands the visible stretches of each line
// (contiguous pixels) to a visitor, which scans them (a min, a mark) and may stop the sweep.
// Cost per viewer: O(runs) interval work plus the visible pixels themselves, at most O(a^2);
// a quarter stops as soon as its whole slope range is blocked (behind a wall nothing is
// touched). Callers skip the viewers that provably need no sweep (see line_of_sight.cpp).
// Each visible stretch is handed over whole: a visitor taking a minimum scans it in vectors
// of 8 (line_of_sight.cpp), a few instructions per stretch, less than working out which of
// its pixels could be skipped (an earlier version handed over only the rim of the visible
// set, and took 20 % more instructions at reach 25, 28 % more at reach 50). Obstacle runs
// are found by jumps along next-change tables, so a line costs its runs, not its length.
//
// Geometry. In quarter coordinates a target is (u, v) with u >= 1 the major-axis offset and
// -u <= v <= u the minor one; the four quarters cover every offset but (0, 0) (the diagonals
// twice, harmless for a min or a mark). The segment from (0, 0) to (u, v) is x = s * y with
// slope s = v / u in [-1, 1], y in [0, u]. In doubled coordinates an obstacle (ou, ov) is the
// square [2ou - 1, 2ou + 1] x [2ov - 1, 2ov + 1]. Cases:
// - ou >= 1 and the target's u > ou: the segment crosses the square's whole depth range
//   y in [ou - 1/2, ou + 1/2], so it meets the square iff the ray of slope s does: for a given
//   y, s in [(ov - 1/2) / y, (ov + 1/2) / y]; over the depth range (connected) the closed
//   interval [lo, hi], lo = (2ov - 1) / (2ou + 1) if 2ov - 1 >= 0 else (2ov - 1) / (2ou - 1),
//   hi = (2ov + 1) / (2ou - 1) if 2ov + 1 >= 0 else (2ov + 1) / (2ou + 1). A run ov = v1..v2
//   of one line blocks the union [lo(v1), hi(v2)] (consecutive intervals overlap,
//   hi(v) >= lo(v + 1), in all three sign cases). Only |ov| <= ou + 1 reach [-1, 1].
// - same line, u = ou: the segment's part y in [u - 1/2, u] spans x between v - v/(2u) and v,
//   which meets only the target's own square, and the square of (u, v -+ 1) exactly when
//   v = +-u (the corner (u - 1/2, +-(u - 1/2))): the diagonal corner rule.
// - ou = 0 (the viewer's own line): y in [0, 1/2] spans x between 0 and s/2, which meets
//   (0, +-1)'s square only at s = +-1 (a corner again): the intervals [1, 1] and [-1, -1].
// - lines ou > u lie beyond the segment.

#include "stop_flag.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>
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
    /// `stop` (may be null) is polled once per row and per band of 64 columns of the tables:
    /// raised, GeometryStopped (stop_flag.hpp).
    VisibilitySweep(const std::uint8_t* occupied, int rows, int cols,
                    const std::atomic<bool>* stop = nullptr)
        : rows_(rows), cols_(cols), occ_(occupied),
          row_next_(new std::int32_t[static_cast<std::size_t>(rows) * (cols + 1)]),
          col_next_(new std::int32_t[static_cast<std::size_t>(cols) * (rows + 1)]) {
        blocked_.reserve(16);
        // Per row and column, for each position p, the first position after p where the
        // line changes between free and obstacle (the line's length when it does not; the
        // length itself maps to the length): obstacle runs and the gaps between them are
        // crossed in one jump each, so a line costs its runs, not its length (a stretch with
        // one pillar, or a wall along the line, used to be scanned pixel by pixel). Every
        // entry is written below, so the tables are allocated without a zero fill.
        for (int r = 0; r < rows; ++r) {
            check_stop(stop);
            const std::uint8_t* o = occupied + static_cast<std::size_t>(r) * cols;
            std::int32_t* next = row_next_.get() + static_cast<std::size_t>(r) * (cols + 1);
            next[cols] = cols;
            next[std::max(cols - 1, 0)] = cols;
            for (int c = cols - 2; c >= 0; --c) {
                next[c] = (o[c] != 0) != (o[c + 1] != 0) ? c + 1 : next[c + 1];
            }
        }
        for (int c = 0; c < cols; ++c) {
            std::int32_t* next = col_next_.get() + static_cast<std::size_t>(c) * (rows + 1);
            next[rows] = rows;
            next[std::max(rows - 1, 0)] = rows;
        }
        // Columns in tiles of 64, so that the 64 tables being written stay in cache.
        for (int c0 = 0; c0 < cols; c0 += 64) {
            check_stop(stop);
            const int c1 = std::min(c0 + 64, cols);
            for (int r = rows - 2; r >= 0; --r) {
                const std::uint8_t* o = occupied + static_cast<std::size_t>(r) * cols;
                for (int c = c0; c < c1; ++c) {
                    std::int32_t* next = col_next_.get() + static_cast<std::size_t>(c) * (rows + 1);
                    next[r] = (o[c] != 0) != (o[c + cols] != 0) ? r + 1 : next[r + 1];
                }
            }
        }
    }

    /// Every half-quarter: the whole disk.
    static constexpr unsigned all_halves = 0xff;
    /// The half-quarters tiling quadrant k of quadrant_min_filter.hpp (0 up-left, 1 up-right,
    /// 2 down-left, 3 down-right): up-left is the v <= 0 halves of the quarters above (1) and
    /// left (3), and so on.
    static constexpr unsigned quadrant_halves(int k) {
        constexpr unsigned masks[4] = {(1u << 2) | (1u << 6), (1u << 3) | (1u << 4),
                                       (1u << 0) | (1u << 7), (1u << 1) | (1u << 5)};
        return masks[k];
    }

    int rows() const { return rows_; }
    int cols() const { return cols_; }
    bool occupied(int r, int c) const { return occ_[static_cast<std::size_t>(r) * cols_ + c] != 0; }

    /// Calls visit(span) for the stretches of pixels within `radius` of (row, col) whose
    /// segment to the viewer meets no obstacle square other than, possibly, the target's own
    /// (its own pixel first, as a one-pixel span). So a stretch holds every seen pixel and, in
    /// addition, obstacle pixels (never seen: their own square blocks), which visitors skip
    /// because they look only at pixels of L. visit returns true to stop; sweep returns true
    /// when stopped. `half` holds disk_half_width(radius, d) for d = 0..radius. A viewer on
    /// an obstacle sees nothing.
    ///
    /// `halves` restricts the sweep to some half-quarters: bit 2 * side covers the minor
    /// offsets v <= 0 of quarter `side`, bit 2 * side + 1 those with v >= 0 (sides: 0 rows
    /// below, 1 rows above, 2 columns right, 3 columns left; v is the column offset for 0 and
    /// 1, the row offset for 2 and 3). What a restricted sweep hands over is what the full
    /// one would, within the halves (runs on the other side of v = 0 block only slopes of
    /// their own sign). `quadrant_halves` gives the two halves that tile one closed
    /// quarter-plane of the disk.
    template <typename Visit>
    bool sweep(int row, int col, int radius, const std::vector<int>& half, Visit&& visit,
               unsigned halves = all_halves) {
        halves_ = halves;
        if (occupied(row, col)) {
            return false;
        }
        if (visit(Span{true, row, col, col})) {
            return true;
        }
        for (int side = 0; side < 4; ++side) {
            if (sweep_half(row, col, radius, half, side, visit)) {
                return true;
            }
        }
        return false;
    }

    /// Does (r0, c0) see (r1, c1)? One exact walk along the segment's major axis, O(|dr| + |dc|):
    /// in the form (0, 0) -> (u, v), 0 <= v <= u, line i's part of the segment,
    /// y in [i - 1/2, i + 1/2] clipped to [0, u], spans x in [v(2i - 1)/(2u), v(2i + 1)/(2u)]
    /// (clipped likewise), so it meets the squares of minor indices
    /// ceil((v(2i - 1) - u) / (2u)) .. floor((v(2i + 1) + u) / (2u)) (0 at i = 0, v at i = u).
    /// Those lie in [0, v] (the first is >= ceil(-1/2) = 0 for i >= 1, the second <=
    /// floor(v + 1/2) = v for i <= u - 1), so the squares walked lie between the two pixels'
    /// positions, in the image: both pixels must be in the image, and no bound is tested.
    bool sees(int r0, int c0, int r1, int c1) const {
        const int dr = r1 - r0;
        const int dc = c1 - c0;
        const bool major_row = std::abs(dr) >= std::abs(dc);
        const int u = major_row ? std::abs(dr) : std::abs(dc);
        const int v = major_row ? std::abs(dc) : std::abs(dr);
        const int su = (major_row ? dr : dc) < 0 ? -1 : 1;
        const int sv = (major_row ? dc : dr) < 0 ? -1 : 1;
        const int line0 = major_row ? r0 : c0;
        const int base = major_row ? c0 : r0;
        const std::ptrdiff_t line_step = major_row ? cols_ : 1; // next line
        const std::ptrdiff_t pos_step = major_row ? 1 : cols_;  // next position along a line
        if (u == 0) {
            return !occupied(r0, c0);
        }
        // jmin(i) = ceil((v(2i - 1) - u) / 2u) and jmax(i) = floor((v(2i + 1) + u) / 2u):
        // both numerators grow by 2v <= 2u per line, so quotient and remainder step without a
        // division (one carry at most).
        const std::int64_t two_u = 2LL * u;
        std::int64_t lo_num = std::int64_t{v} - u; // numerator of jmin at i = 1
        std::int64_t lo_q = floor_div(lo_num, two_u);
        std::int64_t lo_r = lo_num - lo_q * two_u;
        std::int64_t hi_num = std::int64_t{v} + u; // numerator of jmax at i = 0
        std::int64_t hi_q = floor_div(hi_num, two_u);
        std::int64_t hi_r = hi_num - hi_q * two_u;
        const std::int64_t step = 2LL * v;
        for (int i = 0; i <= u; ++i) {
            const std::int64_t jmin = i == 0 ? 0 : lo_q + (lo_r > 0 ? 1 : 0);
            const std::int64_t jmax = i == u ? v : hi_q;
            const std::uint8_t* line = occ_ + (line0 + su * i) * line_step + base * pos_step;
            const std::ptrdiff_t step_j = sv * pos_step;
            for (std::int64_t j = jmin; j <= jmax; ++j) {
                if (line[j * step_j] != 0) {
                    return false;
                }
            }
            if (i >= 1) {
                lo_r += step;
                if (lo_r >= two_u) {
                    lo_r -= two_u;
                    ++lo_q;
                }
            }
            hi_r += step;
            if (hi_r >= two_u) {
                hi_r -= two_u;
                ++hi_q;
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
                } else if (rem < 0) {
                    rem += value.d;
                    --f;
                }
            }
        }
    };
    struct Interval {
        End lo;
        End hi;
    };
    // Adds [lo, hi] (for the lines from u on) to the sorted, disjoint list of closed
    // intervals, merging overlaps. The merged ends keep their stepped state, and a new end is
    // started (its one division) only when it survives the merge: a wall seen across the
    // lines adds a run per line that mostly falls inside what is already blocked.
    // Returns false when nothing changed ([lo, hi] lies inside one interval: the common case
    // of a wall seen across the lines).
    bool block(const Frac& lo_value, const Frac& hi_value, int u) {
        auto& list = blocked_;
        const std::size_t size = list.size();
        std::size_t i = 0;
        while (i < size && less(list[i].hi.value, lo_value)) {
            ++i;
        }
        if (i < size && !less(lo_value, list[i].lo.value) && !less(list[i].hi.value, hi_value)) {
            return false;
        }
        std::size_t j = i;
        while (j < size && !less(hi_value, list[j].lo.value)) {
            ++j;
        }
        // Intervals i..j-1 overlap [lo, hi]; the merged ends are the outermost (ties keep the
        // stepped one).
        const bool own_lo = j == i || less(lo_value, list[i].lo.value);
        const bool own_hi = j == i || less(list[j - 1].hi.value, hi_value);
        Interval merged;
        if (own_lo) {
            merged.lo = End{lo_value, lo_value.n <= -lo_value.d, 0, 0}; // <= -1: from v = -u
            merged.lo.start(u);
        } else {
            merged.lo = list[i].lo;
        }
        if (own_hi) {
            merged.hi = End{hi_value, hi_value.n >= hi_value.d, 0, 0}; // >= 1: up to v = u
            merged.hi.start(u);
        } else {
            merged.hi = list[j - 1].hi;
        }
        if (j == i) { // a new interval between i - 1 and i
            list.push_back(merged);
            for (std::size_t k = size; k > i; --k) {
                list[k] = list[k - 1];
            }
            list[i] = merged;
            return true;
        }
        list[i] = merged; // intervals i..j-1 become one
        if (j > i + 1) {
            for (std::size_t k = j; k < size; ++k) {
                list[k - (j - i - 1)] = list[k];
            }
            list.resize(size - (j - i - 1));
        }
        return true;
    }

    // An obstacle run v1..v2 of line ou blocks [lo(v1), hi(v2)] for the lines from ou + 1 on;
    // false when that was blocked already.
    bool block_run(int ou, int v1, int v2) {
        const Frac lo_value =
            2LL * v1 - 1 >= 0 ? Frac{2LL * v1 - 1, 2LL * ou + 1} : Frac{2LL * v1 - 1, 2LL * ou - 1};
        const Frac hi_value =
            2LL * v2 + 1 >= 0 ? Frac{2LL * v2 + 1, 2LL * ou - 1} : Frac{2LL * v2 + 1, 2LL * ou + 1};
        return block(lo_value, hi_value, ou + 1);
    }

    // Every slope of the swept halves is blocked: [-1, 1], or [-1, 0] / [0, 1] for one half
    // (an interval reaching slope 0 from the open end), so nothing beyond is seen.
    bool fully_blocked(bool want_neg, bool want_pos) const {
        for (const auto& iv : blocked_) {
            const bool neg = !want_neg || (iv.lo.open && (iv.hi.open || iv.hi.value.n >= 0));
            const bool pos = !want_pos || (iv.hi.open && (iv.lo.open || iv.lo.value.n <= 0));
            if (neg && pos) {
                return true;
            }
        }
        return false;
    }

    template <typename Visit>
    bool sweep_half(int row, int col, int radius, const std::vector<int>& half, int side,
                    Visit& visit) {
        const bool major_row = side < 2;         // u runs along image rows (lines are rows)
        const int sm = (side & 1) ? -1 : 1;      // sign of the major offset
        const int line0 = major_row ? row : col; // the viewer's line index
        const int base = major_row ? col : row;  // the viewer's position along lines
        const int n_lines = major_row ? rows_ : cols_;
        const int length = major_row ? cols_ : rows_;
        const std::ptrdiff_t line_step = major_row ? cols_ : 1;
        const std::ptrdiff_t pos_step = major_row ? 1 : cols_;
        const bool want_neg = (halves_ >> (2 * side) & 1u) != 0;
        const bool want_pos = (halves_ >> (2 * side + 1) & 1u) != 0;
        if (!want_neg && !want_pos) {
            return false;
        }
        // Along a line, v maps to position base + v, which must stay in the image; a half
        // left out of the sweep is room 0 on its side (nothing beyond v = 0 is looked at).
        const int room_pos = want_pos ? length - 1 - base : 0;
        const int room_neg = want_neg ? base : 0;
        // The lines that lie in the image: u = 1 .. last.
        const int last = std::min(radius, sm > 0 ? n_lines - 1 - line0 : line0);
        const std::int32_t* next_base = major_row ? row_next_.get() : col_next_.get();
        const std::size_t next_len = static_cast<std::size_t>(length) + 1;
        const int* half_width = half.data();
        blocked_.clear();
        // The viewer's own line: (0, +-1) block the diagonals s = +-1 by their corners.
        const std::uint8_t* own = occ_ + line0 * line_step;
        if (room_pos >= 1 && own[(base + 1) * pos_step] != 0) {
            block(Frac{1, 1}, Frac{1, 1}, 1); // [1, 1]: the upper end is open
        }
        if (room_neg >= 1 && own[(base - 1) * pos_step] != 0) {
            block(Frac{-1, 1}, Frac{-1, 1}, 1); // [-1, -1]: the lower end is open
        }
        for (int u = 1; u <= last; ++u) {
            const int line = line0 + sm * u;
            const std::uint8_t* occ = occ_ + line * line_step; // position p at occ[p * pos_step]
            const int vpos = std::min({u, half_width[u], room_pos});
            const int vneg = std::min({u, half_width[u], room_neg});
            // (u, +-(u - 1)) touch the diagonal targets (u, +-u) at a corner: only the line's
            // first pixel can be -u, only its last u.
            const int v_first = vneg == u && occ[(base - u + 1) * pos_step] != 0 ? -u + 1 : -vneg;
            const int v_last = vpos == u && occ[(base + u - 1) * pos_step] != 0 ? u - 1 : vpos;
            auto emit = [&](int v0, int v1) {
                v0 = std::max(v0, v_first);
                v1 = std::min(v1, v_last);
                return v0 <= v1 && visit(Span{major_row, line, base + v0, base + v1});
            };
            // Visible v: [-vneg, vpos] minus the blocked intervals (sorted by slope); each
            // interval is then stepped to line u + 1.
            int v = -vneg;
            for (auto& iv : blocked_) {
                if (v <= vpos) {
                    const std::int64_t b0 = iv.lo.open ? -u : iv.lo.f + (iv.lo.rem > 0 ? 1 : 0);
                    const std::int64_t b1 = iv.hi.open ? u : iv.hi.f;
                    if (b0 <= b1 && b1 >= v) {
                        if (emit(v, static_cast<int>(std::min<std::int64_t>(b0 - 1, vpos)))) {
                            return true;
                        }
                        v = static_cast<int>(std::max<std::int64_t>(v, b1 + 1));
                    }
                }
                iv.lo.step();
                iv.hi.step();
            }
            if (v <= vpos && emit(v, vpos)) {
                return true;
            }
            if (u == last) {
                return false;
            }
            // This line's obstacle runs with |v| <= u + 1 block the lines beyond.
            const int lo = base - std::min(u + 1, room_neg);
            const int hi = base + std::min(u + 1, room_pos);
            const std::int32_t* next = next_base + static_cast<std::size_t>(line) * next_len;
            // p: a run's first obstacle; next[p]: the free pixel after it (or the length, and
            // next[length] = length), next[next[p]]: the next run's first obstacle.
            bool grew = false; // only a change can block the last slopes
            for (int p = occ[lo * pos_step] != 0 ? lo : next[lo]; p <= hi;) {
                const int end = next[p];
                grew |= block_run(u, p - base, std::min(end - 1, hi) - base);
                if (end > hi) {
                    break;
                }
                p = next[end];
            }
            if (grew && fully_blocked(want_neg, want_pos)) {
                return false;
            }
        }
        return false;
    }

    int rows_;
    int cols_;
    const std::uint8_t* occ_;
    std::unique_ptr<std::int32_t[]> row_next_; // per row: cols + 1 next-change positions
    std::unique_ptr<std::int32_t[]> col_next_; // per column: rows + 1 next-change positions
    std::vector<Interval> blocked_;
    unsigned halves_ = all_halves;
};

} // namespace actmap::actuation::detail
