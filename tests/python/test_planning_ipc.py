"""End to end on the IPC suite: the first problems of each domain must be solved, and every
plan must pass an independent simulator (tests/python/pddl_plan_checker.py, no C++ parser)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from actmap.planning import Task, solve
from pddl_plan_checker import PlanChecker

IPC = Path(__file__).resolve().parents[2].parent / "shared" / "benchmarks" / "ipc"
PER_DOMAIN = 5


def _natural(p: Path) -> list[object]:
    return [int(x) if x.isdigit() else x for x in re.split(r"(\d+)", p.name)]


def _domain_for(problem: Path) -> Path:
    for candidate in (
        problem.parent / f"domain_{problem.name}",
        problem.parent / f"{problem.stem}-domain.pddl",
        problem.parent / "domain.pddl",
    ):
        if candidate.exists():
            return candidate
    raise FileNotFoundError(f"no domain for {problem}")


def _cases() -> list[Path]:
    cases: list[Path] = []
    for domain_dir in sorted(IPC.iterdir()) if IPC.is_dir() else []:
        problems = [p for p in domain_dir.glob("*.pddl") if "domain" not in p.name]
        cases.extend(sorted(problems, key=_natural)[:PER_DOMAIN])
    return cases


CASES = _cases()


def test_suite_present() -> None:
    assert len(CASES) >= 40, f"IPC suite missing under {IPC}"


@pytest.mark.slow
@pytest.mark.parametrize("problem", CASES, ids=[f"{p.parent.name}/{p.stem}" for p in CASES])
def test_ipc_plan_validates(problem: Path) -> None:
    domain = _domain_for(problem)
    task = Task.from_pddl(domain, problem)
    result = solve(task, time_limit=60)
    assert result.status == "solved", result.stats
    error = PlanChecker.from_files(domain, problem).check([str(a) for a in result.plan])
    assert error is None, error


def test_checker_rejects_a_broken_plan() -> None:
    gripper = IPC / "gripper"
    checker = PlanChecker.from_files(gripper / "domain.pddl", gripper / "prob01.pddl")
    task = Task.from_pddl(gripper / "domain.pddl", gripper / "prob01.pddl")
    plan = [str(a) for a in solve(task).plan]
    assert checker.check(plan) is None
    assert checker.check(plan[:-1]) == "the goal does not hold at the end of the plan"
    assert checker.check(plan[1:]) is not None  # drops an early step: a precondition fails
    assert (checker.check(["(teleport ball1)"]) or "").startswith("step 0: unknown action")
    rovers = PlanChecker.from_files(IPC / "rovers" / "domain.pddl", IPC / "rovers" / "p01.pddl")
    typed = rovers.check(["(navigate waypoint0 waypoint1 waypoint2)"])
    assert typed is not None and "not of type" in typed
