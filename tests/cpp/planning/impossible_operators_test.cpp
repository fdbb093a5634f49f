// Operators with mutex preconditions: which ones, the task without them, and what leaving them
// out changes (the relaxation) and does not (the plans), on a task small enough to check by
// hand.

#include "planning_fixtures.hpp"

#include "actmap/planning/heuristics/ff_heuristic.hpp"
#include "actmap/planning/heuristics/landmark_graph.hpp"
#include "actmap/planning/search/impossible_operators.hpp"
#include "actmap/planning/search/solve.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

using namespace actmap::planning;
using namespace actmap::planning::testing;

namespace {

// Barman's hands: (fill ?h1 ?h2 ?o) needs ?o held in one hand and the other hand empty. With
// ?h1 = ?h2 it needs (holding h o) and (handempty h) at once, which no reachable state has
// (grasp deletes (handempty h) as it adds (holding h o), leave the reverse).
const char* hands_domain = R"((define (domain hands)
  (:predicates (hand ?h) (obj ?o) (ontable ?o) (holding ?h ?o) (handempty ?h) (filled ?o))
  (:action grasp :parameters (?h ?o)
    :precondition (and (hand ?h) (obj ?o) (ontable ?o) (handempty ?h))
    :effect (and (holding ?h ?o) (not (ontable ?o)) (not (handempty ?h))))
  (:action leave :parameters (?h ?o)
    :precondition (and (hand ?h) (obj ?o) (holding ?h ?o))
    :effect (and (ontable ?o) (handempty ?h) (not (holding ?h ?o))))
  (:action fill :parameters (?h1 ?h2 ?o)
    :precondition (and (hand ?h1) (hand ?h2) (obj ?o) (holding ?h1 ?o) (handempty ?h2))
    :effect (filled ?o))))";
// The right hand holds the box, the shot is on the table: filling it takes three steps
// (grasp it with the left hand, put the box down, fill), or two with an impossible fill.
const char* hands_problem = R"((define (problem hands1) (:domain hands)
  (:objects left right shot box)
  (:init (hand left) (hand right) (obj shot) (obj box) (ontable shot) (holding right box)
         (handempty left))
  (:goal (filled shot))))";

std::set<std::string> op_names(const StripsTask& t, const std::vector<int>& ops) {
    std::set<std::string> out;
    for (int op : ops)
        out.insert(t.operator_name(op));
    return out;
}

std::vector<int> all_facts(IdRange r) { return {r.begin(), r.end()}; }

TEST(ImpossibleOperators, AreTheOnesWithMutexPreconditions) {
    const StripsTask t = read_texts(hands_domain, hands_problem);
    const Mutexes mutexes(t);
    ASSERT_TRUE(mutexes.computed());
    const std::vector<int> drop = impossible_operators(t, mutexes);
    EXPECT_EQ(op_names(t, drop),
              (std::set<std::string>{"(fill left left box)", "(fill left left shot)",
                                     "(fill right right box)", "(fill right right shot)"}));
    for (std::size_t i = 1; i < drop.size(); ++i)
        EXPECT_LT(drop[i - 1], drop[i]);
    // Each has a mutex pair among its preconditions; no other operator has one.
    for (int op = 0; op < t.num_operators(); ++op) {
        bool pair = false;
        for (int a : t.preconditions(op))
            for (int b : t.preconditions(op))
                pair |= mutexes.are_mutex(a, b);
        EXPECT_EQ(pair, op_names(t, drop).count(t.operator_name(op)) == 1) << t.operator_name(op);
    }
}

TEST(ImpossibleOperators, NoneWithoutMutexes) {
    // Gripper's operators need a ball and a free gripper in one room: none is impossible.
    const StripsTask t = read_texts(gripper_domain, gripper2_problem);
    EXPECT_TRUE(impossible_operators(t, Mutexes(t)).empty());
}

TEST(ImpossibleOperators, WithoutOperatorsKeepsTheRestAndMapsIds) {
    const StripsTask t = read_texts(hands_domain, hands_problem);
    const std::vector<int> drop = impossible_operators(t, Mutexes(t));
    std::vector<int> kept;
    const StripsTask p = without_operators(t, drop, kept);
    ASSERT_EQ(p.num_operators(), t.num_operators() - static_cast<int>(drop.size()));
    ASSERT_EQ(kept.size(), static_cast<std::size_t>(p.num_operators()));
    std::set<int> seen(drop.begin(), drop.end());
    for (int i = 0; i < p.num_operators(); ++i) {
        const int op = kept[i];
        EXPECT_EQ(seen.count(op), 0u);
        seen.insert(op);
        EXPECT_EQ(p.operator_name(i), t.operator_name(op));
        EXPECT_EQ(all_facts(p.preconditions(i)), all_facts(t.preconditions(op)));
        EXPECT_EQ(all_facts(p.add_effects(i)), all_facts(t.add_effects(op)));
        EXPECT_EQ(all_facts(p.delete_effects(i)), all_facts(t.delete_effects(op)));
        if (i > 0) {
            EXPECT_LT(kept[i - 1], op);
        }
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(t.num_operators()));
    ASSERT_EQ(p.num_facts(), t.num_facts());
    for (int f = 0; f < t.num_facts(); ++f)
        EXPECT_EQ(p.fact_name(f), t.fact_name(f));
    EXPECT_EQ(p.init(), t.init());
    EXPECT_EQ(p.goal(), t.goal());
}

TEST(ImpossibleOperators, TheRelaxationLosesTheOneHandedFill) {
    // With (fill left left shot) the relaxed plan is grasp + fill (2); without it the box must
    // be put down first (3), which is what every real plan does.
    const StripsTask t = read_texts(hands_domain, hands_problem);
    std::vector<int> kept;
    const StripsTask p = without_operators(t, impossible_operators(t, Mutexes(t)), kept);
    std::vector<std::uint64_t> bits(state_words(t.num_facts()), 0);
    for (int f : t.init())
        bits[f >> 6] |= std::uint64_t(1) << (f & 63);
    FFHeuristic with(t), without(p);
    EXPECT_EQ(with.compute(StateView{bits.data()}), 2);
    EXPECT_EQ(without.compute(StateView{bits.data()}), 3);
}

TEST(ImpossibleOperators, SolvePlansWithTheTasksOwnOperators) {
    // solve() searches the task without them and maps the plan back: the operators named in
    // the plan are the task's, applicable in turn, and the plan is the shortest (3 steps).
    const StripsTask t = read_texts(hands_domain, hands_problem);
    for (Landmarks lm : {Landmarks::full, Landmarks::goals, Landmarks::none}) {
        SolveOptions options;
        options.landmarks = lm;
        const SearchResult r = solve(t, options);
        ASSERT_EQ(r.status, SearchStatus::solved);
        ASSERT_EQ(r.plan.size(), 3u);
        std::set<int> state(t.init().begin(), t.init().end());
        for (int op : r.plan) {
            ASSERT_GE(op, 0);
            ASSERT_LT(op, t.num_operators());
            for (int f : t.preconditions(op))
                ASSERT_TRUE(state.count(f)) << t.operator_name(op);
            for (int f : t.delete_effects(op))
                state.erase(f);
            for (int f : t.add_effects(op))
                state.insert(f);
        }
        for (int f : t.goal())
            EXPECT_TRUE(state.count(f));
    }
}

TEST(ImpossibleOperators, LandmarkGraphTakesGivenMutexes) {
    // The same graph from given mutexes as from its own.
    const StripsTask t = read_texts(hands_domain, hands_problem);
    const Mutexes mutexes(t);
    const LandmarkGraph own(t), given(t, &mutexes);
    ASSERT_EQ(own.size(), given.size());
    EXPECT_EQ(own.num_reasonable_orderings(), given.num_reasonable_orderings());
    EXPECT_EQ(own.num_mutex_pairs(), given.num_mutex_pairs());
    for (int i = 0; i < own.size(); ++i) {
        EXPECT_EQ(all_facts(own.facts(i)), all_facts(given.facts(i)));
        EXPECT_EQ(own.children(i), given.children(i));
        EXPECT_EQ(own.reasonable_children(i), given.reasonable_children(i));
    }
}

} // namespace
