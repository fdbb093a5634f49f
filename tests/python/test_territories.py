"""report.json's territories and interleave (issue 23), checked against a slow, obvious
reading of schedule.json and the waypoints, not the module's own code."""

from __future__ import annotations

import itertools
import json
import random
from pathlib import Path

import actmap
import pytest
from actmap.territories import territories
from patch_count import patches

ROOT = Path(__file__).resolve().parents[2]


def _expected(owner: dict[tuple[int, int], str], robots: list[str]) -> tuple[dict, float | None]:
    per = {}
    for robot in robots:
        mine = {c for c, o in owner.items() if o == robot}
        per[robot] = {"goals": len(mine), "fragments": patches(mine)}
    pairs = different = 0
    for a, b in itertools.combinations(owner, 2):
        if max(abs(a[0] - b[0]), abs(a[1] - b[1])) == 1:
            pairs += 1
            different += owner[a] != owner[b]
    return per, (different / pairs if pairs else None)


def test_territories_match_a_brute_force_count() -> None:
    rng = random.Random(7)
    for _ in range(300):
        rows, cols = rng.randint(1, 8), rng.randint(1, 8)
        cells = rng.sample(range(rows * cols), rng.randint(0, rows * cols))
        names = [f"g{c}" for c in cells]
        robots = ["a", "b", "c"]
        owners = {n: rng.choice(robots) for n in names if rng.random() < 0.9}
        got = territories((rows, cols), cells, names, robots, owners)
        owner = {divmod(c, cols): owners[f"g{c}"] for c in cells if f"g{c}" in owners}
        per, interleave = _expected(owner, robots)
        assert got.to_json() == per
        assert got.interleave == interleave


@pytest.mark.parametrize("name", ["depot-fleet", "mutex-low"])
def test_a_run_reports_the_territories_of_its_schedule(name: str, tmp_path: Path) -> None:
    actmap.plan_scenario(ROOT / "data" / "scenarios" / f"{name}.yaml", out_dir=tmp_path / "run")
    report = json.loads((tmp_path / "run" / "report.json").read_text())
    schedule = json.loads((tmp_path / "run" / "schedule.json").read_text())
    assert report["schedule_ok"]
    robots = [r["name"] for r in report["config"]["robots"]]
    # The first actuation of each goal in time (ties: the robot listed first).
    first: dict[str, tuple[float, int]] = {}
    for rank, robot in enumerate(robots):
        for seg in schedule["robots"][robot]:
            if seg["kind"] == "actuate":
                for goal in seg["goals"]:
                    key = (seg["t0"], rank)
                    first[goal] = min(first.get(goal, key), key)
    spacing = report["config"]["waypoint_spacing"]
    owner = {
        (px[0] // spacing, px[1] // spacing): robots[first[g][1]]
        for g, px in report["waypoints"].items()
        if g in first
    }
    assert len(owner) == len(first)  # one waypoint per cell
    per, interleave = _expected(owner, robots)
    assert report["territories"] == per
    assert report["interleave"] == pytest.approx(interleave)
    assert 0.0 <= report["interleave"] <= 1.0
