// The territory pass: the secondary objective after the search (makespan_routing.hpp's
// overview). Every move strictly lowers the neighbouring goal pairs charged to different robots
// and keeps every robot's cost within the limit, so the pass ends, and needs no undo.

#include "makespan_search.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace actmap::coverage::routing {

int Search::agree(std::size_t g, std::int32_t q) const {
    int n = 0;
    for (std::int32_t k = near_.offset[g]; k < near_.offset[g + 1]; ++k)
        n += sol_.owner[static_cast<std::size_t>(near_.target[k])] == q;
    return n;
}

long Search::split_pairs() const {
    long split = 0;
    for (std::size_t g = 0; g < static_cast<std::size_t>(goals_); ++g)
        for (std::int32_t k = near_.offset[g]; k < near_.offset[g + 1]; ++k) {
            const auto h = static_cast<std::size_t>(near_.target[k]);
            split += h > g && sol_.owner[g] != sol_.owner[h];
        }
    return split;
}

void Search::give(std::size_t g, std::size_t q) {
    const std::int32_t from = sol_.owner[g];
    const auto to = static_cast<std::int32_t>(q);
    if (from == to)
        return;
    // The pairs of g with its neighbours: split where they were equal to the old owner's and
    // joined where they are the new one's.
    if (from >= 0)
        --owned_[static_cast<std::size_t>(from)];
    ++owned_[q];
    relabel(g, to);
}

bool Search::claim(std::size_t g, long limit, std::vector<char>& inserted) {
    const std::int32_t r = sol_.owner[g];
    if (r < 0)
        return false;
    const std::size_t count = robots_.size();
    const int here = agree(g, r);
    // The robot bordering g most (more than its owner), the lower index on a tie.
    std::size_t q = count;
    int best = here;
    for (std::size_t p = 0; p < count; ++p) {
        if (static_cast<std::int32_t>(p) == r)
            continue;
        const Csr& to = robots_[p].reach_to;
        if (to.offset[g] == to.offset[g + 1])
            continue; // p reaches g from no cell connected to its start
        const int a = agree(g, static_cast<std::int32_t>(p));
        if (a > best) {
            best = a;
            q = p;
        }
    }
    if (q == count)
        return false;
    const Robot& robot = robots_[q];
    if (mine_[q][g] > 0) {
        // A stop of q reaches g already: the goal changes hands alone, or, when q has no room
        // for it, in exchange for a goal of q that r's stops reach and that borders r more
        // than q (both robots' costs stay as they were).
        if (steps(q) + robot.goal_cost <= limit) {
            give(g, q);
            return true;
        }
        const auto rr = static_cast<std::size_t>(r);
        const long before = sol_.split;
        for (std::size_t h = 0; h < static_cast<std::size_t>(goals_); ++h) {
            if (sol_.owner[h] != static_cast<std::int32_t>(q) || mine_[rr][h] <= 0 ||
                agree(h, r) <= agree(h, static_cast<std::int32_t>(q)))
                continue;
            give(g, q);
            give(h, rr);
            if (sol_.split < before)
                return true;
            give(h, q); // neighbours of each other: the pair gains nothing
            give(g, rr);
        }
        return false;
    }
    // Else the cheapest insertion of a cell of q reaching g (ties: the lower cell).
    RouteView v;
    view(q, v);
    std::int32_t cell = -1;
    int travel = 0;
    std::size_t pos = 0;
    const Csr& to = robot.reach_to;
    for (std::int32_t j = to.offset[g]; j < to.offset[g + 1]; ++j) {
        const std::int32_t c = to.target[j];
        const auto [t, p] = insertion(v, c);
        if (cell < 0 || t < travel || (t == travel && c < cell)) {
            cell = c;
            travel = t;
            pos = p;
        }
    }
    // With the goals the new stop reaches that q borders more than their owners do, g first.
    std::vector<std::int32_t> take{static_cast<std::int32_t>(g)};
    const Csr& reach = robot.reach_from;
    for (std::int32_t k = reach.offset[cell]; k < reach.offset[cell + 1]; ++k) {
        const std::int32_t h = reach.target[k];
        const std::int32_t o = sol_.owner[static_cast<std::size_t>(h)];
        if (static_cast<std::size_t>(h) != g && o >= 0 && o != static_cast<std::int32_t>(q) &&
            agree(static_cast<std::size_t>(h), static_cast<std::int32_t>(q)) >
                agree(static_cast<std::size_t>(h), o))
            take.push_back(h);
    }
    const long added = static_cast<long>(travel) + robot.stop_cost;
    // As many of them as fit within the limit (g at least).
    const long room = limit - steps(q) - added;
    if (room < robot.goal_cost)
        return false;
    const std::size_t fit =
        robot.goal_cost > 0
            ? std::min(take.size(), static_cast<std::size_t>(room / robot.goal_cost))
            : take.size();
    auto& route = sol_.route[q];
    route.insert(route.begin() + static_cast<long>(pos), cell);
    sol_.navigations[q] += travel;
    cover(q, cell, +1); // every goal there is covered: the owners stay as they are
    inserted[q] = 1;
    for (std::size_t i = 0; i < fit; ++i) {
        const auto h = static_cast<std::size_t>(take[i]);
        // Re-checked: an earlier goal taken may have changed the balance of this one's border.
        if (i == 0 || agree(h, static_cast<std::int32_t>(q)) > agree(h, sol_.owner[h]))
            give(h, q);
    }
    // Stops whose goals all went to q (or are reached by another stop of their robot) go; the
    // rows their recount asks for are not cut short by the time limit (a half-recounted route
    // would be wrong), they are the stops' neighbours' and mostly cached.
    rows_.unlimit();
    drop_redundant_all();
    rows_.limit(deadline_, options_.stop);
    return true;
}

void Search::territories(MakespanStats& stats) {
    if (!charge_goals_ || near_.target.empty() || robots_.size() < 2 || out_of_time())
        return;
    sol_.split = split_pairs(); // kept from here on by relabel()
    track_split_ = true;
    stats.split_pairs_before = sol_.split;
    stats.split_pairs = sol_.split;
    const long makespan = key().makespan;
    const long limit =
        makespan + static_cast<long>(options_.territory_slack * static_cast<double>(makespan));
    std::vector<char> inserted(robots_.size(), 0);
    rows_.limit(deadline_, options_.stop);
    try {
        // Sweeps over the goals until one moves none; each move lowers sol_.split, so they end.
        for (bool moved = true; moved;) {
            moved = false;
            for (std::size_t g = 0; g < static_cast<std::size_t>(goals_); ++g) {
                if ((g & 63) == 0 && out_of_time())
                    throw OutOfTime{};
                if (claim(g, limit, inserted)) {
                    moved = true;
                    ++stats.territory_moves;
                }
            }
            // Stops left without goals of their own by goals changing hands alone.
            rows_.unlimit();
            drop_redundant_all();
            rows_.limit(deadline_, options_.stop);
        }
    } catch (const OutOfTime&) {
        // Every move kept is complete (a row is asked for before anything changes): the routes
        // as they are now are valid and within the limit.
    }
    rows_.unlimit();
    // Then whole patches (makespan_regions.cpp), for at most as long as the polishing search
    // took (and within the routing's deadline).
    if (!out_of_time()) {
        const auto now = Clock::now();
        regions(stats, limit, std::min(deadline_, now + (now - started_) / 3), inserted);
    }
    for (std::size_t r = 0; r < robots_.size(); ++r)
        if (inserted[r])
            reorder(r, 50, true);
    stats.split_pairs = sol_.split;
}

} // namespace actmap::coverage::routing
