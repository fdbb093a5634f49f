"""actmap-plan, the native planner's command line, run the way Fast Downward is run in
benchmarks/peers.py: one process per task, wall time end to end (process start, parsing,
grounding, search, writing the plan), so the two are compared like with like."""

from __future__ import annotations

import importlib.util
import re
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

__all__ = ["PlannerRun", "actmap_plan_binary", "run_actmap_plan"]

_ROOT = Path(__file__).resolve().parents[1]


@dataclass
class PlannerRun:
    """One planner process (actmap-plan here; bench_planner.py also fills it from Fast
    Downward's runs): solved?, wall seconds, plan length and expansions (None if unknown)."""

    solved: bool
    wall: float
    length: int | None
    expansions: int | None


def actmap_plan_binary() -> Path:
    """The installed actmap-plan (inside the package), else the CMake build's."""
    spec = importlib.util.find_spec("actmap")
    if spec and spec.origin:
        binary = Path(spec.origin).parent / "bin" / "actmap-plan"
        if binary.exists():
            return binary
    return _ROOT / "build" / "cpp" / "cpp" / "actmap-plan"


def run_actmap_plan(domain: Path, problem: Path, time_limit: float) -> PlannerRun:
    """``actmap-plan DOMAIN PROBLEM --plan-file F --time-limit S`` in its own process."""
    with tempfile.TemporaryDirectory() as tmp:
        plan = Path(tmp) / "plan"
        cmd = [str(actmap_plan_binary()), str(domain), str(problem), "--plan-file", str(plan),
               "--time-limit", str(time_limit)]
        start = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
        wall = time.perf_counter() - start
        length = (sum(1 for line in plan.read_text().splitlines() if line.startswith("("))
                  if plan.exists() else None)
    m = re.search(r"^expansions: (\d+)", proc.stderr, re.M)
    return PlannerRun(proc.returncode == 0, wall, length, int(m.group(1)) if m else None)
