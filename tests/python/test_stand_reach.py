"""The routing's single-stand reach (actmap.stand_reach) and the stops kept as the routing gave
them (improve_plan's keep_candidate), judged here from the map, the robots and the run's files,
not by the module: a cell's kept goals share one pixel that reaches them, every goal a robot
reached it still reaches, and the min-makespan plan's stops are driven as one stand each."""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

import actmap.makespan
import numpy as np
import pytest
from actmap.coverage import robot_facts, robot_task
from actmap.geometry import build_geometry
from actmap.mapm import plan_scenario
from actmap.planning import solve
from actmap.run_config import silent
from actmap.scenario import load_scenario
from actmap.stand_reach import single_stand_reach
from actmap.tour import improve_plan

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"


@pytest.fixture(scope="module")
def depot():  # type: ignore[no-untyped-def]
    # A mop (own cell), a scrubber (0.5 m body, goals 0.7 m apart: a cell reaches goals no
    # single pixel of it reaches together) and a UV lamp (2 m reach, line of sight).
    return build_geometry(load_scenario(SCENARIOS / "depot-fleet.yaml"), silent)


def _common_pixel(geo, r: int, cell: int, goals: list[int]) -> bool:  # type: ignore[no-untyped-def]
    """Whether one navigable pixel of ``cell`` lies within the robot's radius of every goal's
    centre (plain loops over the cell's pixels)."""
    grid, robot = geo.grid, geo.robots[r]
    r0, r1, c0, c1 = grid.cell_bounds(cell)
    radius2 = robot.effective_actuation_radius**2
    centres = [grid.centre_pixel(g) for g in goals]
    nav = geo.masks[r].navigable
    return any(
        nav[y, x] and all((y - gy) ** 2 + (x - gx) ** 2 <= radius2 for gy, gx in centres)
        for y in range(r0, r1)
        for x in range(c0, c1)
    )


def test_kept_pairs_are_the_grids_and_reach_the_same_goals(depot) -> None:  # type: ignore[no-untyped-def]
    grid = depot.grid
    for r, robot in enumerate(depot.robots):
        kept = single_stand_reach(
            grid, r, robot, depot.masks[r].navigable, depot.occupancy.occupied
        )
        every = {tuple(p) for p in np.asarray(grid.robots[r].reach).reshape(-1, 2).tolist()}
        mine = {tuple(p) for p in kept.tolist()}
        assert mine <= every, robot.name
        assert {g for _, g in mine} == {g for _, g in every}, robot.name
    # The scrubber loses pairs (the rule does something), the mop (its own cell) none.
    names = [r.name for r in depot.robots]
    scrub, mop = names.index("scrubber"), names.index("mop")
    args = (depot.masks[scrub].navigable, depot.occupancy.occupied)
    assert len(single_stand_reach(grid, scrub, depot.robots[scrub], *args)) < len(
        np.asarray(grid.robots[scrub].reach).reshape(-1, 2)
    )
    args = (depot.masks[mop].navigable, depot.occupancy.occupied)
    assert len(single_stand_reach(grid, mop, depot.robots[mop], *args)) == len(
        np.asarray(grid.robots[mop].reach).reshape(-1, 2)
    )


def test_a_cells_kept_goals_share_one_pixel(depot) -> None:  # type: ignore[no-untyped-def]
    grid = depot.grid
    r = [x.name for x in depot.robots].index("scrubber")
    kept = single_stand_reach(
        grid, r, depot.robots[r], depot.masks[r].navigable, depot.occupancy.occupied
    )
    every = np.asarray(grid.robots[r].reach).reshape(-1, 2)
    # A goal whose every pair was kept may be one no single stand serves (kept whole so that it
    # stays feasible): left out of the check.
    all_of = Counter(every[:, 1].tolist())
    kept_of = Counter(kept[:, 1].tolist())
    whole = {g for g, k in kept_of.items() if k == all_of[g]}
    by_cell: dict[int, list[int]] = {}
    for c, g in kept.tolist():
        if g not in whole:
            by_cell.setdefault(c, []).append(g)
    assert len(by_cell) > 50
    for cell, goals in by_cell.items():
        assert _common_pixel(depot, r, cell, goals), (cell, goals)


def _stops(plan_txt: Path) -> Counter[str]:
    """Per robot its stops in plan.txt: maximal runs of actuations from one cell."""
    out: Counter[str] = Counter()
    last: dict[str, tuple[str, str]] = {}
    for line in plan_txt.read_text().splitlines():
        m = re.match(r"\((\S+) (\S+) (\S+) (\S+)\)", line.strip())
        if not m:
            continue
        verb, robot, at = m.group(1), m.group(2), m.group(3)
        if verb == "actuate" and last.get(robot) != ("actuate", at):
            out[robot] += 1
        last[robot] = (verb, at)
    return out


def _stands(schedule_json: Path) -> Counter[str]:
    schedule = json.loads(schedule_json.read_text())
    return Counter(
        {r: sum(s["kind"] == "actuate" for s in segs) for r, segs in schedule["robots"].items()}
    )


def test_min_makespan_stops_are_driven_as_one_stand_each(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    scenario = SCENARIOS / "depot-fleet.yaml"
    result = plan_scenario(scenario, "makespan", out_dir=tmp_path / "on")
    assert result.valid and result.report["schedule_ok"]
    stops, stands = _stops(tmp_path / "on" / "plan.txt"), _stands(tmp_path / "on" / "schedule.json")
    for robot, n in stops.items():
        assert stands[robot] <= n * 1.01 + 1, (robot, n, stands[robot])
    # Without the rule the scrubber's stops are driven as many more stands (what it fixes).
    monkeypatch.setattr(actmap.makespan, "SINGLE_STAND", False)
    plan_scenario(scenario, "makespan", out_dir=tmp_path / "off")
    stops, stands = (
        _stops(tmp_path / "off" / "plan.txt"),
        _stands(tmp_path / "off" / "schedule.json"),
    )
    assert stands["scrubber"] > 1.2 * stops["scrubber"]


def test_keep_candidate_returns_the_stops_as_given() -> None:
    geo = build_geometry(load_scenario(SCENARIOS / "mutex-low.yaml"), silent)
    grid = geo.grid
    r = 0
    goals = np.asarray(grid.goals)[np.asarray(grid.robots[r].feasible, dtype=bool)][:10]
    task = robot_task(grid, robot_facts(grid, r), goals.astype(np.int32))
    plan = task.plan_of(solve(task))
    # The search's own stops, visited backwards: a poor order the pass would change.
    # (One stop per cell: the pass merges a candidate's stops on one cell.)
    by_cell: dict[int, list[int]] = {}
    for kind, a, b in zip(plan.kinds.tolist(), plan.a.tolist(), plan.b.tolist()):
        if kind != 0 and b not in {g for gs in by_cell.values() for g in gs}:
            by_cell.setdefault(a, []).append(b)
    backwards = list(reversed(list(by_cell.items())))
    assert len(backwards) >= 3
    kept = improve_plan(grid, grid.robots[r], plan, stops=backwards, keep_candidate=True).plan
    acted = [b for k, b in zip(kept.kinds.tolist(), kept.b.tolist()) if k != 0]
    # In their order, but for the start's stop, actuated first (standing there costs nothing).
    start = int(grid.robots[r].start)
    expected = [(c, gs) for c, gs in backwards if c == start] + [
        (c, gs) for c, gs in backwards if c != start
    ]
    assert acted == [g for _, gs in expected for g in gs]
    free = improve_plan(grid, grid.robots[r], plan, stops=backwards).plan
    assert len(free) <= len(kept)
