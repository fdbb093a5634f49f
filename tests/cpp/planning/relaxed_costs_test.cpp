// Relaxed costs on a task small enough to check by hand.

#include "actmap/planning/heuristics/relaxed_costs.hpp"
#include "actmap/planning/task/task_builder.hpp"

#include <gtest/gtest.h>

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
