// Grounding counts checked by hand on small tasks, and what grounding folds away.

#include "planning_fixtures.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

using namespace actmap::planning;
using namespace actmap::planning::testing;

TEST(Grounder, GripperTwoBallsCountsByHand) {
    StripsTask task = read_texts(gripper_domain, gripper2_problem);
    // Fluents: at-robby x 2 rooms, at x 2 balls x 2 rooms, free x 2, carry x 2 balls x 2
    // grippers = 12; room/ball/gripper are static and folded away.
    EXPECT_EQ(task.num_facts(), 12);
    // move: 2 (move a a adds what it needs and deletes nothing net: dropped);
    // pick and drop: 2 balls x 2 rooms x 2 grippers each.
    EXPECT_EQ(task.num_operators(), 18);
    EXPECT_EQ(task.init().size(), 5u); // at-robby rooma, free x 2, at ball x 2
    EXPECT_EQ(task.goal().size(), 2u);
    EXPECT_GE(task.fact_index("(carry ball1 left)"), 0);
    EXPECT_EQ(task.fact_index("(room rooma)"), -1);
}

TEST(Grounder, CoverageThreeWaypoints) {
    StripsTask task =
        read_texts(read_file(data_file("domains/coverage.pddl")), coverage3_problem());
    // at r1 w0..w2 (w3 is not connected: unreachable), actuated w0..w2.
    EXPECT_EQ(task.num_facts(), 6);
    // navigate: 4 directed edges; actuate: 4 reachable pairs whose robot position is reachable.
    EXPECT_EQ(task.num_operators(), 8);
    EXPECT_EQ(task.fact_index("(at r1 w3)"), -1);
    int nav = 0, act = 0;
    for (const std::string& name : task.operator_names()) {
        nav += name.rfind("(navigate ", 0) == 0;
        act += name.rfind("(actuate ", 0) == 0;
    }
    EXPECT_EQ(nav, 4);
    EXPECT_EQ(act, 4);
    // Statics are gone from preconditions: navigate needs only (at r1 from).
    const int op = [&] {
        for (int o = 0; o < task.num_operators(); ++o)
            if (task.operator_name(o) == "(navigate r1 w0 w1)")
                return o;
        return -1;
    }();
    ASSERT_GE(op, 0);
    ASSERT_EQ(task.preconditions(op).size(), 1);
    EXPECT_EQ(task.fact_name(task.preconditions(op)[0]), "(at r1 w0)");
}

TEST(Grounder, TypesEitherEqualityAndNegativePreconditions) {
    const std::string d = R"((define (domain t)
      (:requirements :typing :equality :negative-preconditions)
      (:types car bike - vehicle vehicle place)
      (:constants home - place)
      (:predicates (at ?v - vehicle ?p - place) (locked ?p - place) (blocked ?p - place))
      (:action drive :parameters (?v - (either car bike) ?from ?to - place)
        :precondition (and (at ?v ?from) (not (= ?from ?to)) (not (locked ?to))
                           (not (blocked ?to)))
        :effect (and (at ?v ?to) (not (at ?v ?from))))
      (:action block :parameters (?p - place) :precondition (not (= ?p home))
        :effect (blocked ?p))))";
    const std::string p = R"((define (problem t1) (:domain t)
      (:objects c - car b - bike shop gym - place)
      (:init (at c home) (locked gym))
      (:goal (and (at c shop) (not (blocked shop))))))";
    StripsTask task = read_texts(d, p);
    // Reachable: at c {home, shop} (gym is locked, a static fact), blocked {shop, gym}.
    EXPECT_EQ(task.num_facts(), 4);
    // drive c home->shop, shop->home; block shop, block gym.
    EXPECT_EQ(task.num_operators(), 4);
    for (int op = 0; op < task.num_operators(); ++op) {
        const std::string& name = task.operator_name(op);
        if (name == "(drive c home shop)") {
            // (not (blocked shop)) is on a fluent that can become true: it stays.
            ASSERT_EQ(task.negative_preconditions(op).size(), 1);
            EXPECT_EQ(task.fact_name(task.negative_preconditions(op)[0]), "(blocked shop)");
        } else if (name == "(drive c shop home)") {
            // (blocked home) can never become true (block excludes home): dropped.
            EXPECT_EQ(task.negative_preconditions(op).size(), 0);
        } else {
            EXPECT_EQ(name.rfind("(block ", 0), 0u) << name;
        }
    }
    ASSERT_EQ(task.negative_goal().size(), 1u);
    EXPECT_EQ(task.fact_name(task.negative_goal()[0]), "(blocked shop)");
}

TEST(Grounder, DeterministicOrder) {
    StripsTask a = read_texts(gripper_domain, gripper2_problem);
    StripsTask b = read_texts(gripper_domain, gripper2_problem);
    EXPECT_EQ(a.fact_names(), b.fact_names());
    EXPECT_EQ(a.operator_names(), b.operator_names());
}

TEST(Grounder, UnreachableGoalBecomesFactWithoutAchiever) {
    StripsTask task = read_texts(read_file(data_file("domains/coverage.pddl")),
                                 coverage3_problem("(actuated w3)"));
    const int g = task.fact_index("(actuated w3)");
    ASSERT_GE(g, 0);
    for (int op = 0; op < task.num_operators(); ++op)
        for (int f : task.add_effects(op))
            EXPECT_NE(f, g);
}

TEST(Grounder, TimeLimitStopsAGroundingBlowUp) {
    // Six free parameters over 40 objects: 4 billion ground actions.
    const std::string d = "(define (domain big) (:predicates (p ?a ?b ?c ?d ?e ?f))\n"
                          "  (:action make :parameters (?a ?b ?c ?d ?e ?f)\n"
                          "   :effect (p ?a ?b ?c ?d ?e ?f)))";
    std::string p = "(define (problem big1) (:domain big) (:objects";
    for (int i = 0; i < 40; ++i)
        p += " o" + std::to_string(i);
    p += ") (:init) (:goal (p o1 o2 o3 o4 o5 o6)))";
    const auto start = std::chrono::steady_clock::now();
    EXPECT_THROW(read_task(PddlSource::from_text(d, "<domain>"),
                           PddlSource::from_text(p, "<problem>"), 0.05),
                 GroundingTimeout);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(elapsed, 2.0);
}
