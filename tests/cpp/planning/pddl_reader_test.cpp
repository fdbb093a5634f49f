// Error messages of the PDDL reader: one test per kind of bad input, position checked.

#include "planning_fixtures.hpp"

#include "actmap/errors.hpp"

#include <gtest/gtest.h>

using namespace actmap::planning;
using namespace actmap::planning::testing;

namespace {

const char* tiny_problem = "(define (problem p) (:domain d) (:objects a b) (:init (p a)) "
                           "(:goal (q a)))";

std::string domain_with(const std::string& action_body) {
    return "(define (domain d)\n"
           "  (:requirements :strips :typing)\n"
           "  (:types thing)\n"
           "  (:predicates (p ?x) (q ?x))\n"
           "  (:action act :parameters (?x)\n" +
           action_body + "))\n";
}

/// The PddlError message for domain/problem texts ("" when no error).
std::string error_of(const std::string& domain, const std::string& problem = tiny_problem) {
    return pddl_error_of(domain, problem);
}

} // namespace

TEST(PddlReader, PddlErrorIsInvalidArgument) {
    EXPECT_THROW(read_texts("(define", tiny_problem), std::invalid_argument);
}

TEST(PddlReader, UnclosedParenthesisNamesTheInnermostOpenList) {
    EXPECT_EQ(error_of("(define (domain d)\n  (:predicates (p ?x)\n"),
              "<domain>:2:3: unbalanced parentheses: '(' opened here is never closed");
}

TEST(PddlReader, ExtraClosingParenthesis) {
    EXPECT_EQ(error_of("(define (domain d))\n )"),
              "<domain>:2:2: unbalanced parentheses: ')' without a matching '('");
}

TEST(PddlReader, UnknownPredicate) {
    EXPECT_EQ(error_of(domain_with("   :precondition (r ?x) :effect (q ?x)")),
              "<domain>:6:19: unknown predicate 'r'");
}

TEST(PddlReader, UnknownType) {
    const std::string d = "(define (domain d) (:types thing)\n"
                          "  (:predicates (p ?x))\n"
                          "  (:action act :parameters (?x - widget) :effect (p ?x)))";
    EXPECT_EQ(error_of(d), "<domain>:3:34: unknown type 'widget'");
}

TEST(PddlReader, WrongArity) {
    EXPECT_EQ(error_of(domain_with("   :precondition (p ?x ?x) :effect (q ?x)")),
              "<domain>:6:18: wrong arity for predicate 'p': expected 1 arguments, found 2");
}

TEST(PddlReader, UndeclaredObject) {
    const std::string p = "(define (problem p) (:domain d) (:objects a)\n"
                          "  (:init (p a) (p c)) (:goal (q a)))";
    EXPECT_EQ(error_of(domain_with("   :precondition (p ?x) :effect (q ?x)"), p),
              "<problem>:2:19: undeclared object 'c'");
}

TEST(PddlReader, UnknownVariable) {
    EXPECT_EQ(error_of(domain_with("   :precondition (p ?y) :effect (q ?x)")),
              "<domain>:6:21: unknown variable '?y'");
}

TEST(PddlReader, RefusesConditionalEffects) {
    EXPECT_EQ(error_of(domain_with("   :effect (when (p ?x) (q ?x))")),
              "<domain>:6:12: conditional effects (when) not supported (STRIPS subset only)");
}

TEST(PddlReader, RefusesUniversalEffects) {
    EXPECT_EQ(error_of(domain_with("   :effect (forall (?y) (q ?y))")),
              "<domain>:6:12: universal quantifiers (forall) not supported (STRIPS subset only)");
}

TEST(PddlReader, RefusesExistentialPreconditions) {
    EXPECT_EQ(error_of(domain_with("   :precondition (exists (?y) (p ?y)) :effect (q ?x)")),
              "<domain>:6:18: existential quantifiers (exists) not supported (STRIPS subset "
              "only)");
}

TEST(PddlReader, RefusesDisjunctions) {
    EXPECT_EQ(error_of(domain_with("   :precondition (and (p ?x) (or (p ?x) (q ?x)))\n"
                                   "   :effect (q ?x)")),
              "<domain>:6:30: disjunctive conditions (or) not supported (STRIPS subset only)");
}

TEST(PddlReader, RefusesImplications) {
    EXPECT_EQ(error_of(domain_with("   :precondition (imply (p ?x) (q ?x)) :effect (q ?x)")),
              "<domain>:6:18: implications (imply) not supported (STRIPS subset only)");
}

TEST(PddlReader, RefusesNumericEffects) {
    EXPECT_EQ(error_of(domain_with("   :effect (and (q ?x) (increase (fuel) 1))")),
              "<domain>:6:24: numeric fluents (increase) not supported (STRIPS subset only)");
}

TEST(PddlReader, RefusesNumericConditions) {
    EXPECT_EQ(error_of(domain_with("   :precondition (> (fuel) 1) :effect (q ?x)")),
              "<domain>:6:18: numeric conditions (>) not supported (STRIPS subset only)");
}

TEST(PddlReader, RefusesNonDeterministicEffects) {
    // FOND domains (IPC 2008 FOND track, tireworld) look classical until their effects.
    EXPECT_EQ(error_of(domain_with("   :effect (and (p ?x) (oneof (q ?x) (not (p ?x))))")),
              "<domain>:6:24: non-deterministic effects (oneof) not supported (STRIPS subset "
              "only)");
}

TEST(PddlReader, RefusesProbabilisticEffects) {
    EXPECT_EQ(error_of(domain_with("   :effect (probabilistic 0.8 (q ?x))")),
              "<domain>:6:12: probabilistic effects (probabilistic) not supported (STRIPS subset "
              "only)");
}

TEST(PddlReader, OneofIsAnOrdinaryPredicateWhenDeclared) {
    const std::string d = "(define (domain d) (:predicates (oneof ?x) (q ?x))\n"
                          "  (:action a :parameters (?x) :precondition (oneof ?x) :effect (q ?x)))";
    const std::string p = "(define (problem p) (:domain d) (:objects a)\n"
                          "  (:init (oneof a)) (:goal (q a)))";
    EXPECT_EQ(read_texts(d, p).num_operators(), 1);
}

TEST(PddlReader, RefusesDerivedPredicates) {
    const std::string d = "(define (domain d) (:predicates (p ?x) (q ?x))\n"
                          "  (:derived (q ?x) (p ?x)))";
    EXPECT_EQ(error_of(d),
              "<domain>:2:3: derived predicates (:derived) not supported (STRIPS subset only)");
}

TEST(PddlReader, RefusesDurativeActions) {
    const std::string d = "(define (domain d) (:predicates (p ?x))\n"
                          "  (:durative-action a :parameters (?x) :duration (= ?duration 1)))";
    EXPECT_EQ(error_of(d), "<domain>:2:3: durative actions (:durative-action) not supported "
                           "(STRIPS subset only)");
}

TEST(PddlReader, FileNameInMessages) {
    try {
        read_task(PddlSource::from_text("(define (domain d) (:predicates (p))", "dom.pddl"),
                  PddlSource::from_text(tiny_problem, "prob.pddl"));
        FAIL() << "no error";
    } catch (const actmap::PddlError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("dom.pddl:1:1: ", 0), 0u) << e.what();
    }
}

TEST(PddlReader, MissingFile) {
    EXPECT_THROW(PddlSource::from_file("/nonexistent/domain.pddl"), actmap::PddlError);
}

TEST(PddlReader, ActionCostsAreReadAndIgnoredWithWarning) {
    const std::string d = "(define (domain d) (:requirements :action-costs)\n"
                          "  (:predicates (p ?x) (q ?x)) (:functions (total-cost) - number)\n"
                          "  (:action act :parameters (?x) :precondition (p ?x)\n"
                          "   :effect (and (q ?x) (increase (total-cost) 5))))";
    const std::string p = "(define (problem p) (:domain d) (:objects a)\n"
                          "  (:init (p a) (= (total-cost) 0)) (:goal (q a))\n"
                          "  (:metric minimize (total-cost)))";
    StripsTask task = read_texts(d, p);
    EXPECT_EQ(task.num_operators(), 1);
    ASSERT_FALSE(task.warnings().empty());
    bool mentions_cost = false;
    for (const std::string& w : task.warnings())
        mentions_cost |= w.find("total-cost") != std::string::npos;
    EXPECT_TRUE(mentions_cost);
}

TEST(PddlReader, CaseInsensitiveAndComments) {
    const std::string d = "; a comment\n(DEFINE (DOMAIN D) (:PREDICATES (P ?X) (Q ?X)) ; more\n"
                          "  (:ACTION Act :PARAMETERS (?X) :PRECONDITION (P ?x) :EFFECT (Q ?X)))";
    StripsTask task = read_texts(d, "(define (problem p) (:domain d) (:objects A) "
                                    "(:init (p a)) (:goal (Q a)))");
    ASSERT_EQ(task.num_operators(), 1);
    EXPECT_EQ(task.operator_name(0), "(act a)");
    EXPECT_EQ(task.fact_name(task.goal()[0]), "(q a)");
}
