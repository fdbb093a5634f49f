// Landmark graph and landmark count, checked by hand on gripper with two balls.

#include "planning_fixtures.hpp"

#include "actmap/planning/heuristics/landmark_count_heuristic.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

using namespace actmap::planning;
using namespace actmap::planning::testing;

namespace {

std::set<std::string> names(const StripsTask& t, IdRange facts) {
    std::set<std::string> out;
    for (int f : facts)
        out.insert(t.fact_name(f));
    return out;
}

int find(const StripsTask& t, const LandmarkGraph& g, const std::set<std::string>& facts) {
    for (int i = 0; i < g.size(); ++i)
        if (names(t, g.facts(i)) == facts)
            return i;
    return -1;
}

int op_named(const StripsTask& t, const std::string& name) {
    for (int op = 0; op < t.num_operators(); ++op)
        if (t.operator_name(op) == name)
            return op;
    return -1;
}

} // namespace

TEST(LandmarkGraph, GripperTwoBallsByHand) {
    StripsTask t = read_texts(gripper_domain, gripper2_problem);
    LandmarkGraph g(t);
    // Goals; at-robby roomb (shared by every drop in roomb); at-robby rooma (shared by the only
    // move to roomb); per ball, "carried by left or right" (every drop needs a carry). The
    // first achievers of a carry are the picks in rooma only (a pick in roomb needs the ball
    // there, which needs a carry first), so "ball in rooma" and "robby in rooma" come before it.
    EXPECT_EQ(g.size(), 8);
    const int goal1 = find(t, g, {"(at ball1 roomb)"});
    const int goal2 = find(t, g, {"(at ball2 roomb)"});
    const int robby_b = find(t, g, {"(at-robby roomb)"});
    const int robby_a = find(t, g, {"(at-robby rooma)"});
    const int carry1 = find(t, g, {"(carry ball1 left)", "(carry ball1 right)"});
    const int carry2 = find(t, g, {"(carry ball2 left)", "(carry ball2 right)"});
    const int ball1_a = find(t, g, {"(at ball1 rooma)"});
    ASSERT_TRUE(goal1 >= 0 && goal2 >= 0 && robby_b >= 0 && robby_a >= 0 && carry1 >= 0 &&
                carry2 >= 0 && ball1_a >= 0);
    EXPECT_TRUE(g.is_goal(goal1));
    EXPECT_FALSE(g.is_goal(robby_b));
    EXPECT_TRUE(g.is_initially_true(robby_a));
    EXPECT_FALSE(g.is_initially_true(carry1));
    EXPECT_EQ(std::set<int>(g.children(robby_b).begin(), g.children(robby_b).end()),
              (std::set<int>{goal1, goal2}));
    EXPECT_EQ(std::set<int>(g.children(robby_a).begin(), g.children(robby_a).end()),
              (std::set<int>{robby_b, carry1, carry2}));
    EXPECT_EQ(g.children(carry1), std::vector<int>{goal1});
    EXPECT_EQ(g.children(ball1_a), std::vector<int>{carry1});
    EXPECT_EQ(g.parents(goal1).size(), 2u);
    for (int lm = 0; lm < g.size(); ++lm)
        EXPECT_TRUE(g.has_first_achiever(lm) || g.is_initially_true(lm)) << lm;
}

TEST(LandmarkCount, PathDependentCounts) {
    StripsTask t = read_texts(gripper_domain, gripper2_problem);
    LandmarkCountHeuristic h(t);
    std::vector<std::uint64_t> bits(state_words(t.num_facts()), 0);
    auto apply = [&](const std::string& name) {
        const int op = op_named(t, name);
        EXPECT_GE(op, 0) << name;
        for (int f : t.delete_effects(op))
            bits[f >> 6] &= ~(std::uint64_t(1) << (f & 63));
        for (int f : t.add_effects(op))
            bits[f >> 6] |= std::uint64_t(1) << (f & 63);
    };
    for (int f : t.init())
        bits[f >> 6] |= std::uint64_t(1) << (f & 63);
    h.notify_state(0, -1, StateView{bits.data()});
    EXPECT_EQ(h.compute(StateView{bits.data()}), 5); // all but at-robby rooma
    apply("(pick ball1 rooma left)");
    h.notify_state(1, 0, StateView{bits.data()});
    EXPECT_EQ(h.compute(StateView{bits.data()}), 4);
    apply("(move rooma roomb)");
    h.notify_state(2, 1, StateView{bits.data()});
    // at-robby roomb is reached, but at-robby rooma is needed again: it is a greedy-necessary
    // parent of "carry ball2", which is not past yet.
    EXPECT_EQ(h.compute(StateView{bits.data()}), 4);
    apply("(move roomb rooma)");
    h.notify_state(3, 2, StateView{bits.data()});
    // at-robby roomb was reached but is false while the goals after it are not: needed again.
    EXPECT_EQ(h.compute(StateView{bits.data()}), 4);
    // A sibling of state 1 reached from the initial state does not inherit state 2's bits.
    h.notify_state(4, 0, StateView{bits.data()});
    EXPECT_EQ(h.compute(StateView{bits.data()}), 4);
}
