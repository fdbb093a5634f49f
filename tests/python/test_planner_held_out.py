"""The planner on tasks nobody here wrote: a dead-end task it once failed, and the one-line
errors for domains outside the STRIPS fragment (FOND, probabilistic), as held-out suites have."""

from __future__ import annotations

import pytest
from actmap import PddlError
from actmap.planning import Task, solve
from actmap.validation import validate
from conftest import FIXTURES

SNAKE = FIXTURES / "ipc-extra" / "snake"


def test_snake_dead_ends_solved_within_few_expansions() -> None:
    """IPC 2018 snake: the moves need a cell that is *not* blocked. The delete relaxation took
    that negative precondition as always true, so FF and the landmarks could not see what frees
    a cell, nor that a boxed-in snake is a dead end: 3.2 million expansions without a plan
    before. Compiled into complementary facts (as Fast Downward's negated atoms) the task is
    solved in about 1,400; the limit leaves room for small changes of tie-breaking, not for the
    old behaviour."""
    domain, problem = SNAKE / "domain.pddl", SNAKE / "test-p02.pddl"
    result = solve(Task.from_pddl(domain, problem), max_expansions=20_000)
    assert result.status == "solved", result.stats
    plan = [str(a) for a in result.plan]
    verdict = validate(domain, problem, plan)
    assert verdict.valid, verdict.reason


def test_negative_goal_is_reached() -> None:
    """A goal that a fact be false, and a move that needs its cell not blocked: cell c2 must be
    cleared from c1, and the start cell swept, before the plan is valid."""
    domain = """(define (domain d) (:requirements :strips :negative-preconditions)
      (:predicates (blocked ?c) (at ?c) (next ?a ?b))
      (:action move :parameters (?a ?b)
        :precondition (and (at ?a) (next ?a ?b) (not (blocked ?b)))
        :effect (and (at ?b) (not (at ?a))))
      (:action clear :parameters (?a ?b) :precondition (and (at ?a) (next ?a ?b))
        :effect (not (blocked ?b)))
      (:action sweep :parameters (?c) :precondition (at ?c) :effect (not (blocked ?c))))"""
    problem = """(define (problem p) (:domain d) (:objects c0 c1 c2)
      (:init (at c0) (blocked c0) (blocked c2) (next c0 c1) (next c1 c2))
      (:goal (and (at c2) (not (blocked c0)))))"""
    task = Task.from_pddl(domain, problem)
    result = solve(task, max_expansions=1000)
    assert result.status == "solved", result.stats
    plan = [str(a) for a in result.plan]
    assert validate(domain, problem, plan).valid
    assert "(sweep c0)" in plan and "(clear c1 c2)" in plan


DOMAIN = """(define (domain d) (:requirements :strips)
  (:predicates (p) (q))
  (:action a :parameters () :precondition (p) :effect {effect}))"""
PROBLEM = "(define (problem x) (:domain d) (:init (p)) (:goal (q)))"


@pytest.mark.parametrize(
    ("effect", "feature"),
    [
        ("(oneof (q) (not (p)))", "non-deterministic effects (oneof)"),
        ("(probabilistic 0.8 (q))", "probabilistic effects (probabilistic)"),
        ("(and (q) (probabilistic 0.5 (not (p))))", "probabilistic effects (probabilistic)"),
    ],
)
def test_outside_the_fragment_is_one_line_naming_the_feature(effect: str, feature: str) -> None:
    with pytest.raises(PddlError) as info:
        Task.from_pddl(DOMAIN.format(effect=effect), PROBLEM)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith("<domain>:3:")
    assert f"{feature} not supported" in message
