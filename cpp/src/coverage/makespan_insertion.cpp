// Cheapest insertion of stops: the re-cover half of the search's moves.

#include "makespan_search.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace actmap::coverage::routing {

void Search::view(std::size_t r, RouteView& out) {
    const auto& route = sol_.route[r];
    const std::int32_t finish = robots_[r].finish;
    out.stops = route.size();
    out.closed = finish >= 0;
    out.rows.resize(route.size() + 1 + (out.closed ? 1 : 0));
    out.legs.resize(route.size() + (out.closed ? 1 : 0));
    out.rows[0] = rows_.row(r, robots_[r].start);
    for (std::size_t i = 0; i < route.size(); ++i) {
        out.rows[i + 1] = rows_.row(r, route[i]);
        out.legs[i] = out.rows[i][route[i]];
    }
    if (out.closed) {
        out.rows[route.size() + 1] = rows_.row(r, finish);
        out.legs[route.size()] = out.rows[route.size()][finish];
    }
}

std::pair<int, std::size_t> Search::insertion(const RouteView& v, std::int32_t c) {
    const std::size_t k = v.stops;
    int best = v.at_end(c);
    std::size_t best_pos = k;
    for (std::size_t i = 0; i < k; ++i) {
        const int delta = v.rows[i][c] + v.rows[i + 1][c] - v.legs[i];
        if (delta < best) {
            best = delta;
            best_pos = i;
        }
    }
    return {best, best_pos};
}

int Search::insertion_at(const RouteView& v, std::int32_t c, std::size_t i) {
    return i == v.stops ? v.at_end(c) : v.rows[i][c] + v.rows[i + 1][c] - v.legs[i];
}

std::pair<int, std::size_t> Search::insertion_after(const RouteView& v, std::int32_t c,
                                                    std::pair<int, std::size_t> best,
                                                    std::size_t p) {
    const std::size_t old_k = v.stops - 1;
    if (best.second == p)
        return insertion(v, c);
    const std::size_t k = v.stops;
    std::size_t pos = best.second == old_k ? k : best.second + (best.second > p ? 1 : 0);
    int delta = best.first;
    auto rank = [k](std::size_t i) { return i == k ? -1L : static_cast<long>(i); };
    for (const std::size_t i : {p, p + 1}) {
        const int d = insertion_at(v, c, i);
        if (d < delta || (d == delta && rank(i) < rank(pos))) {
            delta = d;
            pos = i;
        }
    }
    return {delta, pos};
}

void Search::recover(std::vector<std::int32_t> open, std::vector<char>& touched) {
    const std::size_t count = robots_.size();
    std::vector<Candidate> candidates;
    for (const std::int32_t g : open)
        for (std::size_t r = 0; r < count; ++r) {
            const Csr& to = robots_[r].reach_to;
            for (std::int32_t j = to.offset[g]; j < to.offset[g + 1]; ++j) {
                const std::int32_t c = to.target[j];
                if (!is_stop_[r][c])
                    candidates.push_back({r, c, 0, 0, 0});
            }
        }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.robot != b.robot ? a.robot < b.robot : a.cell < b.cell;
    });
    candidates.erase(std::unique(candidates.begin(), candidates.end(),
                                 [](const Candidate& a, const Candidate& b) {
                                     return a.robot == b.robot && a.cell == b.cell;
                                 }),
                     candidates.end());
    std::vector<RouteView> views(count);
    // insertion() for each robot's candidates at once (they are sorted by robot), position
    // by position: a row of the route is then read at nearby cells in turn rather than
    // every row at one cell (cache misses, the 4-robot warehouse's hottest loop). The
    // same strict < in increasing position keeps insertion()'s ties.
    for (std::size_t lo = 0; lo < candidates.size();) {
        const std::size_t r = candidates[lo].robot;
        std::size_t hi = lo;
        while (hi < candidates.size() && candidates[hi].robot == r)
            ++hi;
        RouteView& v = views[r];
        view(r, v);
        const std::size_t k = v.stops;
        for (std::size_t j = lo; j < hi; ++j) {
            candidates[j].travel = v.at_end(candidates[j].cell);
            candidates[j].pos = k;
        }
        for (std::size_t i = 0; i < k; ++i) {
            const std::int32_t* a = v.rows[i];
            const std::int32_t* b = v.rows[i + 1];
            const std::int32_t leg = v.legs[i];
            for (std::size_t j = lo; j < hi; ++j) {
                Candidate& cand = candidates[j];
                const int delta = a[cand.cell] + b[cand.cell] - leg;
                if (delta < cand.travel) {
                    cand.travel = delta;
                    cand.pos = i;
                }
            }
        }
        lo = hi;
    }
    // Gains are counted once here and then kept up to date as stops go in (recounting every
    // candidate's reach each round was the 4-robot warehouse's hottest loop).
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        Candidate& cand = candidates[i];
        cand_index_[cand.robot][static_cast<std::size_t>(cand.cell)] = static_cast<std::int32_t>(i);
        const Csr& reach = robots_[cand.robot].reach_from;
        for (std::int32_t k = reach.offset[cand.cell]; k < reach.offset[cand.cell + 1]; ++k) {
            const auto g = static_cast<std::size_t>(reach.target[k]);
            cand.gain += covering_[g] == 0;
        }
    }
    std::size_t remaining = open.size();
    while (remaining > 0) {
        long makespan = 0;
        for (std::size_t r = 0; r < count; ++r)
            makespan = std::max(makespan, steps(r));
        const Candidate* best = nullptr;
        long best_top = 0, best_delta = 0;
        for (Candidate& cand : candidates) {
            if (is_stop_[cand.robot][cand.cell])
                continue;
            if (cand.gain == 0)
                continue;
            const Robot& robot = robots_[cand.robot];
            const long delta = static_cast<long>(cand.travel) + robot.stop_cost +
                               static_cast<long>(robot.goal_cost) * cand.gain;
            const long top = std::max(makespan, steps(cand.robot) + delta);
            // (top, delta / gain) lexicographically; ties to the earlier candidate.
            if (!best || top < best_top ||
                (top == best_top && delta * best->gain < best_delta * cand.gain)) {
                best = &cand;
                best_top = top;
                best_delta = delta;
            }
        }
        if (!best)
            throw std::logic_error("route_min_makespan: a removed goal has no stop left");
        const std::size_t r = best->robot;
        const std::int32_t c = best->cell;
        const std::size_t p = best->pos;
        auto& route = sol_.route[r];
        route.insert(route.begin() + static_cast<long>(p), c);
        sol_.navigations[r] += best->travel;
        const Csr& reach = robots_[r].reach_from;
        for (std::int32_t k = reach.offset[c]; k < reach.offset[c + 1]; ++k) {
            const std::int32_t g = reach.target[k];
            if (covering_[g] == 0) {
                remaining -= std::find(open.begin(), open.end(), g) != open.end();
                for (std::size_t q = 0; q < count; ++q) {
                    const Csr& to = robots_[q].reach_to;
                    for (std::int32_t j = to.offset[g]; j < to.offset[g + 1]; ++j) {
                        const std::int32_t i = cand_index_[q][to.target[j]];
                        if (i >= 0)
                            --candidates[static_cast<std::size_t>(i)].gain;
                    }
                }
            }
        }
        cover(r, c, +1);
        touched[r] = 1;
        view(r, views[r]);
        for (Candidate& cand : candidates)
            if (cand.robot == r && !is_stop_[r][cand.cell])
                std::tie(cand.travel, cand.pos) =
                    insertion_after(views[r], cand.cell, {cand.travel, cand.pos}, p);
    }
    for (const Candidate& cand : candidates)
        cand_index_[cand.robot][static_cast<std::size_t>(cand.cell)] = -1;
}

} // namespace actmap::coverage::routing
