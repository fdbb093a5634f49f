// Cover counts, the goals charged to each robot (mixed fleets) and redundant stops.

#include "makespan_search.hpp"

#include <algorithm>

namespace actmap::coverage::routing {

void Search::hand_over(std::size_t r, std::size_t g) {
    std::int32_t to = -1;
    long best = 0;
    for (std::size_t q = 0; q < robots_.size(); ++q) {
        if (q == r || mine_[q][g] <= 0)
            continue;
        const long load = steps(q) + robots_[q].goal_cost;
        if (to < 0 || load < best) {
            to = static_cast<std::int32_t>(q);
            best = load;
        }
    }
    --owned_[r];
    relabel(static_cast<std::size_t>(g), to);
    if (to >= 0)
        ++owned_[static_cast<std::size_t>(to)];
}

void Search::balance() {
    const std::size_t count = robots_.size();
    if (!charge_goals_ || count < 2)
        return;
    for (std::size_t round = 0; round < 2 * count; ++round) {
        std::size_t r = 0;
        for (std::size_t q = 1; q < count; ++q)
            if (steps(q) > steps(r))
                r = q;
        bool moved = false;
        const Csr& reach = robots_[r].reach_from;
        const int own_cost = robots_[r].goal_cost;
        for (const std::int32_t c : sol_.route[r])
            for (std::int32_t k = reach.offset[c]; k < reach.offset[c + 1]; ++k) {
                const auto g = static_cast<std::size_t>(reach.target[k]);
                if (sol_.owner[g] != static_cast<std::int32_t>(r))
                    continue;
                const long top = steps(r);
                std::size_t to = count;
                long best = 0;
                for (std::size_t q = 0; q < count; ++q) {
                    if (q == r || mine_[q][g] <= 0)
                        continue;
                    const long load = steps(q) + robots_[q].goal_cost;
                    if (to == count || load < best) {
                        to = q;
                        best = load;
                    }
                }
                // Only a strict gain for the busiest robot that leaves the receiver below
                // its old time: the makespan never grows and the loop ends.
                if (to == count || best >= top || own_cost == 0)
                    continue;
                relabel(static_cast<std::size_t>(g), static_cast<std::int32_t>(to));
                --owned_[r];
                ++owned_[to];
                moved = true;
            }
        if (!moved)
            break;
    }
}

void Search::cover(std::size_t r, std::int32_t cell, int delta) {
    const Csr& reach = robots_[r].reach_from;
    for (std::int32_t k = reach.offset[cell]; k < reach.offset[cell + 1]; ++k) {
        const auto g = static_cast<std::size_t>(reach.target[k]);
        covering_[g] += delta;
        if (charge_goals_) {
            mine_[r][g] += delta;
            if (delta > 0 && sol_.owner[g] < 0) {
                relabel(static_cast<std::size_t>(g), static_cast<std::int32_t>(r));
                ++owned_[r];
            } else if (delta < 0 && mine_[r][g] == 0 &&
                       sol_.owner[g] == static_cast<std::int32_t>(r)) {
                hand_over(r, g);
            }
        }
    }
    is_stop_[r][static_cast<std::size_t>(cell)] = delta > 0;
}

std::vector<std::size_t> Search::settle() {
    if (!charge_goals_)
        return {};
    balance();
    return drop_redundant_all();
}

std::vector<std::size_t> Search::drop_redundant_all() {
    std::vector<std::size_t> order(robots_.size());
    for (std::size_t r = 0; r < order.size(); ++r)
        order[r] = r;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return steps(a) > steps(b); });
    std::vector<std::size_t> changed;
    for (const std::size_t r : order) {
        auto& route = sol_.route[r];
        const Csr& reach = robots_[r].reach_from;
        bool any = false;
        for (std::size_t i = 0; i < route.size();) {
            const std::int32_t c = route[i];
            bool needed = false;
            // When goals cost something, a stop is needed for the goals charged to its
            // robot that no other stop of it reaches: dropping one because another robot
            // also reaches its goals would hand them all to that robot (a wide-reaching
            // slow robot would end up with every goal it reaches).
            for (std::int32_t k = reach.offset[c]; k < reach.offset[c + 1] && !needed; ++k) {
                const std::int32_t g = reach.target[k];
                needed = charge_goals_
                             ? sol_.owner[g] == static_cast<std::int32_t>(r) && mine_[r][g] == 1
                             : covering_[g] == 1;
            }
            if (needed) {
                ++i;
                continue;
            }
            cover(r, c, -1);
            route.erase(route.begin() + static_cast<long>(i));
            any = true;
        }
        if (any) {
            recount(r);
            changed.push_back(r);
        }
    }
    return changed;
}

} // namespace actmap::coverage::routing
