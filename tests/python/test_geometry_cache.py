"""The run's actuation masks kept in its folder (geometry.npz, actmap.geometry_cache) and the
native grid built from them (``known`` of waypoint_grid_of_robots, C++ known_masks.cpp).

The judge of the native entry point is the grid computed from scratch by the same call without
``known``: every robot's cells, edges, reach, estimated and task costs, feasibility and masks
must be equal, for robots moved to other pixels of their navigable set (a replan's poses), with
line of sight (depot-los), 4-connectivity and a keepout (depot-zones) and a goal area. The file
is checked for what replan relies on: deterministic bytes, a key that changes with the map and
the robot's geometry but not its start, and hostile content (truncated, random, forged headers,
a member too large, a stale key) that gives no masks and never an error; replan over such a
file computes the maps and plans the same remaining task, and loses no folder.
"""

from __future__ import annotations

import dataclasses
import io
import json
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
from actmap import load_scenario, plan_scenario, replan
from actmap.geometry import build_geometry
from actmap.geometry_cache import (
    GEOMETRY_FILE,
    StoredGeometry,
    geometry_digest,
    read_geometry,
    robot_key,
)
from actmap.map_areas import map_areas
from actmap.waypoints import waypoint_grid_of_robots

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = REPO / "data" / "scenarios"


def _facts(built) -> list[tuple]:
    return [
        (
            r.name,
            int(r.start),
            *(
                np.asarray(getattr(r, k)).tolist()
                for k in ("cells", "edges", "reach", "estimated_cost", "task_cost", "feasible")
            ),
        )
        for r in built.grid.robots
    ]


def _same(a, b) -> None:
    assert _facts(a) == _facts(b)
    assert np.array_equal(np.asarray(a.grid.goals), np.asarray(b.grid.goals))
    assert np.array_equal(np.asarray(a.grid.unfeasible), np.asarray(b.grid.unfeasible))
    for x, y in zip(a.masks, b.masks):
        assert np.array_equal(x.navigable, y.navigable)
        assert np.array_equal(x.actuation, y.actuation)


@pytest.mark.parametrize(
    "name", ["depot-los", "depot-fleet", "depot-zones", "extremities-high", "turtlebot3-world"]
)
def test_known_masks_give_the_grid_computed_afresh(name):
    scenario = load_scenario(SCENARIOS / f"{name}.yaml")
    occupancy = scenario.load_map()
    robots = scenario.robot_pixels(occupancy)
    areas = map_areas(scenario, occupancy)
    keepout = areas.keepout if areas else None
    args = (occupancy.occupied, robots, scenario.waypoint_spacing)
    base = waypoint_grid_of_robots(*args, connectivity=scenario.connectivity, keepout=keepout)
    rng = np.random.default_rng(7)
    for trial in range(3):
        moved = []
        for robot, masks in zip(robots, base.masks):
            pixels = np.argwhere(masks.navigable)
            row, col = pixels[rng.integers(len(pixels))] if trial else robot.start
            moved.append(dataclasses.replace(robot, start=(int(row), int(col))))
        area = np.ones(occupancy.occupied.shape, dtype=bool)
        area[: occupancy.occupied.shape[0] // (trial + 2)] = False  # a replan's done goals
        kwargs = {"connectivity": scenario.connectivity, "keepout": keepout, "goal_area": area}
        fresh = waypoint_grid_of_robots(
            occupancy.occupied, moved, scenario.waypoint_spacing, **kwargs
        )
        known = waypoint_grid_of_robots(
            occupancy.occupied, moved, scenario.waypoint_spacing, known=base.masks, **kwargs
        )
        _same(fresh, known)


def test_masks_that_do_not_hold_the_start_are_computed():
    scenario = load_scenario(SCENARIOS / "depot-fleet.yaml")
    occupancy = scenario.load_map()
    robots = scenario.robot_pixels(occupancy)
    args = (occupancy.occupied, robots, scenario.waypoint_spacing)
    base = waypoint_grid_of_robots(*args, connectivity=scenario.connectivity)
    empty = dataclasses.replace(
        base.masks[0],
        navigable=np.zeros_like(base.masks[0].navigable),
        actuation=np.zeros_like(base.masks[0].actuation),
    )
    known = [empty, None] + list(base.masks[2:])
    _same(base, waypoint_grid_of_robots(*args, connectivity=scenario.connectivity, known=known))
    with pytest.raises(Exception, match="known"):
        waypoint_grid_of_robots(*args, connectivity=scenario.connectivity, known=base.masks[:1])
    small = dataclasses.replace(base.masks[0], navigable=np.zeros((3, 3), dtype=bool))
    with pytest.raises(Exception, match="shape"):
        waypoint_grid_of_robots(
            *args, connectivity=scenario.connectivity, known=[small, None, None][: len(robots)]
        )


def test_the_key_follows_the_map_and_the_geometry_not_the_start():
    scenario = load_scenario(SCENARIOS / "depot-los.yaml")
    occupancy = scenario.load_map()
    robot = scenario.robot_pixels(occupancy)[0]
    digest = geometry_digest(occupancy.occupied, None, 8)
    key = robot_key(digest, robot)
    assert robot_key(digest, dataclasses.replace(robot, start=(1, 1))) == key
    assert robot_key(digest, dataclasses.replace(robot, speed=robot.speed * 2)) == key
    for changed in (
        {"radius": robot.radius + 1},
        {"actuation_radius": (robot.actuation_radius or robot.radius) + 1},
        {"line_of_sight": not robot.line_of_sight},
    ):
        assert robot_key(digest, dataclasses.replace(robot, **changed)) != key
    other = np.array(occupancy.occupied, dtype=bool)
    other[0, 0] = not other[0, 0]
    assert geometry_digest(other, None, 8) != digest
    assert geometry_digest(occupancy.occupied, None, 4) != digest
    assert geometry_digest(occupancy.occupied, np.zeros_like(other), 8) != digest


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("geometry") / "depot-los"
    assert plan_scenario(SCENARIOS / "depot-los.yaml", out_dir=folder).valid
    return folder


def test_the_folder_holds_the_masks_with_deterministic_bytes(run, tmp_path):
    again = tmp_path / "again"
    result = plan_scenario(SCENARIOS / "depot-los.yaml", out_dir=again)
    assert (again / GEOMETRY_FILE).read_bytes() == (run / GEOMETRY_FILE).read_bytes()
    assert GEOMETRY_FILE in json.loads((run / ".actmap-output.json").read_text())["files"]
    stored = read_geometry(run)
    digest = geometry_digest(result.occupancy.occupied, None, result.geometry.connectivity)
    for robot, masks in zip(result.robots, result.masks):
        got = stored.masks(robot, digest)
        assert got is not None
        assert np.array_equal(got.navigable, masks.navigable)
        assert np.array_equal(got.actuation, masks.actuation)
    assert stored.problem == ""
    with np.load(run / GEOMETRY_FILE) as npz:  # a plain npz numpy reads
        assert any(name.startswith("navigable_") for name in npz.files)


def _rewritten(source: Path, change) -> bytes:
    """The geometry file of ``source`` with its members passed through ``change``."""
    out = io.BytesIO()
    with zipfile.ZipFile(source / GEOMETRY_FILE) as old, zipfile.ZipFile(out, "w") as new:
        for info in old.infolist():
            data = change(info.filename, old.read(info))
            if data is not None:
                new.writestr(info.filename, data)
    return out.getvalue()


def _forged_header(name: str, data: bytes) -> bytes:
    if not name.startswith("navigable_"):
        return data
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(
        buf, {"descr": "|u1", "fortran_order": False, "shape": (10**12,)}
    )
    return buf.getvalue() + b"\0" * 64


def _stale_index(name: str, data: bytes) -> bytes:
    if name != "index.json":
        return data
    index = json.loads(data)
    for entry in index["robots"].values():
        entry["key"] = "0" * 64
    return json.dumps(index).encode()


HOSTILE = {
    "truncated": lambda run: (run / GEOMETRY_FILE).read_bytes()[:300],
    "random": lambda run: np.random.default_rng(3).bytes(5000),
    "empty": lambda run: b"",
    "forged header": lambda run: _rewritten(run, _forged_header),
    "missing member": lambda run: _rewritten(
        run, lambda n, d: None if n.startswith("actuation_") else d
    ),
    "stale key": lambda run: _rewritten(run, _stale_index),
    "not an index": lambda run: _rewritten(run, lambda n, d: b"[1, 2]" if n == "index.json" else d),
    "too large": lambda run: _rewritten(
        run, lambda n, d: d + b"\0" * 100_000 if n.startswith("navigable_") else d
    ),
}


@pytest.mark.parametrize("kind", sorted(HOSTILE))
def test_a_damaged_file_gives_no_masks_and_replan_computes_them(run, tmp_path, kind):
    copy = tmp_path / "run"
    shutil.copytree(run, copy)
    (copy / GEOMETRY_FILE).write_bytes(HOSTILE[kind](run))
    before = {p.name: p.read_bytes() for p in copy.iterdir() if p.is_file()}
    scenario = load_scenario(SCENARIOS / "depot-los.yaml")
    occupancy = scenario.load_map()
    stored = read_geometry(copy)
    digest = geometry_digest(occupancy.occupied, None, scenario.connectivity)
    assert all(stored.masks(r, digest) is None for r in scenario.robot_pixels(occupancy))
    assert stored.problem
    result = replan(copy, tmp_path / "new", at=100.0)
    assert result.valid and result.report["schedule_ok"]
    assert result.report["continues"]["reused_geometry"] == []
    assert result.report["continues"]["geometry_problem"]
    good = replan(run, tmp_path / "good", at=100.0)
    assert sorted(good.report["continues"]["reused_geometry"]) == sorted(
        r.name for r in scenario.robots
    )
    assert "geometry_problem" not in good.report["continues"]
    assert result.report["makespan_s"] == good.report["makespan_s"]
    assert result.report["unfeasible_goals"] == good.report["unfeasible_goals"]
    assert {p.name: p.read_bytes() for p in copy.iterdir() if p.is_file()} == before


def test_a_missing_file_is_computed(run, tmp_path):
    copy = tmp_path / "run"
    shutil.copytree(run, copy)
    (copy / GEOMETRY_FILE).unlink()
    assert read_geometry(copy).problem
    result = replan(copy, tmp_path / "new", at=50.0)
    assert result.valid and result.report["continues"]["reused_geometry"] == []
    assert (tmp_path / "new" / GEOMETRY_FILE).is_file()  # the new folder can be continued


def test_added_robots_compute_only_their_own_maps(run, tmp_path):
    scenario = load_scenario(SCENARIOS / "depot-los.yaml")
    spec = scenario.robots[0]
    extra = tmp_path / "joins.yaml"
    extra.write_text(
        "robots:\n"
        f"  - name: helper\n    radius: {spec.radius}\n"
        f"    start: [{spec.start[0]}, {spec.start[1]}]\n"
    )
    result = replan(run, tmp_path / "new", at=80.0, add=extra)
    assert result.valid and result.report["continues"]["mode"] == "full"
    assert sorted(result.report["continues"]["reused_geometry"]) == sorted(
        r.name for r in scenario.robots
    )
    assert "helper" in {r.name for r in result.robots}


def test_build_geometry_with_stored_masks_is_the_same_geometry(run):
    scenario = load_scenario(SCENARIOS / "depot-los.yaml")
    fresh = build_geometry(scenario, lambda *a: None)
    reused = build_geometry(scenario, lambda *a: None, stored=read_geometry(run))
    assert sorted(reused.reused) == sorted(r.name for r in scenario.robots)
    assert fresh.reused == ()
    assert fresh.goal_names == reused.goal_names
    for a, b in zip(fresh.grid.robots, reused.grid.robots):
        assert np.array_equal(np.asarray(a.estimated_cost), np.asarray(b.estimated_cost))
        assert np.array_equal(np.asarray(a.reach), np.asarray(b.reach))
    assert StoredGeometry(None).masks(scenario.robot_pixels(fresh.occupancy)[0], b"") is None


def test_poses_from_outside_snap_the_same_on_the_stored_masks(run, monkeypatch):
    import importlib

    from actmap.plan_state import read_plan_state
    from actmap.replan import remaining_scenario, resume_point

    state = read_plan_state(run)
    occupancy = state.occupancy
    poses = {}
    for robot in state.scenario.robot_pixels(occupancy):
        row, col = robot.start
        x, y = occupancy.pixel_to_world(row, col)
        poses[robot.name] = [float(x) + 0.5 * occupancy.resolution, float(y)]
    resume = resume_point(state, done=[], poses=poses)
    stored = read_geometry(run)
    computed = remaining_scenario(state, resume)

    def no_maps(*args, **kwargs):
        raise AssertionError("the stored masks were not used")

    monkeypatch.setattr(importlib.import_module("actmap.replan"), "actuation_maps", no_maps)
    assert remaining_scenario(state, resume, stored=stored) == computed
