"""Contract of actmap.planning: pinned names, statuses, exceptions, relaxed costs, the CLI."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import actmap
import numpy as np
import pytest
from actmap.planning import (
    Action,
    SearchResult,
    Task,
    relaxed_costs,
    relaxed_plan_costs,
    solve,
    solve_many,
)
from conftest import IPC

ROOT = Path(__file__).resolve().parents[2]
COVERAGE = ROOT / "data" / "domains" / "coverage.pddl"
ACTMAP_PLAN = Path(sys.executable).parent / "actmap-plan"


def coverage_problem(extra_goal: str = "") -> str:
    """Three waypoints w0 - w1 - w2 for one robot on w0 (w3 is isolated)."""
    return f"""(define (problem cov3) (:domain coverage)
  (:objects r1 - robot w0 w1 w2 w3 - waypoint)
  (:init (at r1 w0)
    (connected r1 w0 w1) (connected r1 w1 w0) (connected r1 w1 w2) (connected r1 w2 w1)
    (reachable r1 w0 w0) (reachable r1 w0 w1) (reachable r1 w1 w1) (reachable r1 w2 w2))
  (:goal (and (actuated w0) (actuated w1) (actuated w2) {extra_goal})))"""


@pytest.fixture()
def cov3() -> Task:
    return Task.from_pddl(COVERAGE, coverage_problem())


def test_package_exports_planning() -> None:
    assert "planning" in actmap.__all__
    for name in ("Task", "solve", "solve_many", "relaxed_plan_costs", "relaxed_costs"):
        assert name in actmap.planning.__all__


def test_from_pddl_path_text_and_str_path_agree(tmp_path: Path) -> None:
    problem = tmp_path / "p.pddl"
    problem.write_text(coverage_problem())
    by_path = Task.from_pddl(COVERAGE, problem)
    by_str = Task.from_pddl(str(COVERAGE), str(problem))
    by_text = Task.from_pddl(COVERAGE.read_text(), coverage_problem())
    for t in (by_path, by_str, by_text):
        assert (t.num_facts, t.num_operators) == (6, 8)
        assert t.fact_names == by_path.fact_names
    assert sorted(by_text.goal_names) == ["(actuated w0)", "(actuated w1)", "(actuated w2)"]
    assert by_text.fact_index("actuated w1") == by_text.fact_index("(actuated w1)")
    assert by_text.operator_name(0).startswith("(")


def test_solve_returns_valid_plan(cov3: Task) -> None:
    result = solve(cov3, time_limit=10)
    assert isinstance(result, SearchResult)
    assert result.status == "solved"
    assert [str(a) for a in result.plan][0] == "(actuate r1 w0 w0)"
    assert len(result.plan) == result.stats.plan_length == 5
    assert all(isinstance(a, Action) for a in result.plan)
    assert result.stats.expansions > 0 and result.stats.evaluations > 0
    assert result.stats.grounding_time >= 0 and result.stats.parse_time >= 0
    assert result.stats.peak_memory_kb > 0


def test_action_str_and_parse() -> None:
    action = Action("navigate", ("r1", "wp_0_0", "wp_0_1"))
    assert str(action) == "(navigate r1 wp_0_0 wp_0_1)"
    assert Action.parse(str(action)) == action


def test_unsolvable_and_limit_statuses(cov3: Task) -> None:
    unsolvable = Task.from_pddl(COVERAGE, coverage_problem("(actuated w3)"))
    assert solve(unsolvable).status == "unsolvable"
    limited = solve(cov3, max_expansions=1)
    assert limited.status == "limit_reached"
    assert limited.stats.limit == "expansions"
    assert limited.plan == []


def test_bad_limits_are_value_errors(cov3: Task) -> None:
    with pytest.raises(ValueError):
        solve(cov3, time_limit=-1)


@pytest.mark.parametrize(
    ("domain_snippet", "message"),
    [
        ("(:action a :parameters (?x) :effect (when (p ?x) (p ?x)))", "conditional effects"),
        ("(:action a :parameters (?x) :precondition (or (p ?x)) :effect (p ?x))", "(or)"),
        ("(:action a :parameters (?x) :precondition (zz ?x) :effect (p ?x))", "unknown predicate"),
        ("(:action a :parameters (?x) :precondition (p ?x ?x) :effect (p ?x))", "wrong arity"),
        ("(:derived (p ?x) (p ?x))", "derived predicates"),
    ],
)
def test_pddl_errors(domain_snippet: str, message: str) -> None:
    domain = f"(define (domain d) (:predicates (p ?x))\n {domain_snippet})"
    problem = "(define (problem q) (:domain d) (:objects o) (:init) (:goal (p o)))"
    with pytest.raises(actmap.PddlError, match=r"<domain>:2:\d+: .*" + re.escape(message)):
        Task.from_pddl(domain, problem)
    with pytest.raises(ValueError):
        Task.from_pddl(domain, problem)


def test_missing_file_is_pddl_error(tmp_path: Path) -> None:
    with pytest.raises(actmap.PddlError):
        Task.from_pddl(tmp_path / "missing.pddl", coverage_problem())


def test_from_strips_builds_and_checks() -> None:
    # a -> b -> goal, and a shortcut that needs c (never true)
    task = Task.from_strips(
        ["a", "b", "c", "g"],
        init=[0],
        goal=[3],
        operators=[("(ab)", [0], [1], [0]), ("(bg)", [1], [3], []), ("(cg)", [2], [3], [])],
    )
    assert task.num_facts == 4 and task.num_operators == 3
    result = solve(task)
    assert [str(a) for a in result.plan] == ["(ab)", "(bg)"]
    with pytest.raises(ValueError, match="out of range"):
        Task.from_strips(["a"], [0], [5], [])


def test_from_strips_negative_preconditions_and_goals() -> None:
    # go needs the light off; the light is on at first.
    task = Task.from_strips(
        ["light", "done", "s"],
        init=[0, 2],
        goal=[1],
        operators=[("(go)", [2], [1], [], [0]), ("(off)", [0], [], [0])],
    )
    assert [str(a) for a in solve(task).plan] == ["(off)", "(go)"]
    # the light must end off although the goal fact is already true
    task = Task.from_strips(
        ["light", "done"],
        init=[0, 1],
        goal=[1],
        operators=[("(off)", [0], [], [0])],
        negative_goal=[0],
    )
    assert [str(a) for a in solve(task).plan] == ["(off)"]
    with pytest.raises(ValueError, match="expected"):
        Task.from_strips(["a"], [0], [0], [("(x)", [0])])


def test_relaxed_costs_hand_checked() -> None:
    # s -> {a, b} by one operator; {a, b} -> g; e has no achiever.
    task = Task.from_strips(
        ["s", "a", "b", "g", "e"],
        init=[0],
        goal=[3],
        operators=[("op0", [0], [1, 2], []), ("op1", [1, 2], [3], [])],
    )
    hmax = relaxed_costs(task, "hmax", ["g", "a", "e"])
    hadd = relaxed_costs(task, "hadd", ["g", "a", "e"])
    ff = relaxed_plan_costs(task, ["g", "a", "e"])
    assert hmax.dtype.kind == "i" and ff.dtype.kind == "i"
    assert hmax.tolist() == [2, 1, -1]
    assert hadd.tolist() == [3, 1, -1]
    assert ff.tolist() == [2, 1, -1]
    assert np.array_equal(relaxed_plan_costs(task), [2])  # default: the goal facts
    with pytest.raises(ValueError):
        relaxed_costs(task, "hff")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="unknown fact"):
        relaxed_plan_costs(task, ["nope"])


def test_relaxed_cost_ordering_on_coverage() -> None:
    task = Task.from_pddl(COVERAGE, coverage_problem("(actuated w3)"))
    hmax = relaxed_costs(task, "hmax")
    hadd = relaxed_costs(task, "hadd")
    ff = relaxed_plan_costs(task)
    names = task.goal_names
    assert hmax[names.index("(actuated w3)")] == -1
    reachable = hmax >= 0
    assert np.all(hmax[reachable] <= ff[reachable])
    assert np.all(ff[reachable] <= hadd[reachable])
    assert ff[names.index("(actuated w2)")] == 3  # navigate, navigate, actuate


def test_solve_many_matches_solve() -> None:
    tasks = [Task.from_pddl(COVERAGE, coverage_problem()) for _ in range(3)]
    tasks.append(Task.from_pddl(COVERAGE, coverage_problem("(actuated w3)")))
    results = solve_many(tasks, time_limit=10)
    assert [r.status for r in results] == ["solved"] * 3 + ["unsolvable"]
    assert [str(a) for a in results[0].plan] == [str(a) for a in solve(tasks[0]).plan]


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(ACTMAP_PLAN), *args], capture_output=True, text=True, timeout=120, check=False
    )


def test_cli_solved_writes_ipc_plan(tmp_path: Path) -> None:
    problem = tmp_path / "p.pddl"
    problem.write_text(coverage_problem())
    plan = tmp_path / "plan.txt"
    proc = run_cli(str(COVERAGE), str(problem), "--plan-file", str(plan), "--time-limit", "30")
    assert proc.returncode == 0, proc.stderr
    lines = plan.read_text().splitlines()
    assert lines[0] == "(actuate r1 w0 w0)"
    assert lines[-1] == "; cost = 5 (unit cost)"
    assert "status: solved" in proc.stderr
    to_stdout = run_cli(str(COVERAGE), str(problem))
    assert to_stdout.returncode == 0
    assert to_stdout.stdout.splitlines() == lines


def test_cli_exit_codes(tmp_path: Path) -> None:
    unsolvable = tmp_path / "u.pddl"
    unsolvable.write_text(coverage_problem("(actuated w3)"))
    assert run_cli(str(COVERAGE), str(unsolvable)).returncode == 10
    gripper = IPC / "gripper"
    limited = run_cli(
        str(gripper / "domain.pddl"), str(gripper / "prob05.pddl"), "--max-expansions", "1"
    )
    assert limited.returncode == 11
    bad = tmp_path / "bad.pddl"
    bad.write_text("(define (domain d) (:predicates (p ?x))")
    proc = run_cli(str(bad), str(unsolvable))
    assert proc.returncode == 2
    assert f"{bad}:1:1: unbalanced parentheses" in proc.stderr
    big = tmp_path / "big.pddl"  # grounding blows up: the time limit covers grounding too
    big.write_text(
        "(define (domain big) (:predicates (p ?a ?b ?c ?d ?e ?f))"
        " (:action make :parameters (?a ?b ?c ?d ?e ?f) :effect (p ?a ?b ?c ?d ?e ?f)))"
    )
    big_problem = tmp_path / "big1.pddl"
    objects = " ".join(f"o{i}" for i in range(40))
    big_problem.write_text(
        f"(define (problem b) (:domain big) (:objects {objects}) (:init)"
        " (:goal (p o1 o1 o1 o1 o1 o2)))"
    )
    stopped = run_cli(str(big), str(big_problem), "--time-limit", "0.2")
    assert stopped.returncode == 11, stopped.stderr
    assert "time limit" in stopped.stderr
    assert run_cli("--bogus").returncode == 2
    assert run_cli("--help").returncode == 0
