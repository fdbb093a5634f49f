#include "actmap/coverage/makespan_routing.hpp"

#include "cell_graph_search.hpp"
#include "routing_distances.hpp"
#include "tree_cover.hpp"

#include "actmap/errors.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace actmap::coverage {

namespace {

using Clock = std::chrono::steady_clock;
using detail::Csr;
using routing::DistanceRows;
using routing::LocalFrontier;
using routing::Robot;

/// SplitMix64: a tiny generator whose sequence is the same on every platform (the standard
/// distributions are not), so a seed gives the same routes everywhere.
struct Random {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    int below(int n) {
        return n <= 1 ? 0 : static_cast<int>(next() % static_cast<std::uint64_t>(n));
    }
    /// A uniformly random element of `items` (not empty).
    template <class T> const T& pick(const std::vector<T>& items) {
        return items[static_cast<std::size_t>(below(static_cast<int>(items.size())))];
    }
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

/// The search's comparison: makespan, then how many robots have it, then navigations. Costs
/// are 64-bit: in milliseconds (a cost model) a long route's sum outgrows 32 bits.
struct Key {
    long makespan = 0;
    int at_makespan = 0;
    long navigations = 0;
    bool operator<(const Key& o) const {
        if (makespan != o.makespan)
            return makespan < o.makespan;
        if (at_makespan != o.at_makespan)
            return at_makespan < o.at_makespan;
        return navigations < o.navigations;
    }
    bool operator<=(const Key& o) const { return !(o < *this); }
};

/// Routes (stop cells per robot) with what the moves need kept up to date: the navigations of
/// each route, how many stops cover each goal, and which cells are stops of each robot.
struct Solution {
    std::vector<std::vector<std::int32_t>> route;
    std::vector<long> navigations; ///< travel per robot (to its finish too), in the objective's
                                   ///< units
    /// Per goal index the robot charged for it (one of those whose stops reach it), -1 when
    /// uncovered; kept only when goals cost something (charge_goals_).
    std::vector<std::int32_t> owner;
};

class Search {
  public:
    Search(std::vector<Robot> robots, int n, std::vector<std::int32_t> goal_cells,
           const MakespanOptions& options)
        : robots_(std::move(robots)), n_(n), goal_cells_(std::move(goal_cells)),
          goals_(static_cast<int>(goal_cells_.size())), options_(options),
          rows_(robots_, n, options.distance_memory), rng_{options.seed} {
        const std::size_t count = robots_.size();
        sol_.route.assign(count, {});
        sol_.navigations.assign(count, 0);
        covering_.assign(goal_cells_.size(), 0);
        is_stop_.assign(count, std::vector<char>(static_cast<std::size_t>(n), 0));
        owned_.assign(count, 0);
        cand_index_.assign(count, std::vector<std::int32_t>(static_cast<std::size_t>(n), -1));
        for (const Robot& robot : robots_)
            charge_goals_ = charge_goals_ || robot.goal_cost > 0;
        if (charge_goals_) {
            mine_.assign(count, std::vector<std::int32_t>(goal_cells_.size(), 0));
            sol_.owner.assign(goal_cells_.size(), -1);
        }
        for (std::size_t r = 0; r < count; ++r)
            recount(r); // the way from the start to a finish, before any stop
        // One step's cost, the unit of the annealing temperature and of the re-ordering slack:
        // 1 without a cost model, else the mean edge cost.
        double sum = 0.0;
        std::size_t edges = 0;
        for (const Robot& robot : robots_) {
            for (const std::int32_t w : robot.weight)
                sum += w;
            edges += robot.weight.size();
        }
        unit_ = edges ? std::max(1.0, sum / static_cast<double>(edges)) : 1.0;
        deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(options.time_limit));
    }

    MakespanRouting run() {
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
            out.stats.initial_makespan =
                out.stats.tree_cover ? tree_key.makespan : greedy_key.makespan;
            deadline_ = deadline;
        }
        search(out.stats, true, options_.max_iterations / 2);
        return finish(out, t0);
    }

  private:
    /// `out` with the current routes and their figures.
    MakespanRouting finish(MakespanRouting& out, Clock::time_point t0) {
        out.routes = routes();
        out.stats.makespan = key().makespan;
        out.stats.navigations = key().navigations;
        out.stats.distance_rows = rows_.computed();
        out.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        return std::move(out);
    }

    /// After a construction: the routes re-ordered until `until`, then redundant stops dropped
    /// and goals balanced.
    void finish_construction(Clock::time_point until) {
        for (std::size_t r = 0; r < robots_.size(); ++r) {
            if (stopped() || Clock::now() > until)
                break;
            reorder(r, 50, true, until);
        }
        drop_redundant_all();
        settle();
    }

    /// No stops: what restore() takes to clear the routes (navigations recounted after).
    Solution empty_solution() const {
        Solution s;
        s.route.assign(robots_.size(), {});
        s.navigations.assign(robots_.size(), 0);
        if (charge_goals_)
            s.owner.assign(goal_cells_.size(), -1);
        return s;
    }

    bool stopped() const {
        return options_.stop != nullptr && options_.stop->load(std::memory_order_relaxed);
    }
    bool out_of_time() const { return stopped() || Clock::now() > deadline_; }

    /// Robot r's cost: parallel steps without a cost model (navigations + stops).
    long steps(std::size_t r) const {
        const Robot& robot = robots_[r];
        return sol_.navigations[r] +
               static_cast<long>(robot.stop_cost) * static_cast<long>(sol_.route[r].size()) +
               static_cast<long>(robot.goal_cost) * owned_[r];
    }

    Key key() const {
        Key k;
        for (std::size_t r = 0; r < robots_.size(); ++r) {
            const long s = steps(r);
            if (s > k.makespan) {
                k.makespan = s;
                k.at_makespan = 0;
            }
            k.at_makespan += s == k.makespan;
            k.navigations += sol_.navigations[r];
        }
        return k;
    }

    void recount(std::size_t r) {
        long total = 0;
        std::int32_t at = robots_[r].start;
        for (const std::int32_t c : sol_.route[r]) {
            total += rows_.d(r, at, c);
            at = c;
        }
        if (robots_[r].finish >= 0)
            total += rows_.d(r, at, robots_[r].finish);
        sol_.navigations[r] = total;
    }

    /// recount() by a search outward from each stop that ends at the next one, rather than
    /// a whole row per stop: a tree cover's consecutive stops are mostly neighbours, and rows of
    /// 12,735 stops (one per cell) were minutes of Dijkstra and more than the cache holds.
    void recount_local(std::size_t r) {
        long total = 0;
        std::int32_t at = robots_[r].start;
        auto leg = [&](std::int32_t from, std::int32_t to) {
            frontier_.start(robots_[r], from);
            std::int32_t c = 0;
            std::int64_t d = 0;
            while (frontier_.next(c, d))
                if (c == to)
                    return static_cast<long>(d);
            return 0L; // not reached: tree_cover gives only cells connected to the start
        };
        for (const std::int32_t c : sol_.route[r]) {
            total += leg(at, c);
            at = c;
        }
        if (robots_[r].finish >= 0)
            total += leg(at, robots_[r].finish);
        sol_.navigations[r] = total;
    }

    /// The cost of robot r's way from `cell` to its finish (0 without one).
    long to_finish(std::size_t r, std::int32_t cell) {
        const std::int32_t f = robots_[r].finish;
        return f < 0 ? 0 : rows_.row(r, f)[cell]; // symmetric edge costs
    }

    /// Goal g, no longer reached by robot r's stops, goes to the least busy other robot whose
    /// stops reach it (or is left uncovered).
    void hand_over(std::size_t r, std::size_t g) {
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
        sol_.owner[g] = to;
        if (to >= 0)
            ++owned_[static_cast<std::size_t>(to)];
    }

    /// Hands goals that two robots' stops reach from the busiest robot to others while that
    /// lowers its time below where it was (the goal-level half of balancing a mixed fleet: a
    /// slow or long-dwell robot keeps only what the others cannot take at less than its time;
    /// the moves of the search do the stop-level half).
    void balance() {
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
                    sol_.owner[g] = static_cast<std::int32_t>(to);
                    --owned_[r];
                    ++owned_[to];
                    moved = true;
                }
            if (!moved)
                break;
        }
    }

    void cover(std::size_t r, std::int32_t cell, int delta) {
        const Csr& reach = robots_[r].reach_from;
        for (std::int32_t k = reach.offset[cell]; k < reach.offset[cell + 1]; ++k) {
            const auto g = static_cast<std::size_t>(reach.target[k]);
            covering_[g] += delta;
            if (charge_goals_) {
                mine_[r][g] += delta;
                if (delta > 0 && sol_.owner[g] < 0) {
                    sol_.owner[g] = static_cast<std::int32_t>(r);
                    ++owned_[r];
                } else if (delta < 0 && mine_[r][g] == 0 &&
                           sol_.owner[g] == static_cast<std::int32_t>(r)) {
                    hand_over(r, g);
                }
            }
        }
        is_stop_[r][static_cast<std::size_t>(cell)] = delta > 0;
    }

    /// Step 1: robots take turns, fewest steps first; each appends the stop with the most
    /// uncovered goals per step (navigations from its last stop + the stop's own step), ties to
    /// the nearer stop, then the lower cell id. The best stop is found by a search outward
    /// from the last stop that ends once no farther cell can match it: a cell at distance d
    /// offers at most gmax / (d + stop + goal x gmax), gmax the robot's largest gain left (kept
    /// by a histogram of gains). That makes a step cost the region it explores rather than the
    /// whole graph, and the stops are the same as a full scan's.
    void construct() {
        const std::size_t count = robots_.size();
        // gain[r][c]: uncovered goals cell c of robot r reaches, kept up to date incrementally;
        // hist[r][k]: how many cells of robot r have gain k (k >= 1).
        std::vector<std::vector<std::int32_t>> gain(count);
        std::vector<std::vector<std::int32_t>> hist(count);
        std::vector<std::int32_t> gmax(count, 0);
        for (std::size_t r = 0; r < count; ++r) {
            gain[r].assign(static_cast<std::size_t>(n_), 0);
            const Csr& reach = robots_[r].reach_from;
            for (std::int32_t c = 0; c < n_; ++c)
                if (robots_[r].start_dist[c] >= 0) {
                    for (std::int32_t k = reach.offset[c]; k < reach.offset[c + 1]; ++k)
                        gain[r][c] += covering_[static_cast<std::size_t>(reach.target[k])] == 0;
                    gmax[r] = std::max(gmax[r], gain[r][c]);
                }
            hist[r].assign(static_cast<std::size_t>(gmax[r]) + 1, 0);
            for (std::int32_t c = 0; c < n_; ++c)
                ++hist[r][static_cast<std::size_t>(gain[r][c])];
        }
        LocalFrontier frontier;
        int uncovered = static_cast<int>(std::count(covering_.begin(), covering_.end(), 0));
        for (long step = 0; uncovered > 0; ++step) {
            if ((step & 255) == 0 && stopped())
                throw PlanningError("route_min_makespan: stopped");
            std::size_t r = count;
            for (std::size_t q = 0; q < count; ++q)
                if (gmax[q] > 0 && (r == count || steps(q) < steps(r)))
                    r = q;
            if (r == count)
                throw std::logic_error("route_min_makespan: goals left that no robot reaches");
            const std::int32_t last =
                sol_.route[r].empty() ? robots_[r].start : sol_.route[r].back();
            const long stop_cost = robots_[r].stop_cost, goal_cost = robots_[r].goal_cost;
            const long top = gmax[r];
            std::int32_t best = -1;
            long best_gain = 0, best_cost = 1, best_distance = 0;
            frontier.start(robots_[r], last);
            std::int32_t c = 0;
            std::int64_t d = 0;
            while (frontier.next(c, d)) {
                // No cell at distance >= d can beat or tie the best: done.
                if (best >= 0 && top * best_cost < best_gain * (d + stop_cost + goal_cost * top))
                    break;
                const long g = gain[r][static_cast<std::size_t>(c)];
                if (g <= 0)
                    continue;
                const long cost = d + stop_cost + goal_cost * g;
                // g / cost > best_gain / best_cost, ties: nearer, then lower id.
                if (best < 0 || g * best_cost > best_gain * cost ||
                    (g * best_cost == best_gain * cost &&
                     (cost < best_cost || (cost == best_cost && c < best)))) {
                    best = c;
                    best_gain = g;
                    best_cost = cost;
                    best_distance = static_cast<long>(d);
                }
            }
            if (best < 0) {
                gmax[r] = 0; // nothing left that this robot reaches
                continue;
            }
            sol_.route[r].push_back(best);
            sol_.navigations[r] += best_distance + to_finish(r, best) - to_finish(r, last);
            const Csr& reach = robots_[r].reach_from;
            for (std::int32_t k = reach.offset[best]; k < reach.offset[best + 1]; ++k) {
                const std::int32_t goal = reach.target[k];
                if (charge_goals_) {
                    ++mine_[r][goal];
                    if (covering_[goal] == 0) {
                        sol_.owner[goal] = static_cast<std::int32_t>(r);
                        ++owned_[r];
                    }
                }
                if (covering_[goal]++ == 0) {
                    --uncovered;
                    for (std::size_t q = 0; q < count; ++q) {
                        const Csr& to = robots_[q].reach_to;
                        for (std::int32_t j = to.offset[goal]; j < to.offset[goal + 1]; ++j) {
                            auto& v = gain[q][static_cast<std::size_t>(to.target[j])];
                            --hist[q][static_cast<std::size_t>(v)];
                            --v;
                            ++hist[q][static_cast<std::size_t>(v)];
                        }
                        while (gmax[q] > 0 && hist[q][static_cast<std::size_t>(gmax[q])] == 0)
                            --gmax[q];
                    }
                }
            }
            is_stop_[r][best] = 1;
        }
    }

    /// 2-opt and Or-opt on robot r's route (the start fixed in front), until `until` (at most
    /// the deadline); a re-ordering cut short leaves the route as it was. `trim`: the distance
    /// cache may be trimmed first (not inside a search iteration, whose row pointers it keeps).
    void reorder(std::size_t r, int passes, bool trim = false,
                 std::optional<Clock::time_point> until = std::nullopt) {
        const Clock::time_point limit = until ? std::min(*until, deadline_) : deadline_;
        const auto late = [&] { return stopped() || Clock::now() > limit; };
        auto& route = sol_.route[r];
        if (route.size() < 2)
            return;
        const std::int32_t start = robots_[r].start;
        // A stop on the start cell costs no navigation first: keep it there, out of the search.
        const auto at_start = std::find(route.begin(), route.end(), start);
        const bool start_stop = at_start != route.end();
        const auto start_index = at_start - route.begin();
        if (start_stop)
            route.erase(at_start);
        // Node 0 is the start, node i the i-th stop; a dense matrix of their distances makes
        // the passes' many lookups cache-friendly (k^2 entries, k = stops of one robot).
        nodes_.assign(1, start);
        nodes_.insert(nodes_.end(), route.begin(), route.end());
        // A finish is the path's last node, held there by a penalty on its edges that any move
        // taking it off the end would pay twice instead of once (the moves only descend).
        const bool closed = robots_[r].finish >= 0;
        if (closed)
            nodes_.push_back(robots_[r].finish);
        const std::size_t k = nodes_.size();
        matrix_.resize(k * k);
        // Rows of this robot's stops only while it is re-ordered: the cache is trimmed first,
        // and a re-ordering the time limit cuts short leaves the route as it was.
        if (trim)
            rows_.trim([](std::size_t, std::int32_t) { return false; });
        // The rows come from the cache while they fit in it; past that each is a search that
        // ends once it has settled every node (the same distances, at the cost of the region
        // spanning the robot's stops rather than of the whole graph, and nothing cached).
        const bool cached = rows_.room_for(k);
        std::size_t distinct = 0;
        if (!cached) {
            node_mark_.resize(static_cast<std::size_t>(n_), 0);
            for (const std::int32_t c : nodes_)
                if (!node_mark_[static_cast<std::size_t>(c)]) {
                    node_mark_[static_cast<std::size_t>(c)] = 1;
                    ++distinct;
                }
        }
        auto unmark = [&] {
            if (!cached)
                for (const std::int32_t c : nodes_)
                    node_mark_[static_cast<std::size_t>(c)] = 0;
        };
        for (std::size_t i = 0; i < k; ++i) {
            if (late()) {
                unmark();
                if (start_stop)
                    route.insert(route.begin() + start_index, start);
                return;
            }
            const std::int32_t* row = nullptr;
            if (cached) {
                try {
                    row = rows_.row(r, nodes_[i]);
                } catch (const routing::OutOfTime&) {
                    // Past the limit inside a search move: the route as it was, for its undo.
                    if (start_stop)
                        route.insert(route.begin() + start_index, start);
                    throw;
                }
            } else {
                frontier_.start(robots_[r], nodes_[i]);
                std::size_t found = 0;
                std::int32_t c = 0;
                std::int64_t d = 0;
                while (found < distinct && frontier_.next(c, d))
                    found += node_mark_[static_cast<std::size_t>(c)];
            }
            for (std::size_t j = 0; j < k; ++j)
                matrix_[i * k + j] =
                    (cached ? row[nodes_[j]]
                            : static_cast<std::int32_t>(frontier_.settled(nodes_[j]))) +
                    (closed && (i == k - 1) != (j == k - 1) ? kFinishPenalty : 0);
        }
        unmark();
        std::vector<std::int32_t> order(k);
        for (std::size_t i = 0; i < k; ++i)
            order[i] = static_cast<std::int32_t>(i);
        detail::improve_open_path(
            order,
            [&](std::int32_t a, std::int32_t b) {
                return matrix_[static_cast<std::size_t>(a) * k + static_cast<std::size_t>(b)];
            },
            passes, limit);
        for (std::size_t i = 0; i < k; ++i)
            order[i] = nodes_[static_cast<std::size_t>(order[i])];
        route.clear();
        if (start_stop)
            route.push_back(start);
        route.insert(route.end(), order.begin() + 1, order.end() - (closed ? 1 : 0));
        recount(r);
    }

    /// balance(), then the stops it left without goals of their own dropped (their goals all
    /// went to others): returns the robots whose routes changed.
    std::vector<std::size_t> settle() {
        if (!charge_goals_)
            return {};
        balance();
        return drop_redundant_all();
    }

    /// Drops stops whose goals are all covered elsewhere (when goals cost something: charged
    /// elsewhere or reached by another stop of the same robot), from the busiest robots first;
    /// returns the robots changed.
    std::vector<std::size_t> drop_redundant_all() {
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

    /// Robot r's route as insertion needs it: the rows of the start and of every stop, and the
    /// legs between consecutive ones (rebuilt whenever the route changes).
    struct RouteView {
        std::vector<const std::int32_t*> rows; ///< rows[0]: start, rows[i + 1]: stop i, then
                                               ///< the finish's row when there is one
        std::vector<std::int32_t> legs;        ///< legs[i]: d(rows[i] node, stop i), then the
                                               ///< leg from the last stop to the finish
        std::size_t stops = 0;
        bool closed = false; ///< the route ends on a finish
        /// Added travel of inserting c at the end (before the finish when closed).
        int at_end(std::int32_t c) const {
            return closed ? rows[stops][c] + rows[stops + 1][c] - legs[stops] : rows[stops][c];
        }
    };

    void view(std::size_t r, RouteView& out) {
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

    /// Cheapest position to insert cell c into a route: (added travel, position); position k
    /// (the number of stops) is the end. Ties go to the end, then to the earliest position:
    /// the order (travel, rank) with rank(end) = -1, rank(i) = i.
    static std::pair<int, std::size_t> insertion(const RouteView& v, std::int32_t c) {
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

    /// The added travel of inserting c at position i of the route `v` (i = stops: the end).
    static int insertion_at(const RouteView& v, std::int32_t c, std::size_t i) {
        return i == v.stops ? v.at_end(c) : v.rows[i][c] + v.rows[i + 1][c] - v.legs[i];
    }

    /// `best` = insertion(old route, c), updated to insertion(`v`, c) where `v` is the old route
    /// with one stop inserted at position p. Exactly insertion(v, c), ties included, in O(1)
    /// unless the old best was the leg the new stop broke: the new route's positions are the
    /// old ones (ranks shifted by one after p, so in the same order) less the broken one (p),
    /// plus the two legs around the new stop (p and p + 1), and the old best was the least of
    /// the old ones.
    static std::pair<int, std::size_t> insertion_after(const RouteView& v, std::int32_t c,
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

    struct Candidate {
        std::size_t robot;
        std::int32_t cell;
        int travel; ///< added travel of its cheapest insertion
        std::size_t pos;
        int gain; ///< goals it reaches that no stop covers (its robot would be charged for)
    };

    /// Re-covers `open` (goal indices with no covering stop) by cheapest insertion: the stop that
    /// keeps the makespan lowest, then the least added cost per goal. Marks the robots changed.
    void recover(std::vector<std::int32_t> open, std::vector<char>& touched) {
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
            cand_index_[cand.robot][static_cast<std::size_t>(cand.cell)] =
                static_cast<std::int32_t>(i);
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

    /// Removes the `want` stops nearest to a random stop of robot r0 (by r0's distances), from
    /// any robot: a region re-covered afresh, so stops can change hands between robots.
    void remove_related(std::size_t r0, int want, std::vector<std::int32_t>& open,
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

    /// Step 2: the large-neighbourhood search. `polish`: the second phase, which keeps the
    /// makespan and shortens any robot's route (plan length is the second aim): moves start
    /// from a random robot and are kept only when the makespan does not grow and the
    /// navigations do not either.
    void search(MakespanStats& stats, bool polish, long iterations) {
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
                     0.01 * static_cast<double>(next.navigations - current.navigations)) /
                    unit_;
                const double progress =
                    std::max(static_cast<double>(it) / static_cast<double>(iterations),
                             std::chrono::duration<double>(Clock::now() - started_).count() /
                                 std::max(options_.time_limit, 1e-9));
                const double temperature = polish ? 0.0 : annealing_ * (1.0 - progress);
                const bool keep =
                    polish ? next.makespan <= best_key.makespan &&
                                 next.navigations <= current.navigations
                           : next <= current ||
                                 (temperature > 0 && rng_.unit() < std::exp(-worse / temperature));
                const bool improves =
                    polish ? next.navigations < best_key.navigations : next < best_key;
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

    /// The penalty holding a finish at the end of reorder()'s path: above any real leg
    /// (saturated path costs are int32 max / 4), below int32 overflow when added to one.
    static constexpr std::int32_t kFinishPenalty = std::numeric_limits<std::int32_t>::max() / 4;

    /// Routes up to this many stops are re-ordered after every move that touches them.
    static constexpr std::size_t kReorderEachMove = 300;

    void restore(const Solution& saved) {
        for (std::size_t r = 0; r < robots_.size(); ++r) {
            if (sol_.route[r] == saved.route[r])
                continue;
            for (const std::int32_t c : sol_.route[r])
                cover(r, c, -1);
            for (const std::int32_t c : saved.route[r])
                cover(r, c, +1);
        }
        sol_ = saved;
        if (charge_goals_) {
            std::fill(owned_.begin(), owned_.end(), 0);
            for (const std::int32_t o : sol_.owner)
                if (o >= 0)
                    ++owned_[static_cast<std::size_t>(o)];
        }
    }

    /// The routes with each goal given to one stop (the first covering it, robots in order).
    std::vector<RobotRoute> routes() {
        std::vector<char> given(static_cast<std::size_t>(goals_), 0);
        std::vector<RobotRoute> out(robots_.size());
        for (std::size_t r = 0; r < robots_.size(); ++r) {
            const Csr& reach = robots_[r].reach_from;
            for (const std::int32_t c : sol_.route[r]) {
                CoverageStop stop{c, {}};
                for (std::int32_t k = reach.offset[c]; k < reach.offset[c + 1]; ++k)
                    if (!given[reach.target[k]] &&
                        (!charge_goals_ ||
                         sol_.owner[reach.target[k]] == static_cast<std::int32_t>(r))) {
                        given[reach.target[k]] = 1;
                        stop.goals.push_back(goal_cells_[reach.target[k]]);
                    }
                out[r].stops.push_back(std::move(stop));
            }
            out[r].cost = steps(r);
            out[r].navigations = navigation_count(r);
        }
        return out;
    }

    /// Navigations (steps) of robot r's route: its travel without a cost model, else the
    /// breadth-first distances of its legs.
    int navigation_count(std::size_t r) {
        const Robot& robot = robots_[r];
        if (robot.weight.empty())
            return sol_.navigations[r];
        // Each leg's search ends at its stop (a full search per leg made this quadratic).
        std::vector<std::int32_t> dist(static_cast<std::size_t>(n_), -1), queue;
        std::vector<char> mark(static_cast<std::size_t>(n_), 0);
        int total = 0;
        std::int32_t at = robot.start;
        for (const std::int32_t c : sol_.route[r]) {
            mark[static_cast<std::size_t>(c)] = 1;
            detail::bfs_until(robot.adjacency, at, dist.data(), queue, nullptr, mark.data(), 1);
            total += dist[static_cast<std::size_t>(c)];
            detail::reset_bfs(dist.data(), queue);
            mark[static_cast<std::size_t>(c)] = 0;
            at = c;
        }
        return total;
    }

    std::vector<Robot> robots_;
    int n_;
    std::vector<std::int32_t> goal_cells_;
    int goals_;
    MakespanOptions options_;
    DistanceRows rows_;
    Random rng_;
    Solution sol_;
    std::vector<std::int32_t> covering_;
    std::vector<std::vector<char>> is_stop_;
    Clock::time_point deadline_, started_;
    /// Starting temperature, in steps: a move one step worse is kept with probability
    /// exp(-1 / 0.3) ~ 4 % at first. Tuned on the paper's problems (benchmarks/makespan).
    static constexpr double annealing_ = 0.3;
    double unit_ = 1.0;         ///< one step's cost in the objective's units (see the constructor)
    bool charge_goals_ = false; ///< some robot's goals cost (goal_cost > 0)
    std::vector<std::vector<std::int32_t>> mine_;       ///< [robot][goal]: its stops reaching it
    std::vector<int> owned_;                            ///< per robot: goals with mine_ > 0
    std::vector<std::vector<std::int32_t>> cand_index_; ///< recover()'s [robot][cell] -> candidate
    std::vector<std::int32_t> nodes_, matrix_;          ///< scratch of reorder()
    std::vector<char> node_mark_;                       ///< scratch of reorder()
    LocalFrontier frontier_;                            ///< scratch of reorder()
};

/// Robot r's cost model, its edge costs laid out as its adjacency (build_csr's fill order).
void set_costs(Robot& robot, const RobotCosts& costs, const CellGraph& g, std::size_t r) {
    const std::string where = "route_min_makespan: robot " + std::to_string(r) + ": ";
    if (costs.stop_cost < 0 || costs.goal_cost < 0)
        throw std::invalid_argument(where + "stop and goal costs must be >= 0");
    robot.stop_cost = costs.stop_cost;
    robot.goal_cost = costs.goal_cost;
    if (costs.finish < -1 || costs.finish >= g.num_cells)
        throw std::invalid_argument(where + "finish cell " + std::to_string(costs.finish) +
                                    " outside 0.." + std::to_string(g.num_cells - 1));
    robot.finish = costs.finish;
    if (costs.edge_costs.empty())
        return;
    if (costs.edge_costs.size() * 2 != g.edges.size())
        throw std::invalid_argument(where + std::to_string(costs.edge_costs.size()) +
                                    " edge costs for " + std::to_string(g.edges.size() / 2) +
                                    " edges");
    robot.weight.assign(robot.adjacency.target.size(), 0);
    std::vector<std::int32_t> fill(robot.adjacency.offset.begin(),
                                   robot.adjacency.offset.end() - 1);
    for (std::size_t e = 0; e < costs.edge_costs.size(); ++e) {
        const std::int32_t w = costs.edge_costs[e];
        if (w <= 0)
            throw std::invalid_argument(where + "edge cost " + std::to_string(w) +
                                        " is not positive");
        const std::int32_t a = g.edges[2 * e], b = g.edges[2 * e + 1];
        robot.weight[static_cast<std::size_t>(fill[a]++)] = w;
        robot.weight[static_cast<std::size_t>(fill[b]++)] = w;
    }
}

void check_pairs(const std::vector<std::int32_t>& pairs, int n, std::size_t robot,
                 const char* what) {
    const std::string where = "route_min_makespan: robot " + std::to_string(robot) + ": ";
    if (pairs.size() % 2 != 0)
        throw std::invalid_argument(where + what + " must hold (a, b) pairs");
    for (const std::int32_t v : pairs)
        if (v < 0 || v >= n)
            throw std::invalid_argument(where + what + " names cell " + std::to_string(v) +
                                        " outside 0.." + std::to_string(n - 1));
}

} // namespace

MakespanRouting route_min_makespan(const std::vector<CellGraph>& graphs,
                                   const std::vector<std::int32_t>& goals,
                                   const MakespanOptions& options) {
    if (graphs.empty())
        throw std::invalid_argument("route_min_makespan: there are no robots");
    const int n = graphs.front().num_cells;
    if (n <= 0)
        throw std::invalid_argument("route_min_makespan: the graphs have no cells");
    if (!(options.time_limit >= 0) || options.max_iterations < 0 || options.stall_iterations < 0)
        throw std::invalid_argument("route_min_makespan: negative limits");
    std::vector<std::int32_t> goal_index(static_cast<std::size_t>(n), -1);
    for (std::size_t i = 0; i < goals.size(); ++i) {
        const std::int32_t g = goals[i];
        if (g < 0 || g >= n)
            throw std::invalid_argument("route_min_makespan: goal cell " + std::to_string(g) +
                                        " outside 0.." + std::to_string(n - 1));
        if (goal_index[g] >= 0)
            throw std::invalid_argument("route_min_makespan: goal cell " + std::to_string(g) +
                                        " listed twice");
        goal_index[g] = static_cast<std::int32_t>(i);
    }
    const int count = static_cast<int>(goals.size());
    if (!options.costs.empty() && options.costs.size() != graphs.size())
        throw std::invalid_argument("route_min_makespan: " + std::to_string(options.costs.size()) +
                                    " cost models for " + std::to_string(graphs.size()) +
                                    " robots");
    std::vector<Robot> robots(graphs.size());
    std::vector<char> reachable(goals.size(), 0);
    std::vector<std::int32_t> queue;
    for (std::size_t r = 0; r < graphs.size(); ++r) {
        const CellGraph& g = graphs[r];
        if (g.num_cells != n)
            throw std::invalid_argument("route_min_makespan: robot " + std::to_string(r) + " has " +
                                        std::to_string(g.num_cells) + " cells, not " +
                                        std::to_string(n));
        if (g.start < 0 || g.start >= n)
            throw std::invalid_argument("route_min_makespan: robot " + std::to_string(r) +
                                        ": start cell outside the graph");
        check_pairs(g.edges, n, r, "edges");
        check_pairs(g.reach, n, r, "reach");
        Robot& robot = robots[r];
        robot.adjacency = detail::build_csr(n, g.edges, true);
        if (!options.costs.empty())
            set_costs(robot, options.costs[r], g, r);
        robot.start = g.start;
        robot.start_dist.assign(static_cast<std::size_t>(n), -1);
        detail::bfs(robot.adjacency, g.start, robot.start_dist.data(), queue, nullptr);
        if (robot.finish >= 0 && robot.start_dist[static_cast<std::size_t>(robot.finish)] < 0)
            throw std::invalid_argument("route_min_makespan: robot " + std::to_string(r) +
                                        ": finish cell " + std::to_string(robot.finish) +
                                        " is not connected to its start");
        // Reach to the goals of this call only, from cells connected to the start, once each.
        std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
        for (std::size_t k = 0; k + 1 < g.reach.size(); k += 2) {
            const std::int32_t c = g.reach[k], goal = goal_index[g.reach[k + 1]];
            if (goal >= 0 && robot.start_dist[c] >= 0)
                pairs.emplace_back(c, goal);
        }
        std::sort(pairs.begin(), pairs.end());
        pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
        std::vector<std::int32_t> from, to;
        for (const auto& [c, goal] : pairs) {
            from.push_back(c);
            from.push_back(goal);
            to.push_back(goal);
            to.push_back(c);
            reachable[goal] = 1;
        }
        robot.reach_from = detail::build_csr(n, from, false);
        robot.reach_to = detail::build_csr(count, to, false);
    }
    for (std::size_t i = 0; i < goals.size(); ++i)
        if (!reachable[i])
            throw std::invalid_argument("route_min_makespan: goal cell " +
                                        std::to_string(goals[i]) + " is reached by no robot");
    if (goals.empty()) {
        MakespanRouting out;
        out.routes.resize(graphs.size());
        return out;
    }
    return Search(std::move(robots), n, goals, options).run();
}

std::vector<std::int32_t> start_distances(const std::vector<CellGraph>& graphs) {
    std::vector<std::int32_t> out, queue;
    if (graphs.empty())
        return out;
    const int n = graphs.front().num_cells;
    if (n <= 0)
        throw std::invalid_argument("start_distances: the graphs have no cells");
    out.resize(graphs.size() * static_cast<std::size_t>(n));
    for (std::size_t r = 0; r < graphs.size(); ++r) {
        const CellGraph& g = graphs[r];
        if (g.num_cells != n)
            throw std::invalid_argument("start_distances: robot " + std::to_string(r) + " has " +
                                        std::to_string(g.num_cells) + " cells, not " +
                                        std::to_string(n));
        if (g.start < 0 || g.start >= n)
            throw std::invalid_argument("start_distances: robot " + std::to_string(r) +
                                        ": start cell outside the graph");
        check_pairs(g.edges, n, r, "edges");
        detail::bfs(detail::build_csr(n, g.edges, true), g.start,
                    out.data() + r * static_cast<std::size_t>(n), queue, nullptr);
    }
    return out;
}

} // namespace actmap::coverage
