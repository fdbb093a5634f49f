// Relaxed costs on a task small enough to check by hand.

#include "actmap/planning/heuristics/relaxed_costs.hpp"
#include "actmap/planning/task/task_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

using namespace actmap::planning;

namespace {
// s --op0--> {a, b}; {a, b} --op1--> g; s --op2--> c --op3--> d; e has no achiever.
StripsTask diamond() {
    TaskBuilder b;
    const int s = b.add_fact("s"), a = b.add_fact("a"), bb = b.add_fact("b"), g = b.add_fact("g"),
              c = b.add_fact("c"), d = b.add_fact("d");
    b.add_fact("e");
    b.add_operator("op0", {s}, {a, bb}, {});
    b.add_operator("op1", {a, bb}, {g}, {});
    b.add_operator("op2", {s}, {c}, {});
    b.add_operator("op3", {c}, {d}, {});
    b.set_init({s});
    b.set_goal({g, d});
    return b.build();
}
} // namespace

TEST(RelaxedCosts, HandChecked) {
    StripsTask t = diamond();
    const std::vector<int> facts = {3, 5, 6, 0, 1}; // g, d, e, s, a
    // g: h_max = 2, h_add = 1 + 1 + 1 = 3 (a and b counted apart), FF = 2 (op0, op1).
    EXPECT_EQ(relaxed_costs(t, RelaxedCostKind::max, facts), (std::vector<int>{2, 2, -1, 0, 1}));
    EXPECT_EQ(relaxed_costs(t, RelaxedCostKind::add, facts), (std::vector<int>{3, 2, -1, 0, 1}));
    EXPECT_EQ(relaxed_plan_costs(t, facts), (std::vector<int>{2, 2, -1, 0, 1}));
}

TEST(RelaxedCosts, RejectsBadFact) {
    StripsTask t = diamond();
    EXPECT_THROW(relaxed_plan_costs(t, {99}), std::invalid_argument);
}

TEST(RelaxedCosts, OneExplorationEqualsOneFFRunPerGoal) {
    // A 6x6 grid where every cell must be visited: many ties between supporters.
    TaskBuilder b;
    const int n = 6;
    auto at = [&](int i, int j) { return i * n + j; };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            b.add_fact("at " + std::to_string(i) + " " + std::to_string(j));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            b.add_fact("seen " + std::to_string(i) + " " + std::to_string(j));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (auto [di, dj] : {std::pair{0, 1}, {1, 0}, {0, -1}, {-1, 0}}) {
                const int a = i + di, c = j + dj;
                if (a < 0 || c < 0 || a >= n || c >= n)
                    continue;
                b.add_operator("move", {at(i, j)}, {at(a, c), n * n + at(a, c)}, {at(i, j)});
            }
    b.set_init({at(0, 0)});
    std::vector<int> goals;
    for (int k = 0; k < n * n; ++k)
        goals.push_back(n * n + k);
    b.set_goal(goals);
    StripsTask t = b.build();
    const std::vector<int> all = relaxed_plan_costs(t, goals);
    RelaxedExploration single(t);
    for (size_t k = 0; k < goals.size(); ++k) {
        const std::vector<int> one = {goals[k]};
        single.explore(t.init(), RelaxedCostKind::add, &one);
        ASSERT_NE(single.cost(goals[k]), RelaxedExploration::unreachable);
        EXPECT_EQ(single.relaxed_plan(one.data(), 1, nullptr), all[k]) << k;
    }
    EXPECT_EQ(all[n * n - 1], 2 * (n - 1)); // the far corner: Manhattan distance
}

namespace {
// h_add / h_max by naive fixpoint iteration (order-free), -1 for unreachable facts.
std::vector<int> naive_costs(const StripsTask& t, const std::vector<int>& init, bool add) {
    std::vector<long long> cost(t.num_facts(), -1);
    for (int f : init)
        cost[f] = 0;
    for (bool changed = true; changed;) {
        changed = false;
        for (int op = 0; op < t.num_operators(); ++op) {
            long long c = 0;
            bool ok = true;
            for (int p : t.preconditions(op)) {
                if (cost[p] < 0) {
                    ok = false;
                    break;
                }
                c = add ? c + cost[p] : std::max(c, cost[p]);
            }
            if (!ok)
                continue;
            for (int f : t.add_effects(op))
                if (cost[f] < 0 || c + 1 < cost[f]) {
                    cost[f] = c + 1;
                    changed = true;
                }
        }
    }
    return std::vector<int>(cost.begin(), cost.end());
}
} // namespace

TEST(RelaxedCosts, ExplorationEqualsNaiveFixpointWithSinkFacts) {
    // Random tasks where a third of the facts trigger nothing (they are settled as soon as they
    // are reached, without the queue): every cost equals the fixpoint's, with and without
    // targets, and every settled fact's supporter achieves it at its cost.
    for (unsigned seed = 0; seed < 60; ++seed) {
        std::mt19937 rng(seed);
        const int n = 24, sources = 16;
        TaskBuilder b;
        for (int f = 0; f < n; ++f)
            b.add_fact("f" + std::to_string(f));
        for (int op = 0; op < 40; ++op) {
            std::vector<int> pre, add;
            for (int k = rng() % 3; k > 0; --k)
                pre.push_back(static_cast<int>(rng() % sources));
            for (int k = 1 + rng() % 2; k > 0; --k)
                add.push_back(static_cast<int>(rng() % n));
            b.add_operator("op" + std::to_string(op), pre, add, {});
        }
        b.set_init({0});
        b.set_goal({n - 1});
        const StripsTask t = b.build();
        for (bool add : {true, false}) {
            const RelaxedCostKind kind = add ? RelaxedCostKind::add : RelaxedCostKind::max;
            const std::vector<int> want = naive_costs(t, t.init(), add);
            RelaxedExploration e(t);
            e.explore(t.init(), kind, nullptr);
            for (int f = 0; f < n; ++f) {
                ASSERT_EQ(e.cost(f), want[f]) << "seed " << seed << " fact " << f;
                if (want[f] <= 0)
                    continue;
                const int op = e.supporter(f);
                ASSERT_GE(op, 0);
                long long c = 0;
                for (int p : t.preconditions(op))
                    c = add ? c + want[p] : std::max<long long>(c, want[p]);
                EXPECT_EQ(c + 1, want[f]) << "seed " << seed << " fact " << f;
            }
            const std::vector<int> targets = {n - 1, n - 2, static_cast<int>(seed % n)};
            e.explore(t.init(), kind, &targets);
            for (int f : targets)
                EXPECT_EQ(e.cost(f), want[f]) << "seed " << seed << " target " << f;
        }
    }
}
