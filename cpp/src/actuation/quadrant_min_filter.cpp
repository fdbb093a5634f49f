#include "quadrant_min_filter.hpp"

#include "actmap/actuation/morphology.hpp"

#include <algorithm>
#include <limits>

namespace actmap::actuation::detail {

namespace {

// As in morphology.cpp: plain elementwise minima that the compiler vectorises, also built for
// AVX2 (native 8-lane 32-bit min) and picked at load time.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define ACTMAP_QUADRANT_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ACTMAP_QUADRANT_CLONES
#endif

// Grows both one-sided sliding minima by one pixel: l[c] = min over [c - w, c] becomes the
// minimum over [c - w - 1, c], r[c] = min over [c, c + w] the minimum over [c, c + w + 1].
template <typename T>
inline void grow_sides(const T* __restrict l, const T* __restrict r, T* __restrict nl,
                       T* __restrict nr, int lo, int hi) {
    for (int c = lo; c <= hi; ++c) {
        nl[c] = std::min(l[c], l[c - 1]);
        nr[c] = std::min(r[c], r[c + 1]);
    }
}

template <typename T>
inline void fold_sides(T* __restrict ol, T* __restrict orr, const T* __restrict l,
                       const T* __restrict r, int lo, int hi) {
    for (int c = lo; c <= hi; ++c) {
        ol[c] = std::min(ol[c], l[c]);
        orr[c] = std::min(orr[c], r[c]);
    }
}

ACTMAP_QUADRANT_CLONES
void grow(const std::int32_t* l, const std::int32_t* r, std::int32_t* nl, std::int32_t* nr,
          int lo, int hi) {
    grow_sides(l, r, nl, nr, lo, hi);
}
ACTMAP_QUADRANT_CLONES
void grow(const std::int64_t* l, const std::int64_t* r, std::int64_t* nl, std::int64_t* nr,
          int lo, int hi) {
    grow_sides(l, r, nl, nr, lo, hi);
}
ACTMAP_QUADRANT_CLONES
void fold(std::int32_t* ol, std::int32_t* orr, const std::int32_t* l, const std::int32_t* r,
          int lo, int hi) {
    fold_sides(ol, orr, l, r, lo, hi);
}
ACTMAP_QUADRANT_CLONES
void fold(std::int64_t* ol, std::int64_t* orr, const std::int64_t* l, const std::int64_t* r,
          int lo, int hi) {
    fold_sides(ol, orr, l, r, lo, hi);
}

// The structure of disk_min_filter: per source row, the disk's rows from the widest offset
// d = R (half-width 0) inwards, widths only growing; a row's left-anchored minimum feeds the
// left quarters of the pixels d rows below (up-left: the source lies above them) and above
// (down-left), the right-anchored one the right quarters.
template <typename T>
std::array<std::vector<T>, 4> quadrant_impl(const T* values, int rows, int cols, int radius) {
    constexpr T inf = std::numeric_limits<T>::max();
    const std::size_t size = static_cast<std::size_t>(rows) * cols;
    std::array<std::vector<T>, 4> out;
    for (auto& o : out) {
        o.assign(size, inf);
    }
    const int R = std::min(radius, rows + cols);
    std::vector<int> half_width(R + 1);
    for (int d = 0; d <= R; ++d) {
        half_width[d] = disk_half_width(R, d);
    }
    // Four row buffers with one INF pixel of padding on each side.
    std::vector<T> l_buf(cols + 2, inf), r_buf(cols + 2, inf), nl_buf(cols + 2, inf),
        nr_buf(cols + 2, inf);
    for (int row = 0; row < rows; ++row) {
        const T* in = values + static_cast<std::size_t>(row) * cols;
        int lo = cols;
        int hi = -1;
        for (int c = 0; c < cols; ++c) {
            if (in[c] >= 0) {
                lo = std::min(lo, c);
                hi = c;
            }
        }
        if (hi < 0) {
            continue;
        }
        const int span_lo = std::max(0, lo - R);
        const int span_hi = std::min(cols - 1, hi + R);
        T* l = l_buf.data() + 1;
        T* r = r_buf.data() + 1;
        T* nl = nl_buf.data() + 1;
        T* nr = nr_buf.data() + 1;
        for (T* b : {l, r, nl, nr}) {
            b[span_lo - 1] = inf;
            b[span_hi + 1] = inf;
        }
        for (int c = span_lo; c <= span_hi; ++c) {
            l[c] = r[c] = in[c] >= 0 ? in[c] : inf;
        }
        int width = 0;
        for (int d = R; d >= 0; --d) {
            if (row - d < 0 && row + d >= rows) {
                continue;
            }
            while (width < half_width[d]) {
                grow(l, r, nl, nr, span_lo, span_hi);
                std::swap(l, nl);
                std::swap(r, nr);
                ++width;
            }
            if (row + d < rows) {
                const std::size_t t = static_cast<std::size_t>(row + d) * cols;
                fold(out[up_left].data() + t, out[up_right].data() + t, l, r, span_lo, span_hi);
            }
            if (row - d >= 0) {
                const std::size_t t = static_cast<std::size_t>(row - d) * cols;
                fold(out[down_left].data() + t, out[down_right].data() + t, l, r, span_lo,
                     span_hi);
            }
        }
    }
    return out;
}

} // namespace

std::array<std::vector<std::int32_t>, 4> quadrant_min_filter(const std::int32_t* values,
                                                             int rows, int cols, int radius) {
    return quadrant_impl(values, rows, cols, radius);
}

std::array<std::vector<std::int64_t>, 4> quadrant_min_filter(const std::int64_t* values,
                                                             int rows, int cols, int radius) {
    return quadrant_impl(values, rows, cols, radius);
}

} // namespace actmap::actuation::detail
