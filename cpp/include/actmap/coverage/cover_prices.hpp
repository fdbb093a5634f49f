#pragma once
// What the farthest-goal and load bounds of a coverage task read (actmap.bounds has the
// argument): per goal, the cheapest way any robot could cover it. One pass over each robot's
// reach pairs, in memory of the order of the cells and goals (plus one index per pair of a
// robot whose pairs are not grouped by standing cell): the pairs themselves are only viewed.
// The bounds used to do this with numpy over every robot's pairs at once, at about 110 bytes
// per pair (10 GB for the corridor at a waypoint spacing of 1 px).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace actmap::coverage {

/// One robot's reach pairs (standing cell, goal cell), `count` pairs flat at `pairs` (not
/// owned), and its start cell.
struct ReachView {
    const std::int32_t* pairs = nullptr;
    std::size_t count = 0;
    std::int32_t start = 0;
};

/// Per goal index i (goal cell `goals[i]`), over the distinct stops (r, c, g): robot r standing
/// on a cell c connected to its start (distance d_r(c) >= 0) with (c, goals[i]) in its reach.
/// n_r(c) is the number of distinct goals of `goals` that c reaches for r.
struct CoverPrices {
    std::vector<std::int32_t> farthest;   ///< min of d_r(c) + 1; -1 when no stop covers goal i
    std::vector<double> price;            ///< p(g): min of (1 + [c != start_r]) / n_r(c); +inf
    std::vector<double> nav_price;        ///< q(g): min of [c != start_r] / n_r(c); +inf
    std::vector<std::uint8_t> reached_by; ///< robots x goals, row-major: 1 when r has a stop
    std::int64_t pairs = 0;               ///< the distinct stops (r, c, g) counted
};

/// `distances` holds robots.size() rows of `num_cells` (start_distances' layout). Throws
/// std::invalid_argument on a reach or goal cell outside 0..num_cells - 1, a duplicate goal or
/// too few distances.
CoverPrices cover_prices(int num_cells, const std::vector<std::int32_t>& goals,
                         const std::vector<ReachView>& robots,
                         const std::vector<std::int32_t>& distances);

} // namespace actmap::coverage
