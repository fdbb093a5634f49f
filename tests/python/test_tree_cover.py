"""The routing with its tree-cover candidate (issue 23) on a small maze and a small floor of
the MCPP kind (benchmarks/routing/mcpp_instances.py): every goal covered once, and each robot's
goals few connected patches, judged from report.json's assignment by this file's own count
(8-neighbour patches of waypoint cells), not by actmap.territories."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import actmap
import pytest
from patch_count import patches

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks" / "routing"))
from mcpp_instances import floor, maze, write_instance  # noqa: E402


@pytest.mark.parametrize(
    ("name", "free", "robots", "max_patches"),
    [("maze", maze(10, 2), 4, 3), ("floor", floor(24, 0.1, 1), 4, 5)],
)
def test_routes_cover_every_goal_once_in_fewpatches(
    tmp_path: Path, name: str, free: object, robots: int, max_patches: int
) -> None:
    scenario = write_instance(tmp_path, name, free, robots)  # type: ignore[arg-type]
    report = actmap.plan_scenario(scenario, strategy="makespan", out_dir=tmp_path / "out").report
    assert report["valid"] and report["schedule_ok"]
    cells: dict[str, set[tuple[int, int]]] = {}
    given: list[str] = []
    for robot, goals in report["assignment"].items():
        given += goals
        cells[robot] = set()
        for goal in goals:
            m = re.fullmatch(r"wp_(\d+)_(\d+)", goal)
            assert m, goal
            cells[robot].add((int(m[1]), int(m[2])))
    assert len(given) == len(set(given)) == report["goals"] == int(free.sum())  # type: ignore[attr-defined]
    assert all(cells.values())
    assert max(patches(c) for c in cells.values()) <= max_patches
