// The region pass: the territory pass's second half (makespan_territories.cpp runs it after
// its single-goal sweeps). Single-goal moves stop where the receiver has no room, and every
// robot is at the makespan within seconds after the search; so here a patch of a robot's
// goals (a fragment cut off from its largest one, or one goal its neighbour borders more)
// goes to the robot bordering it most even past the limit, and that robot then gives back
// goals of its own border to robots with room (the patch's old owner has it now). A trial is
// kept only when the split pairs fall and every robot is within its cap (the limit, and for a
// robot below it at most 2 % of it above its cost when the pass began); else the routes are
// restored. Each kept trial lowers the split pairs, so the pass ends.

#include "makespan_search.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

namespace actmap::coverage::routing {

std::vector<std::vector<std::int32_t>> Search::patches() const {
    std::vector<std::vector<std::int32_t>> out;
    std::vector<char> seen(static_cast<std::size_t>(goals_), 0);
    std::vector<std::int32_t> queue;
    for (std::size_t g = 0; g < static_cast<std::size_t>(goals_); ++g) {
        if (seen[g] || sol_.owner[g] < 0)
            continue;
        const std::int32_t r = sol_.owner[g];
        queue.assign(1, static_cast<std::int32_t>(g));
        seen[g] = 1;
        for (std::size_t i = 0; i < queue.size(); ++i) {
            const auto a = static_cast<std::size_t>(queue[i]);
            for (std::int32_t k = near_.offset[a]; k < near_.offset[a + 1]; ++k) {
                const auto b = static_cast<std::size_t>(near_.target[k]);
                if (!seen[b] && sol_.owner[b] == r) {
                    seen[b] = 1;
                    queue.push_back(static_cast<std::int32_t>(b));
                }
            }
        }
        out.push_back(queue);
    }
    return out;
}

long Search::take_cost(std::size_t g, std::size_t q, std::int32_t& cell, std::size_t& pos,
                       int& travel) {
    const Robot& robot = robots_[q];
    cell = -1;
    pos = 0;
    travel = 0;
    if (mine_[q][g] > 0)
        return robot.goal_cost;
    const Csr& to = robot.reach_to;
    if (to.offset[g] == to.offset[g + 1])
        return -1; // q reaches g from no cell connected to its start
    RouteView v;
    view(q, v);
    for (std::int32_t j = to.offset[g]; j < to.offset[g + 1]; ++j) {
        const std::int32_t c = to.target[j];
        const auto [t, p] = insertion(v, c);
        if (cell < 0 || t < travel || (t == travel && c < cell)) {
            cell = c;
            travel = t;
            pos = p;
        }
    }
    return static_cast<long>(travel) + robot.stop_cost + robot.goal_cost;
}

void Search::take(std::size_t g, std::size_t q, std::int32_t cell, std::size_t pos, int travel) {
    if (cell >= 0) {
        auto& route = sol_.route[q];
        route.insert(route.begin() + static_cast<long>(pos), cell);
        sol_.navigations[q] += travel;
        cover(q, cell, +1); // goals covered by nobody become q's; the others keep their owners
    }
    give(g, q);
}

void Search::drop_unneeded(std::size_t r) {
    auto& route = sol_.route[r];
    const Csr& reach = robots_[r].reach_from;
    const auto me = static_cast<std::int32_t>(r);
    bool any = false;
    for (std::size_t i = 0; i < route.size();) {
        const std::int32_t c = route[i];
        bool needed = false;
        for (std::int32_t k = reach.offset[c]; k < reach.offset[c + 1] && !needed; ++k) {
            const std::int32_t g = reach.target[k];
            needed = sol_.owner[g] == me && mine_[r][g] == 1;
        }
        if (needed) {
            ++i;
            continue;
        }
        cover(r, c, -1);
        route.erase(route.begin() + static_cast<long>(i));
        any = true;
    }
    if (any)
        recount(r);
}

bool Search::relieve(std::size_t q, int depth, std::vector<char>& fixed, std::vector<char>& took) {
    if (steps(q) <= region_cap_[q])
        return true;
    const std::size_t count = robots_.size();
    const auto me = static_cast<std::int32_t>(q);
    // q's border goals (not fixed), the ones whose move joins most pairs first (moves that join
    // as many as they split too: they make room), each offered to the robot bordering it most.
    std::vector<std::tuple<int, std::int32_t, std::size_t>> offers; // -gain, goal, robot
    for (std::size_t h = 0; h < static_cast<std::size_t>(goals_); ++h) {
        if (sol_.owner[h] != me || fixed[h])
            continue;
        const int mine = agree(h, me);
        if (mine == near_.offset[h + 1] - near_.offset[h])
            continue; // inside q's territory
        std::size_t best = count;
        int most = mine - 1;
        for (std::size_t p = 0; p < count; ++p) {
            const int a = p == q ? -1 : agree(h, static_cast<std::int32_t>(p));
            if (a > most) {
                most = a;
                best = p;
            }
        }
        if (best < count)
            offers.emplace_back(mine - most, static_cast<std::int32_t>(h), best);
    }
    std::sort(offers.begin(), offers.end());
    std::int32_t cell = -1;
    std::size_t pos = 0;
    int travel = 0;
    // First to robots with room for the goal; then (depth > 0) to robots without, which give
    // back in turn: a chain over three robots when the two of a pair are both at the limit.
    for (int round = 0; round < (depth > 0 ? 2 : 1); ++round)
        for (const auto& [gain, h, p] : offers) {
            if (steps(q) <= region_cap_[q])
                return true;
            if (stopped())
                throw OutOfTime{};
            const auto hi = static_cast<std::size_t>(h);
            if (sol_.owner[hi] != me || fixed[hi] ||
                agree(hi, static_cast<std::int32_t>(p)) < agree(hi, me))
                continue; // an earlier move changed its border
            const long cost = take_cost(hi, p, cell, pos, travel);
            if (cost < 0 || (round == 0 && steps(p) + cost > region_cap_[p]))
                continue;
            took[p] |= cell >= 0;
            take(hi, p, cell, pos, travel);
            fixed[hi] = 1;
            drop_unneeded(q);
            if (round == 1 && !relieve(p, depth - 1, fixed, took))
                return false; // p stays over: the trial fails
        }
    return steps(q) <= region_cap_[q];
}

long Search::hand_patch(const std::vector<std::int32_t>& patch, std::size_t q,
                        std::vector<char>& inserted) {
    const auto from = static_cast<std::size_t>(sol_.owner[static_cast<std::size_t>(patch[0])]);
    const std::size_t count = robots_.size();
    const Solution saved = sol_;
    const long before = sol_.split;
    std::vector<char> took(count, 0);
    bool kept = false;
    try {
        std::int32_t cell = -1;
        std::size_t pos = 0;
        int travel = 0;
        bool reached = true;
        for (const std::int32_t g : patch) {
            const auto gi = static_cast<std::size_t>(g);
            if (take_cost(gi, q, cell, pos, travel) < 0) {
                reached = false;
                break;
            }
            took[q] |= cell >= 0;
            take(gi, q, cell, pos, travel);
        }
        if (reached) {
            drop_unneeded(from);
            std::vector<char> fixed(static_cast<std::size_t>(goals_), 0);
            for (const std::int32_t g : patch)
                fixed[static_cast<std::size_t>(g)] = 1;
            relieve(q, 1, fixed, took);
            kept = sol_.split < before;
            for (std::size_t p = 0; p < count && kept; ++p)
                kept = steps(p) <= region_cap_[p];
        }
    } catch (const OutOfTime&) {
        restore(saved);
        throw;
    }
    if (!kept) {
        restore(saved);
        return 0;
    }
    for (std::size_t p = 0; p < count; ++p)
        inserted[p] |= took[p];
    long moved = 0;
    for (std::size_t g = 0; g < static_cast<std::size_t>(goals_); ++g)
        moved += sol_.owner[g] != saved.owner[g];
    return moved;
}

void Search::regions(MakespanStats& stats, long limit, Clock::time_point until,
                     std::vector<char>& inserted) {
    const std::size_t count = robots_.size();
    const auto over = [&] { return stopped() || Clock::now() > until; };
    // A robot below the limit grows here by at most kGrowth of it: the routing's model
    // underestimates some robots' travel (warehouse-mixed-4's scrubbers: the schedule drives
    // them 40 % farther than the model), so what looks like room below the makespan is not all
    // room in the schedule; filled up to the limit, their schedule grew by 10 %.
    constexpr double kGrowth = 0.02;
    region_cap_.assign(count, limit);
    for (std::size_t r = 0; r < count; ++r)
        region_cap_[r] =
            std::min(limit, steps(r) + static_cast<long>(kGrowth * static_cast<double>(limit)));
    rows_.limit(until, options_.stop);
    try {
        for (bool kept = true; kept && !over();) {
            kept = false;
            // Trials: every patch but its robot's largest (smallest first), to the robot
            // bordering it on most pairs; then single goals a neighbour borders more.
            std::vector<std::vector<std::int32_t>> trials;
            std::vector<std::size_t> to;
            {
                auto parts = patches();
                std::vector<std::size_t> largest(count, 0);
                std::vector<std::size_t> which(count, parts.size());
                for (std::size_t i = 0; i < parts.size(); ++i) {
                    const auto r =
                        static_cast<std::size_t>(sol_.owner[static_cast<std::size_t>(parts[i][0])]);
                    if (parts[i].size() > largest[r]) {
                        largest[r] = parts[i].size();
                        which[r] = i;
                    }
                }
                std::vector<std::size_t> order;
                for (std::size_t i = 0; i < parts.size(); ++i) {
                    const auto r =
                        static_cast<std::size_t>(sol_.owner[static_cast<std::size_t>(parts[i][0])]);
                    if (which[r] != i)
                        order.push_back(i);
                }
                std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
                    return parts[a].size() < parts[b].size();
                });
                std::vector<int> border(count);
                for (const std::size_t i : order) {
                    const std::int32_t r = sol_.owner[static_cast<std::size_t>(parts[i][0])];
                    std::fill(border.begin(), border.end(), 0);
                    for (const std::int32_t g : parts[i])
                        for (std::int32_t k = near_.offset[g]; k < near_.offset[g + 1]; ++k) {
                            const std::int32_t o =
                                sol_.owner[static_cast<std::size_t>(near_.target[k])];
                            if (o >= 0 && o != r)
                                ++border[static_cast<std::size_t>(o)];
                        }
                    const auto q = static_cast<std::size_t>(
                        std::max_element(border.begin(), border.end()) - border.begin());
                    if (border[q] > 0) {
                        trials.push_back(std::move(parts[i]));
                        to.push_back(q);
                    }
                }
            }
            for (std::size_t g = 0; g < static_cast<std::size_t>(goals_); ++g) {
                const std::int32_t r = sol_.owner[g];
                if (r < 0)
                    continue;
                std::size_t q = count;
                int best = agree(g, r);
                for (std::size_t p = 0; p < count; ++p) {
                    const int a = agree(g, static_cast<std::int32_t>(p));
                    if (static_cast<std::int32_t>(p) != r && a > best) {
                        best = a;
                        q = p;
                    }
                }
                if (q < count) {
                    trials.push_back({static_cast<std::int32_t>(g)});
                    to.push_back(q);
                }
            }
            for (std::size_t t = 0; t < trials.size() && !over(); ++t) {
                const auto& patch = trials[t];
                // An earlier trial may have moved some of the patch.
                const std::int32_t r = sol_.owner[static_cast<std::size_t>(patch[0])];
                bool whole = r >= 0 && r != static_cast<std::int32_t>(to[t]);
                for (const std::int32_t g : patch)
                    whole = whole && sol_.owner[static_cast<std::size_t>(g)] == r;
                if (!whole)
                    continue;
                const long moved = hand_patch(patch, to[t], inserted);
                kept = kept || moved > 0;
                stats.territory_moves += moved;
            }
        }
    } catch (const OutOfTime&) {
        // hand_patch() restored the routes of the trial cut short.
    }
    rows_.unlimit();
}

} // namespace actmap::coverage::routing
