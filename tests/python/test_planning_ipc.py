"""End to end on the IPC suite: the first problems of each domain must be solved, and every
plan must pass the independent validator (actmap.validation: its own PDDL reader, no C++) and
VAL, a validator nobody here wrote."""

from __future__ import annotations

from pathlib import Path

import pytest
from actmap.planning import Task, solve
from actmap.validation import format_plan, validate
from conftest import IPC, IPC_DOMAINS, IPC_PER_DOMAIN, ipc_problems
from val_runner import val_accepts, val_unusable_reason

# The first five problems of each domain: exactly the set copied into tests/fixtures/ipc.
CASES = [p for domain in IPC_DOMAINS for p in ipc_problems(domain)]


def test_every_copied_domain_is_exercised() -> None:
    """The fixture folders are exactly the domains run here (none copied and then forgotten)."""
    assert sorted(d.name for d in IPC.iterdir() if d.is_dir()) == sorted(IPC_DOMAINS)
    assert len(CASES) == len(IPC_DOMAINS) * IPC_PER_DOMAIN


@pytest.mark.slow
@pytest.mark.parametrize("problem", CASES, ids=[f"{p.parent.name}/{p.stem}" for p in CASES])
def test_ipc_plan_validates(problem: Path, tmp_path: Path) -> None:
    domain = problem.parent / "domain.pddl"
    task = Task.from_pddl(domain, problem)
    result = solve(task, time_limit=60)
    assert result.status == "solved", result.stats
    plan = [str(a) for a in result.plan]
    verdict = validate(domain, problem, plan)
    assert verdict.valid, verdict.reason
    if val_unusable_reason() is None:
        assert val_accepts(domain, problem, format_plan(plan), workdir=tmp_path)
