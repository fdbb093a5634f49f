// Reasonable orderings, first achievers, dead ends and preferred operators of the landmark
// graph and the landmark-count heuristic, on tasks small enough to check by hand.

#include "planning_fixtures.hpp"

#include "actmap/planning/heuristics/landmark_count_heuristic.hpp"
#include "actmap/planning/search/solve.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

using namespace actmap::planning;
using namespace actmap::planning::testing;

namespace {

/// Packs facts into a state and applies operators by name, for path-dependent checks.
class Path {
  public:
    explicit Path(const StripsTask& t) : t_(t), bits_(state_words(t.num_facts()), 0) {
        for (int f : t.init())
            bits_[f >> 6] |= std::uint64_t(1) << (f & 63);
    }
    void apply(const std::string& name) {
        int op = -1;
        for (int o = 0; o < t_.num_operators(); ++o)
            if (t_.operator_name(o) == name)
                op = o;
        ASSERT_GE(op, 0) << name;
        for (int f : t_.delete_effects(op))
            bits_[f >> 6] &= ~(std::uint64_t(1) << (f & 63));
        for (int f : t_.add_effects(op))
            bits_[f >> 6] |= std::uint64_t(1) << (f & 63);
    }
    StateView state() const { return StateView{bits_.data()}; }

  private:
    const StripsTask& t_;
    std::vector<std::uint64_t> bits_;
};

/// True when the plan is applicable from the initial state and ends in a goal state.
bool reaches_goal(const StripsTask& t, const std::vector<int>& plan) {
    std::set<int> state(t.init().begin(), t.init().end());
    for (int op : plan) {
        for (int f : t.preconditions(op))
            if (!state.count(f))
                return false;
        for (int f : t.delete_effects(op))
            state.erase(f);
        for (int f : t.add_effects(op))
            state.insert(f);
    }
    for (int f : t.goal())
        if (!state.count(f))
            return false;
    return true;
}

int landmark_of(const StripsTask& t, const LandmarkGraph& g, const std::string& fact) {
    const int f = t.fact_index(fact);
    for (int lm : g.landmarks_of(f))
        if (g.facts(lm).size() == 1)
            return lm;
    return -1;
}

// Making `a` destroys `b`: a ->r b, so b made first is still (again) a future landmark.
const char* destroy_domain = R"((define (domain destroy)
  (:predicates (a) (b) (p))
  (:action make-a :precondition (p) :effect (and (a) (not (b))))
  (:action make-b :precondition (p) :effect (b))))";
const char* destroy_problem = R"((define (problem destroy1) (:domain destroy)
  (:init (p)) (:goal (and (a) (b)))))";

// `q` is needed by the only way to the goal and can be spoiled for good.
const char* spoil_domain = R"((define (domain spoil)
  (:predicates (q) (g) (s) (r))
  (:action finish :precondition (q) :effect (g))
  (:action spoil :precondition (q) :effect (and (s) (not (q))))
  (:action late :precondition (r) :effect (g))))";

} // namespace

TEST(LandmarkOrderings, AchieverThatDeletesAGoalIsReasonablyBeforeIt) {
    StripsTask t = read_texts(destroy_domain, destroy_problem);
    LandmarkGraph g(t);
    const int a = landmark_of(t, g, "(a)"), b = landmark_of(t, g, "(b)");
    ASSERT_TRUE(a >= 0 && b >= 0);
    EXPECT_EQ(g.reasonable_children(a), std::vector<int>{b});
    EXPECT_TRUE(g.reasonable_children(b).empty()); // making b deletes nothing
    EXPECT_EQ(g.num_reasonable_orderings(), 1);

    LandmarkCountHeuristic h(t);
    Path first_b(t);
    h.notify_state(0, -1, first_b.state());
    EXPECT_EQ(h.compute(first_b.state()), 2);
    first_b.apply("(make-b)");
    h.notify_state(1, 0, first_b.state());
    EXPECT_EQ(h.compute(first_b.state()), 2); // b is true, but a is not past: b future again
    Path first_a(t);
    first_a.apply("(make-a)");
    h.notify_state(2, 0, first_a.state());
    EXPECT_EQ(h.compute(first_a.state()), 1);
    first_a.apply("(make-b)");
    h.notify_state(3, 2, first_a.state());
    EXPECT_EQ(h.compute(first_a.state()), 0);

    SearchResult r = solve(t);
    ASSERT_EQ(r.status, SearchStatus::solved);
    EXPECT_TRUE(reaches_goal(t, r.plan));
    EXPECT_EQ(r.plan.size(), 2u);
}

TEST(LandmarkOrderings, SpoiledNeededLandmarkIsADeadEnd) {
    StripsTask t = read_texts(spoil_domain, R"((define (problem s1) (:domain spoil)
      (:init (q)) (:goal (g))))");
    LandmarkGraph g(t);
    const int q = landmark_of(t, g, "(q)"), goal = landmark_of(t, g, "(g)");
    ASSERT_TRUE(q >= 0 && goal >= 0);
    // `late` adds g but needs r, which nothing achieves: only `finish` is a first achiever.
    EXPECT_EQ(g.children(q), std::vector<int>{goal});
    EXPECT_TRUE(g.has_first_achiever(goal));
    EXPECT_FALSE(g.has_achiever(q));

    LandmarkCountHeuristic h(t);
    Path p(t);
    h.notify_state(0, -1, p.state());
    EXPECT_EQ(h.compute(p.state()), 1);
    p.apply("(spoil)");
    h.notify_state(1, 0, p.state());
    // q must hold again before g, and no operator adds q.
    EXPECT_EQ(h.compute(p.state()), Heuristic::dead_end);
}

TEST(LandmarkOrderings, LandmarkWithoutFirstAchieverMakesTheStartADeadEnd) {
    StripsTask t = read_texts(spoil_domain, R"((define (problem s2) (:domain spoil)
      (:init (s)) (:goal (g))))");
    LandmarkGraph g(t);
    const int goal = landmark_of(t, g, "(g)");
    ASSERT_GE(goal, 0);
    // q and r are both out of reach, so no operator can ever add g (the reader drops those
    // that can never apply).
    EXPECT_FALSE(g.has_first_achiever(goal));
    LandmarkCountHeuristic h(t);
    Path p(t);
    h.notify_state(0, -1, p.state());
    EXPECT_EQ(h.compute(p.state()), Heuristic::dead_end);
    EXPECT_EQ(solve(t).status, SearchStatus::unsolvable);
}

TEST(LandmarkOrderings, PreferredOperatorsAchieveFutureLandmarks) {
    StripsTask t = read_texts(gripper_domain, gripper2_problem);
    LandmarkCountHeuristic plain(t), preferring(t, true);
    Path p(t);
    plain.notify_state(0, -1, p.state());
    preferring.notify_state(0, -1, p.state());
    EXPECT_EQ(plain.compute(p.state()), preferring.compute(p.state()));
    EXPECT_TRUE(plain.preferred_operators().empty()); // lama-first: pref=false
    std::set<std::string> names;
    for (int op : preferring.preferred_operators())
        names.insert(t.operator_name(op));
    // Picks in rooma achieve the carry landmarks, the move achieves at-robby roomb.
    EXPECT_EQ(names, (std::set<std::string>{"(move rooma roomb)", "(pick ball1 rooma left)",
                                            "(pick ball1 rooma right)", "(pick ball2 rooma left)",
                                            "(pick ball2 rooma right)"}));
    SolveOptions o;
    o.landmark_preferred = true;
    SearchResult r = solve(t, o);
    ASSERT_EQ(r.status, SearchStatus::solved);
    EXPECT_TRUE(reaches_goal(t, r.plan));
}
