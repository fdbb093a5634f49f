// Relaxed costs on a task small enough to check by hand.

#include "actmap/planning/heuristics/relaxed_costs.hpp"
#include "actmap/planning/task/task_builder.hpp"

#include <gtest/gtest.h>

using namespace actmap::planning;

namespace {
// s --op0--> {a, b}; {a, b} --op1--> g; s --op2--> c --op3--> d; e has no achiever.
StripsTask diamond() {
    TaskBuilder b;
    const int s = b.add_fact("s"), a = b.add_fact("a"), bb = b.add_fact("b"),
              g = b.add_fact("g"), c = b.add_fact("c"), d = b.add_fact("d");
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
