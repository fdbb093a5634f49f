#include "actmap/coverage/cover_prices.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace actmap::coverage {

namespace {

[[noreturn]] void outside(std::size_t robot, std::int32_t cell, int num_cells) {
    throw std::invalid_argument("bounds: robot " + std::to_string(robot) + "'s reach names cell " +
                                std::to_string(cell) + " outside 0.." +
                                std::to_string(num_cells - 1));
}

} // namespace

CoverPrices cover_prices(int num_cells, const std::vector<std::int32_t>& goals,
                         const std::vector<ReachView>& robots,
                         const std::vector<std::int32_t>& distances) {
    if (num_cells < 0)
        throw std::invalid_argument("bounds: negative number of cells");
    const auto n = static_cast<std::size_t>(num_cells);
    if (distances.size() != robots.size() * n)
        throw std::invalid_argument("bounds: " + std::to_string(distances.size()) +
                                    " distances for " + std::to_string(robots.size()) +
                                    " robots of " + std::to_string(num_cells) + " cells");
    std::vector<std::int32_t> goal_index(n, -1);
    for (std::size_t i = 0; i < goals.size(); ++i) {
        const std::int32_t g = goals[i];
        if (g < 0 || g >= num_cells)
            throw std::invalid_argument("bounds: goal cells must lie in 0.." +
                                        std::to_string(num_cells - 1));
        if (goal_index[g] >= 0)
            throw std::invalid_argument("bounds: goal cell " + std::to_string(g) + " twice");
        goal_index[g] = static_cast<std::int32_t>(i);
    }
    const std::size_t n_goals = goals.size();
    constexpr double inf = std::numeric_limits<double>::infinity();
    CoverPrices out;
    out.farthest.assign(n_goals, -1);
    out.price.assign(n_goals, inf);
    out.nav_price.assign(n_goals, inf);
    out.reached_by.assign(robots.size() * n_goals, 0);

    // Per robot: its kept pairs (goal of `goals`, cell connected) by standing cell, each cell's
    // distinct goals counted with a stamp per goal, then priced. `order` lists the kept pairs
    // cell by cell: built (a counting sort) only when the robot's pairs are not already in runs
    // of one cell each, as the waypoint grid makes them.
    std::vector<std::int32_t> stamp(n_goals, -1); // the last cell that counted goal i
    std::vector<std::int32_t> cell_of_run(n, -1); // run-detection: the robot's last run per cell
    std::vector<std::size_t> first, order;
    for (std::size_t r = 0; r < robots.size(); ++r) {
        const ReachView& robot = robots[r];
        const std::int32_t* dist = distances.data() + r * n;
        const std::int32_t* p = robot.pairs;
        bool grouped = true;
        std::fill(cell_of_run.begin(), cell_of_run.end(), -1);
        for (std::size_t k = 0; k < robot.count; ++k) {
            const std::int32_t c = p[2 * k];
            const std::int32_t g = p[2 * k + 1];
            if (c < 0 || c >= num_cells)
                outside(r, c, num_cells);
            if (g < 0 || g >= num_cells)
                outside(r, g, num_cells);
            if (k > 0 && c != p[2 * k - 2] && cell_of_run[c] >= 0)
                grouped = false; // c's pairs come in two runs
            cell_of_run[c] = static_cast<std::int32_t>(k);
        }
        if (!grouped) {
            first.assign(n + 1, 0);
            for (std::size_t k = 0; k < robot.count; ++k)
                ++first[p[2 * k] + 1];
            for (std::size_t c = 0; c < n; ++c)
                first[c + 1] += first[c];
            order.resize(robot.count);
            std::vector<std::size_t> next(first.begin(), first.end() - 1);
            for (std::size_t k = 0; k < robot.count; ++k)
                order[next[p[2 * k]]++] = k;
        }
        auto pair_at = [&](std::size_t i) { return grouped ? i : order[i]; };
        std::fill(stamp.begin(), stamp.end(), -1);
        std::uint8_t* reached = out.reached_by.data() + r * n_goals;
        for (std::size_t lo = 0; lo < robot.count;) {
            const std::int32_t c = p[2 * pair_at(lo)];
            std::size_t hi = lo + 1;
            while (hi < robot.count && p[2 * pair_at(hi)] == c)
                ++hi;
            if (dist[c] >= 0) {
                // Distinct goals of the run: the stamp marks those this cell already counted.
                std::int64_t distinct = 0;
                for (std::size_t i = lo; i < hi; ++i) {
                    const std::int32_t g = goal_index[p[2 * pair_at(i) + 1]];
                    if (g >= 0 && stamp[g] != c) {
                        stamp[g] = c;
                        ++distinct;
                    }
                }
                out.pairs += distinct;
                if (distinct == 0) {
                    lo = hi;
                    continue;
                }
                const double away = c != robot.start ? 1.0 : 0.0;
                const double price = (1.0 + away) / static_cast<double>(distinct);
                const double nav = away / static_cast<double>(distinct);
                const std::int32_t far = dist[c] + 1;
                for (std::size_t i = lo; i < hi; ++i) {
                    const std::int32_t g = goal_index[p[2 * pair_at(i) + 1]];
                    if (g < 0)
                        continue;
                    if (out.farthest[g] < 0 || far < out.farthest[g])
                        out.farthest[g] = far;
                    out.price[g] = std::min(out.price[g], price);
                    out.nav_price[g] = std::min(out.nav_price[g], nav);
                    reached[g] = 1;
                }
            }
            lo = hi;
        }
    }
    return out;
}

} // namespace actmap::coverage
