"""End to end on the IPC suite: the first problems of each domain must be solved, and every
plan must pass the independent validator (actmap.validation: its own PDDL reader, no C++) and
VAL, a validator nobody here wrote."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from actmap.planning import Task, solve
from actmap.validation import format_plan, validate
from val_runner import val_accepts, val_unusable_reason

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
def test_ipc_plan_validates(problem: Path, tmp_path: Path) -> None:
    domain = _domain_for(problem)
    task = Task.from_pddl(domain, problem)
    result = solve(task, time_limit=60)
    assert result.status == "solved", result.stats
    plan = [str(a) for a in result.plan]
    verdict = validate(domain, problem, plan)
    assert verdict.valid, verdict.reason
    if val_unusable_reason() is None:
        assert val_accepts(domain, problem, format_plan(plan), workdir=tmp_path)
