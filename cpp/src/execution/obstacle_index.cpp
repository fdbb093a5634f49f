#include "obstacle_index.hpp"

#include <algorithm>
#include <cmath>

namespace actmap::execution::detail {

namespace {
constexpr int kBucket = 16; // px; pieces are split to at most this length
} // namespace

ObstacleIndex::ObstacleIndex(int rows, int cols)
    : rows_(rows), cols_(cols), bucket_(kBucket), bucket_rows_((rows + kBucket - 1) / kBucket),
      bucket_cols_((cols + kBucket - 1) / kBucket),
      buckets_(static_cast<std::size_t>(bucket_rows_) * bucket_cols_) {}

void ObstacleIndex::insert(const Piece& piece) {
    const auto index = static_cast<std::int32_t>(pieces_.size());
    pieces_.push_back(piece);
    max_radius_ = std::max(max_radius_, piece.radius);
    // A piece is at most one bucket long: registering it in the buckets of both endpoints is
    // enough when queries look one bucket further than their reach.
    const int b0r = std::clamp(static_cast<int>(piece.ar) / bucket_, 0, bucket_rows_ - 1);
    const int b0c = std::clamp(static_cast<int>(piece.ac) / bucket_, 0, bucket_cols_ - 1);
    const int b1r = std::clamp(static_cast<int>(piece.br) / bucket_, 0, bucket_rows_ - 1);
    const int b1c = std::clamp(static_cast<int>(piece.bc) / bucket_, 0, bucket_cols_ - 1);
    buckets_[static_cast<std::size_t>(b0r) * bucket_cols_ + b0c].push_back(index);
    if (b1r != b0r || b1c != b0c) {
        buckets_[static_cast<std::size_t>(b1r) * bucket_cols_ + b1c].push_back(index);
    }
}

void ObstacleIndex::add(const Timeline& timeline, double radius) {
    const auto& k = timeline.knots;
    for (std::size_t i = 0; i + 1 < k.size(); ++i) {
        const double ar = k[i].pixel / cols_, ac = k[i].pixel % cols_;
        const double br = k[i + 1].pixel / cols_, bc = k[i + 1].pixel % cols_;
        const double t0 = k[i].time, t1 = k[i + 1].time;
        if (!(t1 > t0)) {
            continue; // a zero-length step moves nothing
        }
        const double length = std::hypot(br - ar, bc - ac);
        const int parts = std::max(1, static_cast<int>(std::ceil(length / bucket_)));
        for (int p = 0; p < parts; ++p) {
            const double s0 = static_cast<double>(p) / parts, s1 = static_cast<double>(p + 1) / parts;
            insert({ar + (br - ar) * s0, ac + (bc - ac) * s0, ar + (br - ar) * s1,
                    ac + (bc - ac) * s1, t0 + (t1 - t0) * s0, p + 1 == parts ? t1 : t0 + (t1 - t0) * s1,
                    radius});
        }
    }
    if (!k.empty()) {
        const double r = k.back().pixel / cols_, c = k.back().pixel % cols_;
        insert({r, c, r, c, k.back().time, kForever, radius});
    }
}

void ObstacleIndex::add_static(std::int32_t pixel, double radius) {
    const double r = pixel / cols_, c = pixel % cols_;
    insert({r, c, r, c, 0.0, kForever, radius});
}

void ObstacleIndex::safe_intervals(std::int32_t pixel, double radius, double margin,
                                   std::vector<Interval>& out) const {
    out.clear();
    const double pr = pixel / cols_, pc = pixel % cols_;
    auto& unsafe = scratch_;
    unsafe.clear();
    const double reach = radius + max_radius_ + margin;
    const int span = static_cast<int>(std::ceil(reach / bucket_)) + 1;
    const int br = static_cast<int>(pr) / bucket_, bc = static_cast<int>(pc) / bucket_;
    for (int r = std::max(0, br - span); r <= std::min(bucket_rows_ - 1, br + span); ++r) {
        for (int c = std::max(0, bc - span); c <= std::min(bucket_cols_ - 1, bc + span); ++c) {
            for (const std::int32_t id : buckets_[static_cast<std::size_t>(r) * bucket_cols_ + c]) {
                const Piece& p = pieces_[static_cast<std::size_t>(id)];
                const double clear = radius + p.radius + margin;
                const double wr = p.ar - pr, wc = p.ac - pc;
                const double dr = p.br - p.ar, dc = p.bc - p.ac;
                const double a = dr * dr + dc * dc;
                const double c0 = wr * wr + wc * wc - clear * clear;
                if (a == 0.0) {
                    if (c0 < 0.0) {
                        unsafe.push_back({p.t0, p.t1});
                    }
                    continue;
                }
                // |w + d s|^2 < clear^2 for s in [0, 1]: between the roots of a quadratic.
                const double b = 2.0 * (wr * dr + wc * dc);
                const double disc = b * b - 4.0 * a * c0;
                if (disc <= 0.0) {
                    continue;
                }
                const double sq = std::sqrt(disc);
                const double s0 = std::max(0.0, (-b - sq) / (2.0 * a));
                const double s1 = std::min(1.0, (-b + sq) / (2.0 * a));
                if (s0 < s1) {
                    unsafe.push_back({p.t0 + (p.t1 - p.t0) * s0, p.t0 + (p.t1 - p.t0) * s1});
                }
            }
        }
    }
    std::sort(unsafe.begin(), unsafe.end(),
              [](const Interval& x, const Interval& y) { return x.begin < y.begin; });
    // Safe = the complement of the union of the open unsafe intervals; a tiny guard keeps the
    // boundaries on the safe side of rounding.
    constexpr double guard = 1e-9;
    double free_from = 0.0;
    for (const Interval& u : unsafe) {
        const double lo = u.begin - guard, hi = u.end + guard;
        if (hi <= free_from) {
            continue;
        }
        if (lo > free_from) {
            out.push_back({free_from, lo});
        }
        free_from = std::max(free_from, hi);
        if (free_from == kForever) {
            return;
        }
    }
    out.push_back({free_from, kForever});
}

} // namespace actmap::execution::detail
