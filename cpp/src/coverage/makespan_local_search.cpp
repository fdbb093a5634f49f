// The large-neighbourhood search: removals around the busiest robot, re-cover, acceptance.

#include "makespan_search.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace actmap::coverage::routing {

void Search::remove_related(std::size_t r0, int want, std::vector<std::int32_t>& open,
                            std::vector<char>& touched) {
    const auto& base = sol_.route[r0];
    const std::int32_t seed = rng_.pick(base);
    const std::int32_t* row = rows_.row(r0, seed);
    std::vector<std::tuple<std::int32_t, std::size_t, std::int32_t>> near; // (d, robot, cell)
    for (std::size_t r = 0; r < sol_.route.size(); ++r)
        for (const std::int32_t c : sol_.route[r])
            if (row[c] >= 0)
                near.emplace_back(row[c], r, c);
    const std::size_t k = std::min(near.size(), static_cast<std::size_t>(want));
    std::partial_sort(near.begin(), near.begin() + static_cast<long>(k), near.end());
    for (std::size_t i = 0; i < k; ++i) {
        const auto [d, r, c] = near[i];
        (void)d;
        auto& route = sol_.route[r];
        route.erase(std::find(route.begin(), route.end(), c));
        cover(r, c, -1);
        const Csr& reach = robots_[r].reach_from;
        for (std::int32_t j = reach.offset[c]; j < reach.offset[c + 1]; ++j)
            if (covering_[reach.target[j]] == 0)
                open.push_back(reach.target[j]);
        touched[r] = 1;
    }
    for (std::size_t r = 0; r < sol_.route.size(); ++r)
        if (touched[r])
            recount(r);
}

void Search::search(MakespanStats& stats, bool polish, long iterations) {
    started_ = Clock::now();
    Solution best = sol_;
    Key best_key = key();
    Key current = best_key;
    long since_best = 0;
    const std::size_t count = robots_.size();
    std::vector<char> touched(count, 0);
    std::vector<std::size_t> pool;
    for (long it = 0; it < iterations; ++it) {
        if ((!polish && current.makespan <= options_.target_makespan) ||
            since_best >= options_.stall_iterations || out_of_time())
            break;
        rows_.trim([this](std::size_t r, std::int32_t cell) {
            return is_stop_[r][static_cast<std::size_t>(cell)] || cell == robots_[r].start ||
                   cell == robots_[r].finish;
        });
        ++stats.iterations;
        // The busiest robot (a random one among ties), or when polishing any with stops.
        pool.clear();
        for (std::size_t r = 0; r < count; ++r)
            if (polish ? !sol_.route[r].empty() : steps(r) == current.makespan)
                pool.push_back(r);
        if (pool.empty())
            break;
        const std::size_t r0 = rng_.pick(pool);
        if (sol_.route[r0].empty())
            break;
        const Solution saved = sol_;
        rows_.limit(deadline_, options_.stop);
        try {
            std::fill(touched.begin(), touched.end(), 0);
            std::vector<std::int32_t> open;
            auto remove_run = [&](std::size_t r, int max_len) {
                auto& route = sol_.route[r];
                const int size = static_cast<int>(route.size());
                const int len = 1 + rng_.below(std::min(max_len, size));
                const int from = rng_.below(size - len + 1);
                for (int i = from; i < from + len; ++i) {
                    const std::int32_t c = route[static_cast<std::size_t>(i)];
                    cover(r, c, -1);
                    const Csr& reach = robots_[r].reach_from;
                    for (std::int32_t k = reach.offset[c]; k < reach.offset[c + 1]; ++k)
                        if (covering_[reach.target[k]] == 0)
                            open.push_back(reach.target[k]);
                }
                route.erase(route.begin() + from, route.begin() + from + len);
                recount(r);
                touched[r] = 1;
            };
            // Half the moves remove a run of the busiest route, half a region around one of its
            // stops (Shaw-style related removal).
            if (rng_.below(2) == 0) {
                remove_run(r0, 8);
                if (count > 1 && rng_.below(3) == 0) {
                    const std::size_t r1 =
                        static_cast<std::size_t>(rng_.below(static_cast<int>(count)));
                    if (r1 != r0 && !sol_.route[r1].empty())
                        remove_run(r1, 4);
                }
            } else {
                remove_related(r0, 3 + rng_.below(10), open, touched);
            }
            std::sort(open.begin(), open.end());
            open.erase(std::unique(open.begin(), open.end()), open.end());
            recover(open, touched);
            for (const std::size_t r : drop_redundant_all())
                touched[r] = 1;
            for (const std::size_t r : settle())
                touched[r] = 1;
            // Re-ordering only shortens routes, by a few steps: a move already well above the
            // makespan is not worth its O(stops^2) passes.
            // Long routes (warehouse-size maps) are left to cheapest insertion here and
            // re-ordered once per phase below: a pass costs O(stops^2) per move.
            const long slack = std::max(static_cast<long>(2 * unit_), current.makespan / 50);
            if (key().makespan <= current.makespan + slack)
                for (std::size_t r = 0; r < count; ++r)
                    if (touched[r] && sol_.route[r].size() <= kReorderEachMove)
                        reorder(r, 1);
            const Key next = key();
            // Mostly descent; early on a slightly worse solution is kept now and then
            // (simulated annealing on steps, cooling to zero), which lets the search leave
            // plateaus.
            const double worse =
                (static_cast<double>(next.makespan - current.makespan) +
                 static_cast<double>(next.territory - current.territory) +
                 0.01 * static_cast<double>(next.navigations - current.navigations)) /
                unit_;
            const double progress =
                std::max(static_cast<double>(it) / static_cast<double>(iterations),
                         std::chrono::duration<double>(Clock::now() - started_).count() /
                             std::max(options_.time_limit, 1e-9));
            const double temperature = polish ? 0.0 : annealing_ * (1.0 - progress);
            const bool keep =
                polish ? next.makespan <= best_key.makespan &&
                             next.navigations + next.territory <=
                                 current.navigations + current.territory
                       : next <= current ||
                             (temperature > 0 && rng_.unit() < std::exp(-worse / temperature));
            const bool improves = polish ? next.navigations + next.territory <
                                               best_key.navigations + best_key.territory
                                         : next < best_key;
            if (keep) {
                current = next;
                ++stats.accepted;
                if (improves) {
                    best_key = next;
                    best = sol_;
                    since_best = 0;
                    continue;
                }
            } else {
                restore(saved);
            }
            ++since_best;
        } catch (const routing::OutOfTime&) {
            // Routes and cover counts agree at every row the move asks for, so going back
            // to the routes before the move is exact.
            restore(saved);
            break;
        }
    }
    rows_.unlimit();
    restore(best);
    for (std::size_t r = 0; r < count; ++r)
        if (sol_.route[r].size() > kReorderEachMove)
            reorder(r, 50);
}

} // namespace actmap::coverage::routing
