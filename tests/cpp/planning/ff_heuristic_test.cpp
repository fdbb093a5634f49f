// The FF heuristic's supporter cache must not change any value: h and the preferred operators
// of every state equal those of a fresh exploration from the whole state (the computation the
// heuristic did before it had a cache), on coverage-like tasks (where projections repeat and
// the cache answers) and on random tasks with several preconditions and add effects.

#include "actmap/planning/heuristics/ff_heuristic.hpp"
#include "actmap/planning/search/successor_generator.hpp"
#include "actmap/planning/task/task_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

using namespace actmap::planning;

namespace {

struct Value {
    int h;
    std::vector<int> preferred;
};

// FF from scratch: explore from every true fact, extract, keep the applicable plan operators.
Value reference_ff(const StripsTask& task, StateView state) {
    std::vector<int> open;
    for (int g : task.goal())
        if (!state.has(g))
            open.push_back(g);
    if (open.empty())
        return {0, {}};
    RelaxedExploration exploration(task);
    exploration.explore(state, RelaxedCostKind::add, &open);
    for (int g : open)
        if (exploration.cost(g) == RelaxedExploration::unreachable)
            return {Heuristic::dead_end, {}};
    std::vector<int> plan;
    const int h = exploration.relaxed_plan(open.data(), static_cast<int>(open.size()), &plan);
    SuccessorGenerator successors(task);
    std::vector<int> preferred;
    for (int op : plan)
        if (successors.is_applicable(op, state))
            preferred.push_back(op);
    std::sort(preferred.begin(), preferred.end());
    return {h, preferred};
}

// Random walks from the initial state (restarting now and then), comparing every state.
void compare_on_walks(const StripsTask& task, FFHeuristic& ff, int steps, unsigned seed) {
    std::mt19937 rng(seed);
    SuccessorGenerator successors(task);
    const int words = std::max(1, state_words(task.num_facts()));
    std::vector<std::uint64_t> state(words, 0);
    auto restart = [&] {
        std::fill(state.begin(), state.end(), 0);
        for (int f : task.init())
            state[f >> 6] |= std::uint64_t(1) << (f & 63);
    };
    restart();
    std::vector<int> applicable;
    for (int step = 0; step < steps; ++step) {
        const StateView view{state.data()};
        const Value want = reference_ff(task, view);
        const int h = ff.compute(view);
        ASSERT_EQ(h, want.h) << "step " << step;
        if (h != Heuristic::dead_end) {
            ASSERT_EQ(ff.preferred_operators(), want.preferred) << "step " << step;
        }
        successors.applicable(view, applicable);
        if (applicable.empty() || rng() % 50 == 0) {
            restart();
            continue;
        }
        const int op = applicable[rng() % applicable.size()];
        for (int f : task.delete_effects(op))
            state[f >> 6] &= ~(std::uint64_t(1) << (f & 63));
        for (int f : task.add_effects(op))
            state[f >> 6] |= std::uint64_t(1) << (f & 63);
    }
}

// A robot on an n x n grid of cells (8-neighbour moves) actuating every cell within two
// steps of where it stands: the shape of a coverage task (only "at" facts trigger anything).
StripsTask coverage_grid(int n) {
    TaskBuilder b;
    auto at = [&](int i, int j) { return i * n + j; };
    for (int c = 0; c < n * n; ++c)
        b.add_fact("at " + std::to_string(c));
    for (int c = 0; c < n * n; ++c)
        b.add_fact("done " + std::to_string(c));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int di = -2; di <= 2; ++di)
                for (int dj = -2; dj <= 2; ++dj) {
                    const int a = i + di, c = j + dj;
                    if (a < 0 || c < 0 || a >= n || c >= n)
                        continue;
                    if (std::max(std::abs(di), std::abs(dj)) == 1)
                        b.add_operator("move", {at(i, j)}, {at(a, c)}, {at(i, j)});
                    b.add_operator("act", {at(i, j)}, {n * n + at(a, c)}, {});
                }
    b.set_init({at(n / 2, 1)});
    std::vector<int> goals;
    for (int c = 0; c < n * n; c += 3)
        goals.push_back(n * n + c);
    b.set_goal(goals);
    return b.build();
}

// Random operators with 0-3 preconditions and 1-3 add effects over `facts` facts, some of which
// no operator needs (sinks) and some goals nothing achieves when `dead_ends`.
StripsTask random_task(int facts, int ops, unsigned seed, bool dead_ends) {
    std::mt19937 rng(seed);
    TaskBuilder b;
    for (int f = 0; f < facts; ++f)
        b.add_fact("f" + std::to_string(f));
    const int sources = facts * 2 / 3; // preconditions come from here; the rest are sinks
    const int reachable = dead_ends ? facts - 2 : facts;
    for (int op = 0; op < ops; ++op) {
        std::vector<int> pre, add, del;
        for (int k = rng() % 4; k > 0; --k)
            pre.push_back(static_cast<int>(rng() % sources));
        for (int k = 1 + rng() % 3; k > 0; --k)
            add.push_back(static_cast<int>(rng() % reachable));
        for (int k = rng() % 3; k > 0; --k)
            del.push_back(static_cast<int>(rng() % sources));
        b.add_operator("op" + std::to_string(op), pre, add, del);
    }
    b.set_init({0, 1});
    std::vector<int> goals;
    for (int f = 2; f < facts; f += 4)
        goals.push_back(f);
    goals.push_back(facts - 1);
    b.set_goal(goals);
    return b.build();
}

} // namespace

TEST(FFHeuristicCache, CoverageGridValuesEqualFreshExplorations) {
    const StripsTask task = coverage_grid(9);
    FFHeuristic ff(task);
    compare_on_walks(task, ff, 3000, 1);
    EXPECT_TRUE(ff.cache_enabled());
    EXPECT_GT(ff.cache_hits(), 1000); // the walk revisits cells: most states are answered
}

TEST(FFHeuristicCache, EvictedEntriesAreRecomputedTheSame) {
    const StripsTask task = coverage_grid(12);
    // Room for 64 entries (the least the cache runs with), fewer than the 144 cells.
    const std::size_t entry = static_cast<std::size_t>(task.num_facts()) +
                              sizeof(std::uint64_t) * state_words(task.num_facts());
    FFHeuristic ff(task, 64 * entry);
    compare_on_walks(task, ff, 4000, 2);
    EXPECT_TRUE(ff.cache_enabled());
    EXPECT_GT(ff.cache_hits(), 0);
}

TEST(FFHeuristicCache, RandomTasksWithSeveralPreconditionsAndAdds) {
    long long hits = 0;
    for (unsigned seed = 0; seed < 40; ++seed) {
        const StripsTask task = random_task(30, 60, seed, seed % 3 == 0);
        FFHeuristic ff(task);
        compare_on_walks(task, ff, 300, seed);
        if (HasFatalFailure())
            FAIL() << "seed " << seed;
        hits += ff.cache_hits();
    }
    EXPECT_GT(hits, 1000); // the cache answered (with several preconditions and adds)
}

TEST(FFHeuristicCache, TurnsItselfOffWhenProjectionsDoNotRepeat) {
    // A one-way chain of 3,000 positions: no state's projection is ever seen twice.
    TaskBuilder b;
    const int n = 3000;
    for (int i = 0; i < n; ++i)
        b.add_fact("x" + std::to_string(i));
    for (int i = 0; i + 1 < n; ++i)
        b.add_operator("step" + std::to_string(i), {i}, {i + 1}, {i});
    b.set_init({0});
    b.set_goal({n - 1});
    const StripsTask task = b.build();
    FFHeuristic ff(task);
    std::vector<std::uint64_t> state(state_words(n), 0);
    for (int i = 0; i + 1 < n; ++i) {
        std::fill(state.begin(), state.end(), 0);
        state[i >> 6] |= std::uint64_t(1) << (i & 63);
        ASSERT_EQ(ff.compute(StateView{state.data()}), n - 1 - i);
    }
    EXPECT_FALSE(ff.cache_enabled());
    EXPECT_EQ(ff.cache_hits(), 0);
}

TEST(FFHeuristicCache, TooSmallABudgetMeansNoCache) {
    const StripsTask task = coverage_grid(5);
    FFHeuristic ff(task, 100);
    compare_on_walks(task, ff, 200, 3);
    EXPECT_FALSE(ff.cache_enabled());
    EXPECT_EQ(ff.cache_hits(), 0);
}
