// The order of the routing's phases: greedy start, tree-cover start, search from the better,
// polishing.

#include "makespan_search.hpp"
#include "tree_cover.hpp"

#include "actmap/errors.hpp"

#include <optional>

namespace actmap::coverage::routing {

MakespanRouting Search::run() {
    const auto t0 = Clock::now();
    MakespanRouting out;
    // 1. The greedy construction (its re-ordering gets at most half the time limit, so
    // that the search always has the rest: on 47,781 cells the re-ordering alone could
    // take all of it).
    construct();
    finish_construction(t0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(options_.time_limit / 2)));
    const Solution greedy = sol_;
    const Key greedy_key = key();
    out.stats.greedy_makespan = greedy_key.makespan;
    out.stats.initial_makespan = greedy_key.makespan;
    const Random seeded = rng_;
    // 2. With time left, the tree cover (routing::tree_cover: contiguous segments of a
    // spanning tree's tour, balanced by cost; completed by the greedy construction where
    // they leave goals uncovered), re-ordered within a quarter of the time left.
    std::optional<Solution> tree;
    Key tree_key;
    if (!out_of_time()) {
        restore(empty_solution());
        for (std::size_t r = 0; r < robots_.size(); ++r)
            recount(r);
        const auto cover_routes = routing::tree_cover(robots_, n_, goals_, options_.stop);
        for (std::size_t r = 0; r < robots_.size(); ++r) {
            for (const std::int32_t c : cover_routes[r]) {
                sol_.route[r].push_back(c);
                cover(r, c, +1);
            }
            recount_local(r);
        }
        try {
            construct();
        } catch (const PlanningError&) {
            // Stopped while completing the tree cover: the greedy routes are the answer.
            restore(greedy);
            return finish(out, t0);
        }
        finish_construction(Clock::now() + (deadline_ - Clock::now()) / 4);
        tree = sol_;
        tree_key = key();
        out.stats.tree_makespan = tree_key.makespan;
    }
    // 3. When the tree cover's key is the smaller, the search from it within two thirds
    // of the time left, then from the greedy start within half of what is left then, each
    // from the same random state (so that a path that ends on its iteration limits is the
    // same whether or not the other ran); the smaller key of the two searched routes is
    // kept (the greedy one's on a tie), then polished. Otherwise the greedy path alone,
    // as without the candidate (a mixed fleet's greedy start is mostly the better one, and
    // a second search would double the routing's time).
    const Clock::time_point deadline = deadline_;
    if (!tree || !(tree_key < greedy_key)) {
        // No tree cover, or none better-keyed than the greedy start: the greedy path alone
        // (its search as long as without the candidate).
        restore(greedy);
        search(out.stats, false, options_.max_iterations);
    } else {
        const bool tree_first = true;
        struct Searched {
            Solution sol;
            Key key;
            Random rng;
        };
        std::optional<Searched> first;
        for (const bool from_tree : {tree_first, !tree_first}) {
            if (first && out_of_time())
                break;
            const auto left = deadline - Clock::now();
            deadline_ = Clock::now() + (first ? left / 2 : left * 2 / 3);
            restore(from_tree ? *tree : greedy);
            rng_ = seeded;
            search(out.stats, false, options_.max_iterations);
            const Key k = key();
            const bool better = !first || (from_tree ? k < first->key : k <= first->key);
            if (!first) {
                first = Searched{sol_, k, rng_};
            } else if (!better) {
                restore(first->sol);
                rng_ = first->rng;
            }
            out.stats.tree_cover = better ? from_tree : tree_first;
        }
        out.stats.initial_makespan = out.stats.tree_cover ? tree_key.makespan : greedy_key.makespan;
        deadline_ = deadline;
    }
    search(out.stats, true, options_.max_iterations / 2);
    // 4. Territories, the secondary objective, within the makespan the search ended on.
    territories(out.stats);
    return finish(out, t0);
}

MakespanRouting Search::finish(MakespanRouting& out, Clock::time_point t0) {
    out.routes = routes();
    out.stats.makespan = key().makespan;
    out.stats.navigations = key().navigations;
    out.stats.distance_rows = rows_.computed();
    out.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return std::move(out);
}

void Search::finish_construction(Clock::time_point until) {
    for (std::size_t r = 0; r < robots_.size(); ++r) {
        if (stopped() || Clock::now() > until)
            break;
        reorder(r, 50, true, until);
    }
    drop_redundant_all();
    settle();
}

} // namespace actmap::coverage::routing
