#include "actmap/coverage/cover_prices.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

using actmap::coverage::cover_prices;
using actmap::coverage::CoverPrices;
using actmap::coverage::ReachView;

namespace {

struct Robot {
    std::vector<std::int32_t> pairs; // flat (cell, goal cell)
    std::int32_t start = 0;
};

std::vector<ReachView> views(const std::vector<Robot>& robots) {
    std::vector<ReachView> out;
    for (const Robot& r : robots)
        out.push_back({r.pairs.data(), r.pairs.size() / 2, r.start});
    return out;
}

/// The definitions of cover_prices.hpp, with sets: the distinct stops first, then each price.
CoverPrices reference(int n, const std::vector<std::int32_t>& goals,
                      const std::vector<Robot>& robots, const std::vector<std::int32_t>& dist) {
    std::map<std::int32_t, std::size_t> index;
    for (std::size_t i = 0; i < goals.size(); ++i)
        index[goals[i]] = i;
    const double inf = std::numeric_limits<double>::infinity();
    CoverPrices out;
    out.farthest.assign(goals.size(), -1);
    out.price.assign(goals.size(), inf);
    out.nav_price.assign(goals.size(), inf);
    out.reached_by.assign(robots.size() * goals.size(), 0);
    for (std::size_t r = 0; r < robots.size(); ++r) {
        std::map<std::int32_t, std::set<std::size_t>> stops; // cell -> goal indices
        const auto& p = robots[r].pairs;
        for (std::size_t k = 0; k + 1 < p.size(); k += 2)
            if (dist[r * n + p[k]] >= 0 && index.count(p[k + 1]))
                stops[p[k]].insert(index[p[k + 1]]);
        for (const auto& [cell, gs] : stops) {
            out.pairs += static_cast<std::int64_t>(gs.size());
            const double away = cell != robots[r].start ? 1.0 : 0.0;
            for (const std::size_t g : gs) {
                const std::int32_t far = dist[r * n + cell] + 1;
                if (out.farthest[g] < 0 || far < out.farthest[g])
                    out.farthest[g] = far;
                out.price[g] = std::min(out.price[g], (1.0 + away) / gs.size());
                out.nav_price[g] = std::min(out.nav_price[g], away / gs.size());
                out.reached_by[r * goals.size() + g] = 1;
            }
        }
    }
    return out;
}

void expect_equal(const CoverPrices& got, const CoverPrices& want) {
    EXPECT_EQ(got.farthest, want.farthest);
    EXPECT_EQ(got.price, want.price); // the same divisions: bit for bit
    EXPECT_EQ(got.nav_price, want.nav_price);
    EXPECT_EQ(got.reached_by, want.reached_by);
    EXPECT_EQ(got.pairs, want.pairs);
}

} // namespace

TEST(CoverPrices, MatchesTheDefinitionsOnRandomTasks) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 300; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 30);
        const int n_robots = 1 + static_cast<int>(rng() % 4);
        std::vector<std::int32_t> goals;
        for (int c = 0; c < n; ++c)
            if (rng() % 2)
                goals.push_back(c);
        std::shuffle(goals.begin(), goals.end(), rng);
        std::vector<Robot> robots(n_robots);
        std::vector<std::int32_t> dist(static_cast<std::size_t>(n_robots) * n);
        for (int r = 0; r < n_robots; ++r) {
            robots[r].start = static_cast<std::int32_t>(rng() % n);
            for (int c = 0; c < n; ++c)
                dist[r * n + c] = rng() % 4 == 0 ? -1 : static_cast<std::int32_t>(rng() % 9);
            const int count = static_cast<int>(rng() % 60);
            const bool grouped = trial % 2 == 0; // in runs of one cell each, as the grid makes
            for (int k = 0; k < count; ++k) {
                const int c = grouped ? k * n / std::max(1, count) : static_cast<int>(rng() % n);
                robots[r].pairs.push_back(c);
                robots[r].pairs.push_back(static_cast<std::int32_t>(rng() % n)); // repeats too
            }
        }
        expect_equal(cover_prices(n, goals, views(robots), dist),
                     reference(n, goals, robots, dist));
    }
}

TEST(CoverPrices, OneCellInTwoRunsCountsItsGoalsOnce) {
    // Cell 0 reaches goals 1 and 2, but in two runs with cell 1's pairs between them.
    const std::vector<Robot> robots{{{0, 1, 1, 1, 0, 2, 0, 1}, 0}};
    const std::vector<std::int32_t> dist{0, 1, 2};
    const CoverPrices got = cover_prices(3, {1, 2}, views(robots), dist);
    EXPECT_EQ(got.pairs, 3);                                       // (0, 1), (0, 2), (1, 1)
    EXPECT_EQ(got.price, (std::vector<double>{1.0 / 2, 1.0 / 2})); // the start, 2 goals
    EXPECT_EQ(got.nav_price, (std::vector<double>{0.0, 0.0}));
    EXPECT_EQ(got.farthest, (std::vector<std::int32_t>{1, 1}));
}

TEST(CoverPrices, RefusesIdsOutsideTheGraph) {
    const std::vector<std::int32_t> dist{0, 1, 2};
    const std::vector<Robot> bad_cell{{{3, 0}, 0}};
    EXPECT_THROW(cover_prices(3, {0}, views(bad_cell), dist), std::invalid_argument);
    const std::vector<Robot> bad_goal{{{0, -1}, 0}};
    EXPECT_THROW(cover_prices(3, {0}, views(bad_goal), dist), std::invalid_argument);
    const std::vector<Robot> fine{{{0, 0}, 0}};
    EXPECT_THROW(cover_prices(3, {5}, views(fine), dist), std::invalid_argument);
    EXPECT_THROW(cover_prices(3, {0, 0}, views(fine), dist), std::invalid_argument);
    EXPECT_THROW(cover_prices(3, {0}, views(fine), {0, 1}), std::invalid_argument);
}
