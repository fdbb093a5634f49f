"""Capabilities (issue 24): robots' ``capabilities``, zones' ``require``, ``default_require``.

Runs are judged by the independent checker ``zone_check.check_capabilities`` (the scenario and
zone files, its own pixels and plan.txt: every needed (goal, capability) actuated for that
capability by a robot having it) and by the validator; the typed PDDL is checked against the
units by the native planner's relaxed exploration of its text (EC <=> task feasibility per
unit); bad keys are typed errors naming the robot, zone or key.
"""

from __future__ import annotations

import json
import random
from pathlib import Path
from typing import Any

import actmap
import numpy as np
import pytest
import yaml
from actmap.capability_pddl import capability_problem_text
from actmap.geometry import build_geometry
from actmap.mapm import CAPABILITY_DOMAIN_PATH
from actmap.run_config import silent
from actmap.scenario import load_scenario
from actmap.validation import validate
from schedule_check import Frame
from zone_check import check_capabilities, check_zone_run

REPO = Path(__file__).resolve().parents[2]
DEPOT_ZONES = REPO / "data" / "scenarios" / "depot-zones.yaml"
DEPOT = REPO / "data" / "maps" / "depot.yaml"


def _box(x0: float, y0: float, x1: float, y1: float) -> list[list[float]]:
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]]


def _feature(name: str, kind: str, ring: list[list[float]], **props: Any) -> dict[str, Any]:
    return {
        "type": "Feature",
        "properties": {"name": name, "kind": kind, **props},
        "geometry": {"type": "Polygon", "coordinates": [ring]},
    }


def _fleet(caps: list[list[str] | None]) -> list[dict[str, Any]]:
    base = [
        {"name": "mop", "radius": 0.25, "start": [1.025, 1.325]},
        {"name": "uv", "radius": 0.3, "actuation_radius": 1.5, "start": [15.025, 7.825]},
        {"name": "scrubber", "radius": 0.4, "start": [28.025, 7.825]},
    ]
    out = []
    for robot, c in zip(base, caps):
        out.append(robot | ({"capabilities": c} if c is not None else {}))
    return out


def _scenario(
    tmp: Path, features: list[dict[str, Any]], caps: list[list[str] | None], **extra: Any
) -> Path:
    (tmp / "zones.geojson").write_text(
        json.dumps({"type": "FeatureCollection", "features": features})
    )
    spec = {
        "name": "capable",
        "map": str(DEPOT),
        "waypoint_spacing": 20,
        "robots": _fleet(caps),
        "zones": "zones.geojson",
    } | extra
    (tmp / "s.yaml").write_text(yaml.safe_dump(spec))
    return tmp / "s.yaml"


def _check(folder: Path, path: Path, result: actmap.MapmResult) -> int:
    occ = result.occupancy
    scenario = load_scenario(path)
    check_zone_run(folder, path, occ, scenario.waypoint_spacing)
    return check_capabilities(folder, path, Frame(occ), np.asarray(occ.occupied).shape)


@pytest.mark.parametrize("strategy", ["makespan", "lb", "bc"])
def test_shipped_kitchen_needs_mop_and_uv(strategy: str, tmp_path: Path) -> None:
    result = actmap.plan_scenario(DEPOT_ZONES, strategy=strategy, out_dir=tmp_path / "run")
    assert result.valid, result.report["reason"]
    checked = _check(tmp_path / "run", DEPOT_ZONES, result)
    kitchen = result.report["zones"]["kitchen"]
    assert kitchen["require"] == ["mop", "uv"]
    served = [g for g in kitchen["goals"] if g not in kitchen["unfeasible"]]
    assert served and checked > len(served)
    for g in served:
        assert kitchen["covered_by"][g] == {"mop": ["mop"], "uv": ["uv"]}
    # A kitchen goal the mop cannot reach is unfeasible for mop, and named so.
    for unit in kitchen["unfeasible_units"]:
        assert unit["capability"] in ("mop", "uv") and unit["goal"] in kitchen["goals"]
    text = (tmp_path / "run" / "domain.pddl").read_text()
    assert "(capable ?r ?c)" in text
    problem = (tmp_path / "run" / "problem.pddl").read_text()
    assert "cap-mop cap-scrub cap-uv - capability" in problem.replace("cap-any ", "")
    # The files as written: the validator reads them and accepts the plan, and each robot's
    # own plan on its agents/<robot>.pddl (its units).
    run = tmp_path / "run"
    assert validate(run / "domain.pddl", run / "problem.pddl", run / "plan.txt").valid
    lines = (run / "plan.txt").read_text().splitlines()
    for agent in sorted((run / "agents").glob("*.pddl")):
        mine = [line for line in lines if line.split()[1] == agent.stem]
        (tmp_path / "mine.txt").write_text("\n".join(mine) + "\n")
        assert validate(run / "domain.pddl", agent, tmp_path / "mine.txt").valid, agent.stem


def test_centralized_typed_plan(tmp_path: Path) -> None:
    features = [_feature("corner", "cover", _box(0.5, 0.5, 5.0, 4.0), require=["mop", "uv"])]
    path = _scenario(tmp_path, features, [["mop"], ["uv"], None])
    result = actmap.plan_scenario(path, centralized=True, out_dir=tmp_path / "run")
    assert result.valid, result.report["reason"]
    assert _check(tmp_path / "run", path, result) > 0


def test_one_robot_with_both_serves_both(tmp_path: Path) -> None:
    features = [_feature("corner", "cover", _box(0.5, 0.5, 6.0, 4.0), require=["mop", "uv"])]
    path = _scenario(tmp_path, features, [["mop", "uv"], ["any"], ["scrub"]])
    result = actmap.plan_scenario(path, out_dir=tmp_path / "run")
    assert result.valid, result.report["reason"]
    assert _check(tmp_path / "run", path, result) > 0
    for by in result.report["zones"]["corner"]["covered_by"].values():
        assert by == {"mop": ["mop"], "uv": ["mop"]}
    # Two actuations of one goal at one stand: a mop pass and a UV pass.
    plan = (tmp_path / "run" / "plan.txt").read_text().splitlines()
    acts = [line.split()[3] for line in plan if line.startswith("(actuate mop")]
    assert len(acts) == 2 * len(set(acts))


def test_capability_nobody_has_is_unfeasible(tmp_path: Path) -> None:
    features = [
        _feature("lab", "cover", _box(0.5, 0.5, 6.0, 4.0), require=["laser"]),
        _feature("hall", "cover", _box(8.0, 0.5, 14.0, 4.0)),
    ]
    path = _scenario(tmp_path, features, [["mop"], ["uv"], None])
    result = actmap.plan_scenario(path, out_dir=tmp_path / "run")
    assert result.valid, result.report["reason"]
    _check(tmp_path / "run", path, result)
    lab = result.report["zones"]["lab"]
    assert lab["goals"] and sorted(lab["unfeasible"]) == sorted(lab["goals"])
    assert {u["capability"] for u in lab["unfeasible_units"]} == {"laser"}
    assert all("no robot has capability 'laser'" in u["missing"] for u in lab["unfeasible_units"])
    assert result.report["zones"]["hall"]["covered_by"]


def test_default_require(tmp_path: Path) -> None:
    features = [_feature("hall", "cover", _box(8.0, 0.5, 16.0, 5.0))]
    path = _scenario(tmp_path, features, [["mop"], ["uv"], ["mop", "uv"]], default_require=["uv"])
    result = actmap.plan_scenario(path, out_dir=tmp_path / "run")
    assert result.valid, result.report["reason"]
    assert _check(tmp_path / "run", path, result) > 0
    hall = result.report["zones"]["hall"]
    assert hall["require"] == ["uv"]
    assert all(set(by) == {"uv"} for by in hall["covered_by"].values())
    assert "mop" not in {r for by in hall["covered_by"].values() for r in by["uv"]}


def test_capabilities_without_requirements_keep_the_paper_task(tmp_path: Path) -> None:
    features = [_feature("hall", "cover", _box(8.0, 0.5, 16.0, 5.0))]
    path = _scenario(tmp_path, features, [["mop"], ["uv"], None])
    result = actmap.plan_scenario(path, out_dir=tmp_path / "run")
    assert result.valid
    assert "unfeasible_units" not in result.report
    assert (tmp_path / "run" / "domain.pddl").read_text() == actmap.mapm.DOMAIN_PATH.read_text()
    _check(tmp_path / "run", path, result)


@pytest.mark.parametrize("seed", range(4))
def test_random_requirements(seed: int, tmp_path: Path) -> None:
    rng = random.Random(seed)
    names = ["mop", "uv", "scrub", "laser"]
    features = []
    for k in range(rng.randint(1, 4)):
        cx, cy, r = rng.uniform(3, 27), rng.uniform(3, 12), rng.uniform(1.5, 4.0)
        props = {}
        if rng.random() < 0.8:
            props["require"] = rng.sample(names + ["any"], rng.randint(1, 3))
        features.append(
            _feature(
                f"z{k}",
                rng.choice(["cover", "cover", "skip"]),
                _box(cx - r, cy - r, cx + r, cy + r),
                **props,
            )
        )
    caps = [rng.sample(names[:3], rng.randint(1, 2)) for _ in range(3)]
    extra = {"default_require": [rng.choice(names[:3] + ["any"])]} if rng.random() < 0.5 else {}
    path = _scenario(tmp_path, features, caps, **extra)
    strategy = ["makespan", "lb", "bc"][seed % 3]
    result = actmap.plan_scenario(path, strategy=strategy, out_dir=tmp_path / "run")
    goals = result.report["waypoints"]
    assert result.valid or not goals, result.report["reason"]
    _check(tmp_path / "run", path, result)


def _units_of(path: Path) -> tuple[Any, Any]:
    geo = build_geometry(load_scenario(path), silent)
    assert geo.units is not None
    return geo.grid, geo.units


def test_ec_iff_unit_reachable_in_the_typed_task(tmp_path: Path) -> None:
    # Per unit: feasible by the grid and the capabilities <=> its goal fact is reachable in the
    # typed problem text (the native planner's relaxed exploration of the parsed text), for the
    # full problem and for each robot's own; a capability nobody has makes some units
    # unfeasible, so the check is not vacuous.
    features = [
        _feature("kitchen", "cover", _box(0.5, 0.5, 7.0, 5.0), require=["mop", "uv"]),
        _feature("lab", "cover", _box(9.0, 0.5, 14.0, 5.0), require=["laser", "any"]),
        _feature("hall", "cover", _box(15.0, 0.5, 30.0, 9.0)),
    ]
    path = _scenario(tmp_path, features, [["mop"], ["uv", "mop"], None])
    grid, units = _units_of(path)
    domain = CAPABILITY_DOMAIN_PATH.read_text()
    every = np.arange(len(units))
    facts = [
        f"(actuated {grid.waypoint_name(int(np.asarray(grid.goals)[units.goal[u]]))} "
        f"cap-{units.capability[u]})"
        for u in every.tolist()
    ]
    text = capability_problem_text(grid, "full", units, list(range(len(grid.robots))), every)
    full = actmap.planning.relaxed_plan_costs(actmap.planning.Task.from_pddl(domain, text), facts)
    assert [c >= 0 for c in full] == units.feasible.any(axis=0).tolist()
    for r in range(len(grid.robots)):
        text = capability_problem_text(grid, f"r{r}", units, [r], every)
        mine = actmap.planning.relaxed_plan_costs(
            actmap.planning.Task.from_pddl(domain, text), facts
        )
        assert [c >= 0 for c in mine] == units.feasible[r].tolist()
    assert units.unfeasible.any() and units.feasible.any()
    assert (np.asarray(units.capability)[units.unfeasible] == "laser").any()


BAD = {
    "robot-string": ({"robot": "mop"}, r"robot 'mop'.*robots\[0\]\.capabilities.*list"),
    "robot-empty": ({"robot": []}, r"robot 'mop'.*robots\[0\]\.capabilities.*non-empty"),
    "robot-number": ({"robot": ["mop", 7]}, r"robot 'mop'.*capabilities.*7.*not a capability"),
    "robot-twice": ({"robot": ["mop", "Mop"]}, r"robot 'mop'.*'mop' is listed twice"),
    "robot-mapping": ({"robot": {"mop": True}}, r"robot 'mop'.*capabilities"),
    "default-string": ({"default": "uv"}, r"key 'default_require'.*list"),
    "default-bad-name": ({"default": ["u v"]}, r"key 'default_require'.*'u v'.*not a capability"),
    "default-null-item": ({"default": [None]}, r"key 'default_require'.*None"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_capability_keys(case: str, tmp_path: Path) -> None:
    change, message = BAD[case]
    caps: list[Any] = [change.get("robot", ["mop"]), ["uv"], None]
    extra = {"default_require": change["default"]} if "default" in change else {}
    features = [_feature("hall", "cover", _box(8.0, 0.5, 16.0, 5.0))]
    path = _scenario(tmp_path, features, caps, **extra)
    with pytest.raises(actmap.ScenarioError, match=message):
        actmap.plan_scenario(path)


def test_robot_named_like_a_capability_object(tmp_path: Path) -> None:
    features = [_feature("hall", "cover", _box(8.0, 0.5, 16.0, 5.0), require=["uv"])]
    path = _scenario(tmp_path, features, [["mop"], ["uv"], None])
    spec = yaml.safe_load(path.read_text())
    spec["robots"][0]["name"] = "cap-mop"
    path.write_text(yaml.safe_dump(spec))
    with pytest.raises(actmap.ScenarioError, match="robot 'cap-mop'.*clashes"):
        actmap.plan_scenario(path)


def test_replan_at_zero_of_a_capability_run_keeps_the_rules(tmp_path: Path) -> None:
    # Nothing done at 0 s: the replanned folder is the whole task again, and its scenario file
    # (zones, keepout mask and capabilities by absolute path) passes the same independent check.
    result = actmap.plan_scenario(DEPOT_ZONES, out_dir=tmp_path / "run")
    assert result.valid
    # actmap.replan, the function (importing the module actmap.replan would shadow it).
    again = actmap.replan(tmp_path / "run", tmp_path / "again", at=0.0)
    assert again.valid
    assert _check(tmp_path / "again", tmp_path / "again" / "scenario.yaml", again) > 0


def test_a_repaired_walk_keeps_its_capabilities() -> None:
    # The wait repair rebuilds a robot's plan with its stops in another order (paper's domain
    # arrays); relabel_like gives each actuation back its capability, so the merged plan of
    # reversed walks is still valid in the typed task, unit for unit.
    from actmap.assigned_plan import check_plan
    from actmap.capability_plans import relabel_like
    from actmap.coverage_plan import CoveragePlan
    from actmap.wait_repair import _Paths, _rebuild, _walk

    result = actmap.plan_scenario(DEPOT_ZONES, strategy="makespan")
    assert result.valid
    geo = result.geometry
    rebuilt = []
    for k, robot in enumerate(geo.grid.robots):
        plan = result.planned.agent_plans[robot.name]
        assert plan.capabilities == geo.units.capabilities
        walk = _walk(plan, int(robot.start))
        paths = _Paths(geo.grid.cell_rows * geo.grid.cell_cols, robot.edges)
        steps = _rebuild(walk, list(reversed(range(len(walk.stops)))), paths)
        kinds, a, b = (np.asarray(v, dtype=np.int32) for v in zip(*steps))
        again = relabel_like(CoveragePlan.of_robot(geo.grid, k, kinds, a, b), plan)

        def served(p: CoveragePlan) -> list[tuple[int, int]]:
            return sorted((b, c) for b, c in zip(p.b.tolist(), p.caps.tolist()) if c >= 0)

        assert served(again) == served(plan) and served(plan)
        rebuilt.append(again)
    merged = CoveragePlan.concat(geo.grid, rebuilt)
    domain = CAPABILITY_DOMAIN_PATH.read_text()
    from actmap.capability_pddl import capability_model

    model = capability_model(geo.grid, geo.units, name="depot-zones")
    assert check_plan(domain, model, merged).valid
    # And a plan serving a unit with the wrong robot's capability is not.
    caps = merged.caps.copy()
    uv = geo.units.capabilities.index("uv")
    mop = geo.units.capabilities.index("mop")
    first = int(np.flatnonzero(caps == uv)[0])
    caps[first] = mop
    wrong = CoveragePlan(
        geo.grid, merged.robots, merged.kinds, merged.a, merged.b, caps, merged.capabilities
    )
    assert not check_plan(domain, model, wrong).valid


def test_coverage_plan_capability_arrays_are_checked() -> None:
    from actmap.coverage_plan import CoveragePlan

    grid, units = _units_of(DEPOT_ZONES)
    cell = int(np.asarray(grid.goals)[0])
    caps = units.capabilities
    ok = CoveragePlan(grid, [0, 0], [0, 1], [cell, cell], [cell, cell], [-1, 0], caps)
    assert ok.lines()[1].endswith(f" cap-{caps[0]})")
    for bad in ([0, 0], [-1, -1], [-1, len(caps)], [-1]):
        with pytest.raises(actmap.InputError, match="caps"):
            CoveragePlan(grid, [0, 0], [0, 1], [cell, cell], [cell, cell], bad, caps)
    with pytest.raises(actmap.InputError, match="caps"):
        CoveragePlan(grid, [0], [1], [cell], [cell], [0])
    wp = grid.waypoint_name(cell)
    with pytest.raises(actmap.InputError, match="not a coverage action"):
        CoveragePlan.from_actions(grid, [f"(actuate mop {wp} {wp} cap-mop)"])  # paper's domain
    with pytest.raises(actmap.InputError, match="'cap-laser' is not a capability"):
        CoveragePlan.from_actions(grid, [f"(actuate mop {wp} {wp} cap-laser)"], caps)
    read = CoveragePlan.from_actions(grid, [f"(actuate mop {wp} {wp} cap-mop)"], caps)
    assert read.lines() == [f"(actuate mop {wp} {wp} cap-mop)"]
