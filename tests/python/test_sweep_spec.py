"""Sweep files, their runs and starts, and the Pareto marking, without planning: hostile files
are typed errors naming the key, budgets draw distinct reproducible runs, run ids are stable,
starts are navigable and apart (checked here on the map's own pixels), and the non-dominated
marking agrees with a brute-force reading of the definition."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import actmap
import numpy as np
import pytest
import yaml
from actmap.sweep_pareto import non_dominated
from actmap.sweep_run import build_scenario
from actmap.sweep_runs import plan_runs
from actmap.sweep_spec import load_sweep, parse_sweep
from hypothesis import given, settings
from hypothesis import strategies as st

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / "data"

BASE: dict[str, Any] = {
    "name": "t",
    "sites": [
        {"scenario": str(DATA / "scenarios" / "corridor-low.yaml")},
        {
            "name": "tb3",
            "map": str(DATA / "maps" / "turtlebot3_world.yaml"),
            "waypoint_spacing": 6,
            "docks": {"small": [-0.475, 1.675], "big": [2.025, 0.175]},
        },
    ],
    "robots": [
        {"name": "small", "radius": 0.2, "actuation_radius": 0.3, "cost": 10, "count": [1, 3]},
        {"name": "big", "radius": 0.35, "actuation_radius": 0.5, "cost": 25, "counts": [0, 2]},
    ],
    "strategies": ["lb", "bc"],
    "seeds": [0, 1],
}


def _with(path: str, value: Any) -> dict[str, Any]:
    """BASE with the key at ``path`` (dots, list indices as numbers) set to ``value``, or
    removed for ``_DROP``."""
    data = copy.deepcopy(BASE)
    *parents, last = path.split(".")
    node: Any = data
    for part in parents:
        node = node[int(part)] if isinstance(node, list) else node[part]
    key: Any = int(last) if isinstance(node, list) else last
    if value is _DROP:
        del node[key]
    else:
        node[key] = value
    return data


_DROP = object()

# (what is changed, the value, what the message must name)
HOSTILE = [
    ("sites", _DROP, "'sites' is missing"),
    ("sites", [], "'sites' must be a non-empty list"),
    ("sites", "corridor", "'sites' must be a non-empty list"),
    ("sites.0", {"scenario": "nowhere.yaml"}, "sites[0]"),
    ("sites.0", {"map": "x.png", "scenario": "y.yaml"}, "exactly one of 'scenario' and 'map'"),
    ("sites.1.waypoint_spacing", 0, "sites[1].waypoint_spacing"),
    ("sites.1.waypoint_spacing", 2.5, "sites[1].waypoint_spacing"),
    ("sites.1.connectivity", 6, "sites[1].connectivity"),
    ("sites.1.docks", {"nobody": [0, 0]}, "sites[1].docks.nobody"),
    ("sites.1.docks", {"small": [0, float("nan")]}, "sites[1].docks.small"),
    ("sites.1.mapp", "x", "did you mean map"),
    ("robots", _DROP, "'robots' is missing"),
    ("robots.0.cost", _DROP, "robots[0].cost' is missing"),
    ("robots.0.cost", -1, "robots[0].cost"),
    ("robots.0.cost", "cheap", "robots[0].cost"),
    ("robots.0.count", [3, 1], "robots[0].count"),
    ("robots.0.count", [0, 10**6], "robots[0].count[1]"),
    ("robots.0.count", True, "robots[0].count"),
    ("robots.1.counts", [1, 1], "robots[1].counts"),
    ("robots.0.radius", -0.5, "robots[0].radius"),
    ("robots.0.speed", 1e-300, "robots[0].speed"),
    ("robots.0.name", "wp_1_2", "robots[0].name"),
    ("robots.0.name", "../x", "robots[0].name"),
    ("robots.1.name", "small", "share a name"),
    ("robots.0.start", [0, 0], "robots[0].start"),
    ("robots.0.radiuss", 1, "did you mean radius"),
    ("strategies", ["lb", "greedy"], "strategies[1]"),
    ("strategies", ["lb", "lb"], "strategies"),
    ("objectives", ["joules"], "objectives[0]"),
    ("seeds", [-1], "seeds[0]"),
    ("seeds", [1.5], "seeds[0]"),
    ("shift_s", 0, "shift_s"),
    ("shift_s", float("inf"), "shift_s"),
    ("time_limit_s", "fast", "time_limit_s"),
    ("starts", {"mode": "random"}, "starts.mode"),
    ("starts", {"mode": "dock", "seed": -3}, "starts.seed"),
    ("sample", {"max_runs": 0}, "sample.max_runs"),
    ("sample", {"method": "sobol"}, "sample.method"),
    ("name", "a/b", "'name'"),
    ("colour", "red", "unknown key 'colour'"),
]


@pytest.mark.parametrize(("path", "value", "named"), HOSTILE, ids=[h[0] for h in HOSTILE])
def test_hostile_sweeps_are_typed_errors_naming_the_key(path: str, value: Any, named: str) -> None:
    with pytest.raises(actmap.SweepError, match=None) as caught:
        parse_sweep(_with(path, value), where="s.yaml")
    assert named in str(caught.value)
    assert str(caught.value).startswith("s.yaml")


def test_dock_mode_needs_every_types_dock() -> None:
    data = _with("starts", {"mode": "dock"})
    with pytest.raises(actmap.SweepError, match="site 'corridor-low' has no key 'docks"):
        parse_sweep(data)


def test_hostile_files(tmp_path: Path) -> None:
    with pytest.raises(actmap.SweepError, match="does not exist"):
        load_sweep(tmp_path / "none.yaml")
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text("a: &a [1, 2]\nb: *a\n")
    with pytest.raises(actmap.SweepError):
        load_sweep(bomb)
    big = tmp_path / "big.yaml"
    big.write_text("x" * (2 << 20))
    with pytest.raises(actmap.SweepError, match="larger than"):
        load_sweep(big)
    with pytest.raises(actmap.SweepError, match="mapping"):
        parse_sweep([1, 2])


def test_the_shipped_example_reads_and_counts_its_runs() -> None:
    spec = load_sweep(DATA / "sweeps" / "example.yaml")
    teams = 3 * 3 * 2 - 1  # every number of each type, less the empty team
    assert len(plan_runs(spec)) == len(spec.sites) * teams


def test_runs_are_every_combination_with_stable_distinct_ids() -> None:
    spec = parse_sweep(BASE)
    runs = plan_runs(spec)
    teams = 3 * 2  # small 1..3, big 0 or 2
    assert len(runs) == 2 * teams * 2 * 2
    combos = {(r.site.name, r.team, r.strategy, r.seed) for r in runs}
    assert len(combos) == len(runs)
    assert len({r.run_id for r in runs}) == len(runs)
    again = plan_runs(parse_sweep(copy.deepcopy(BASE)))
    assert [r.run_id for r in again] == [r.run_id for r in runs]
    # A price is not part of a run's identity; a radius is.
    cheaper = plan_runs(parse_sweep(_with("robots.1.cost", 1)))
    assert [r.run_id for r in cheaper] == [r.run_id for r in runs]
    wider = plan_runs(parse_sweep(_with("robots.1.radius", 0.4)))
    changed = {r.run_id for r in wider} ^ {r.run_id for r in runs}
    with_big = [r for r in runs if r.team[1] > 0]
    assert len(changed) == 2 * len(with_big)


@pytest.mark.parametrize("method", ["random", "lhs"])
def test_budgets_draw_distinct_reproducible_runs(method: str) -> None:
    spec = parse_sweep(BASE)
    every = {r.run_id for r in plan_runs(spec)}
    first = plan_runs(spec, max_runs=10, method=method)
    assert len(first) == 10 == len({r.run_id for r in first})
    assert {r.run_id for r in first} <= every
    assert [r.run_id for r in plan_runs(spec, max_runs=10, method=method)] == [
        r.run_id for r in first
    ]
    assert len(plan_runs(spec, max_runs=10**6, method=method)) == len(every)
    if method == "random":  # a larger budget holds the smaller one
        assert {r.run_id for r in first} <= {r.run_id for r in plan_runs(spec, max_runs=20)}
    else:  # a Latin hypercube covers every level of each dimension
        sample = plan_runs(spec, max_runs=12, method=method)
        assert {r.site.name for r in sample} == {"corridor-low", "tb3"}
        assert {r.team[0] for r in sample} == {1, 2, 3}
        assert {r.strategy for r in sample} == {"lb", "bc"}


def _disk_clear(occupied: np.ndarray, row: int, col: int, r: int) -> bool:
    """The start rule, read pixel by pixel."""
    for dr in range(-r, r + 1):
        for dc in range(-r, r + 1):
            if dr * dr + dc * dc <= r * r:
                rr, cc = row + dr, col + dc
                if not (0 <= rr < occupied.shape[0] and 0 <= cc < occupied.shape[1]):
                    return False
                if occupied[rr, cc]:
                    return False
    return True


@pytest.mark.parametrize("mode", ["spread", "dock"])
def test_starts_are_navigable_and_apart(mode: str) -> None:
    data = _with("starts", {"mode": mode, "seed": 3})
    data["sites"] = [data["sites"][1]]
    spec = parse_sweep(data)
    run = next(r for r in plan_runs(spec) if r.team == (3, 2))
    scenario = build_scenario(run)
    occupancy = scenario.load_map()
    occupied = np.asarray(occupancy.occupied, dtype=bool)
    res = occupancy.resolution
    assert len(scenario.robots) == 5
    for robot in scenario.robots:
        row, col = occupancy.world_to_pixel(*robot.start)
        assert _disk_clear(occupied, row, col, round(robot.radius / res))
    for i, a in enumerate(scenario.robots):
        for b in scenario.robots[i + 1 :]:
            assert np.hypot(a.start[0] - b.start[0], a.start[1] - b.start[1]) >= a.radius + b.radius
    # The scenario's own checks agree (they raise on a start that is not navigable or overlaps).
    scenario.robot_pixels(occupancy)
    if mode == "dock":  # the first of each type stands on its dock
        docks = dict(spec.sites[0].docks)
        assert np.allclose(scenario.robots[0].start, docks["small"], atol=res)
        assert np.allclose(scenario.robots[3].start, docks["big"], atol=res)
    else:  # another seed moves them
        moved = build_scenario(next(r for r in plan_runs(spec) if r.team == (3, 2) and r.seed == 1))
        assert [r.start for r in moved.robots] != [r.start for r in scenario.robots]


def _dominated_brute(cost: list[float], span: list[float]) -> list[bool]:
    out = []
    for i in range(len(cost)):
        out.append(
            any(
                cost[j] <= cost[i]
                and span[j] <= span[i]
                and (cost[j] < cost[i] or span[j] < span[i])
                for j in range(len(cost))
            )
        )
    return out


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.tuples(st.integers(0, 6), st.integers(0, 6)),
        min_size=0,
        max_size=30,
    )
)
def test_non_dominated_matches_the_definition(points: list[tuple[int, int]]) -> None:
    cost = [float(c) for c, _ in points]
    span = [float(m) for _, m in points]
    marks = non_dominated(cost, span)
    assert [not m for m in marks] == _dominated_brute(cost, span)


def test_the_example_file_is_valid_yaml_for_outside_tools() -> None:
    text = (DATA / "sweeps" / "example.yaml").read_text()
    assert yaml.safe_load(text)["name"] == "example"


def test_a_worker_reads_each_map_once() -> None:
    from actmap import sweep_run

    data = copy.deepcopy(BASE)
    data["sites"] = [data["sites"][1]]
    runs = plan_runs(parse_sweep(data))[:3]
    sweep_run.clear_caches()
    for run in runs:
        sweep_run.build_scenario(run).load_map()
    assert sweep_run.map_reads() == 1
