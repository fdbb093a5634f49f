"""The OR-Tools peer's model (benchmarks/makespan/peer_task.py) is actmap's routing task: its
goals, stands, allowed robots and arc costs checked against a breadth-first search of this
file's own on tiny grids, and its pricing of routes against actmap's own route costs. The
solver call itself is the benchmark's (OR-Tools is a benchmark extra, not a test dependency):
what is tested here needs no OR-Tools."""

from __future__ import annotations

import importlib.util
import json
import sys
from collections import deque
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml
from actmap.geometry import build_geometry
from actmap.makespan import RoutingTiming, route_min_makespan, routing_timing
from actmap.run_config import silent
from actmap.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
MAKESPAN = ROOT / "benchmarks" / "makespan"


def _module(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


sys.path.insert(0, str(MAKESPAN))
peer_task = _module("peer_task", MAKESPAN / "peer_task.py")
ortools_peer = _module("ortools_peer", MAKESPAN / "ortools_peer.py")
bench_peer = _module("bench_peer", MAKESPAN / "bench_peer.py")
mcpp = sys.modules["mcpp_instances"]

# A 7 x 8 floor: walls round it and a wall with a door in the middle (True: free).
FLOOR = np.array(
    [
        [0, 0, 0, 0, 0, 0, 0, 0],
        [0, 1, 1, 1, 0, 1, 1, 0],
        [0, 1, 1, 1, 0, 1, 1, 0],
        [0, 1, 1, 1, 1, 1, 1, 0],
        [0, 1, 0, 1, 0, 1, 1, 0],
        [0, 1, 1, 1, 0, 1, 1, 0],
        [0, 0, 0, 0, 0, 0, 0, 0],
    ],
    dtype=bool,
)


def _bfs(free: np.ndarray, start: tuple[int, int]) -> dict[tuple[int, int], int]:
    """4-connected moves from ``start`` over the free cells."""
    dist = {start: 0}
    queue = deque([start])
    while queue:
        r, c = queue.popleft()
        for n in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            if free[n] and n not in dist:
                dist[n] = dist[(r, c)] + 1
                queue.append(n)
    return dist


def _instance(tmp_path: Path, robots: int, **robot_keys: object) -> Path:
    path = mcpp.write_instance(tmp_path, "tiny", FLOOR, robots, closed=True, seed=3)
    if robot_keys:
        scenario = yaml.safe_load(path.read_text())
        for i, robot in enumerate(scenario["robots"]):
            robot.update(robot_keys)
            if i == robots - 1:
                robot.pop("finish")  # one open route
        path.write_text(yaml.safe_dump(scenario, sort_keys=False))
    return path


def test_mcpp_task_is_every_free_cell_with_bfs_move_costs(tmp_path: Path) -> None:
    geo = build_geometry(load_scenario(_instance(tmp_path, 2)), silent)
    grid = geo.grid
    timing = routing_timing(geo.robots, geo.occupancy.resolution, grid=grid)
    task = peer_task.build_peer_task(grid, timing)
    cols = FLOOR.shape[1]
    free = [tuple(int(v) for v in rc) for rc in np.argwhere(FLOOR)]
    # Every free cell is a goal, and each robot actuates it from that cell (point robots).
    assert sorted(task.goal_cells.tolist()) == sorted(r * cols + c for r, c in free)
    assert (task.stands == task.goal_cells[None, :]).all()
    assert all(task.allowed(g) == [0, 1] for g in range(len(task.goal_cells)))
    assert task.classes == ((0, 1),)  # identical robots share one matrix
    matrix = peer_task.node_matrix(task, 0)
    num_goals = len(task.goal_cells)
    cell_rc = [divmod(int(c), cols) for c in task.goal_cells]
    for i, a in enumerate(cell_rc):
        moves = _bfs(FLOOR, a)
        for j, b in enumerate(cell_rc):
            # 1 m cells at 1 m/s, no dwell: 1000 ms a move.
            assert matrix[i, j] == (0 if i == j else 1000 * moves[b]), (a, b)
    for r, robot in enumerate(task.robots):
        start = divmod(robot.start, cols)
        assert robot.finish == robot.start  # finish: start
        moves = _bfs(FLOOR, start)
        end = num_goals + len(task.robots) + r
        for i, a in enumerate(cell_rc):
            assert matrix[num_goals + r, i] == 1000 * moves[a]  # out of the start
            assert matrix[i, end] == 1000 * moves[a]  # back to the finish


def test_routes_are_priced_as_actmap_prices_them(tmp_path: Path) -> None:
    # Slow robots with stop and actuation times, one without a finish.
    path = _instance(tmp_path, 3, speed=0.7, actuation_time=1.5, stop_time=0.25)
    geo = build_geometry(load_scenario(path), silent)
    timing = routing_timing(geo.robots, geo.occupancy.resolution, grid=geo.grid)
    assert timing is not None and timing.finishes[-1] == -1
    task = peer_task.build_peer_task(geo.grid, timing)
    routing = route_min_makespan(geo.grid, timing=timing)
    assert bench_peer.actmap_model_check(task, routing) == 0
    for r, route in enumerate(routing.routes):
        stops = [(cell, list(goals)) for cell, goals in route.stops]
        assert route.seconds is not None
        assert peer_task.route_cost(task, r, stops) == round(route.seconds * 1000)
    # In steps: a navigation or a stop costs 1, as actmap's steps.
    steps = peer_task.build_peer_task(geo.grid, None)
    by_steps = route_min_makespan(geo.grid)
    for r, route in enumerate(by_steps.routes):
        stops = [(cell, list(goals)) for cell, goals in route.stops]
        assert peer_task.route_cost(steps, r, stops) == route.steps


def _fake_grid() -> SimpleNamespace:
    """Two robots on a 1 x 5 row of cells (spacing 10 px): robot 0 walks all five and
    actuates its own cell; robot 1 stands only on cells 3-4 and reaches one cell either side."""
    free = [0, 1, 2, 3, 4]
    walk = np.array([[a, a + 1] for a in free[:-1]], dtype=np.int32)
    own = np.array([[c, c] for c in free], dtype=np.int32)
    wide = np.array(
        [[s, g] for s in (3, 4) for g in (s - 1, s, s + 1) if 0 <= g <= 4], dtype=np.int32
    )
    robots = [
        SimpleNamespace(name="a", edges=walk, reach=own, start=0),
        SimpleNamespace(name="b", edges=np.array([[3, 4]], dtype=np.int32), reach=wide, start=4),
    ]
    return SimpleNamespace(
        cell_rows=1,
        cell_cols=5,
        shape=(10, 50),
        spacing=10,
        goals=np.array(free, dtype=np.int32),
        unfeasible=np.zeros(5, dtype=bool),
        robots=robots,
    )


def test_stands_allowed_robots_and_dwell_costs_on_a_row() -> None:
    grid = _fake_grid()
    # 10 px at 0.05 m/px = 0.5 m: 1 s for a, 0.5 s for b; a finishes where it started.
    timing = RoutingTiming((0.5, 1.0), (1.0, 2.0), 0.05, stop_times=(0.5, 0.25), finishes=(0, -1))
    task = peer_task.build_peer_task(grid, timing)
    assert task.stands[0].tolist() == [0, 1, 2, 3, 4]
    # b's greedy cover: cell 3 covers 2, 3, 4 (three goals) before cell 4 (two).
    assert task.stands[1].tolist() == [-1, -1, 3, 3, 3]
    assert [task.allowed(g) for g in range(5)] == [[0], [0], [0, 1], [0, 1], [0, 1]]
    assert task.classes == ((0,), (1,))
    a = peer_task.node_matrix(task, 0)
    b = peer_task.node_matrix(task, 1)
    for i in range(5):
        for j in range(5):
            if i != j:  # a: 1 s a cell, a stop 0.5 s, 1 s per goal
                assert a[i, j] == 1000 * abs(i - j) + 500 + 1000
    start_a, start_b, end_a, end_b = 5, 6, 7, 8
    assert a[start_a, 0] == 1500  # a stop at the start cell itself still costs its stop time
    assert [a[i, end_a] for i in range(5)] == [1000 * i for i in range(5)]  # back to cell 0
    assert b[start_b, 2] == 500 + 250 + 2000  # drive 4 -> 3, stop, 2 s per goal
    assert b[2, 3] == 2000  # the same stand: the stop goes on, one more actuation
    assert b[2, 0] == peer_task.FORBIDDEN and b[start_b, 1] == peer_task.FORBIDDEN
    assert b[3, end_b] == 0  # no finish
    # Routes priced stop by stop: b's one stop at 3 with goals 2-4 costs 0.5 + 0.25 + 3 x 2 s.
    assert peer_task.route_cost(task, 1, peer_task.stops_of_nodes(task, 1, [2, 3, 4])) == 6750
    assert peer_task.route_cost(task, 0, peer_task.stops_of_nodes(task, 0, [1, 0])) == (
        1000 + 1500 + 1000 + 1500 + 0
    )
    with pytest.raises(ValueError, match="cannot actuate"):
        peer_task.stops_of_nodes(task, 1, [0])


def _row(name: str, makespan: float) -> dict[str, object]:
    run = {"status": "solved", "time_limit": 1.0, "makespan": makespan, "build_s": 0.1}
    return {
        "instance": name,
        "goals": 10,
        "robots": 2,
        "robot_classes": 1,
        "actmap": {
            "routing_makespan_s": 100.0,
            "routing_s": 1.0,
            "makespan_s": 120.0,
            "model_check": 0,
        },
        "peer": {"same_seconds": run | {"solve_s": 1.0, "version": "9"}},
    }


def test_only_a_run_with_the_peer_writes_its_results_merged_by_instance(tmp_path: Path) -> None:
    bench = _module("bench_makespan", MAKESPAN / "bench_makespan.py")
    results, readme = tmp_path / "peer_results.json", tmp_path / "README.md"
    where = {"results": results, "readmes": (readme,)}
    assert bench.write_peer(None, False, from_json=False, **where) is None  # no --peer
    assert not results.exists() and not readme.exists()
    bench.write_peer(
        [_row("maze-33-8", 130.0), _row("depot-mixed-3", 90.0)], False, from_json=False, **where
    )
    bench.write_peer([_row("maze-33-8", 110.0)], False, from_json=False, **where)
    rows = json.loads(results.read_text())["rows"]
    # The order of the benchmark's instances; the older depot row kept, maze's replaced.
    assert [(r["instance"], r["peer"]["same_seconds"]["makespan"]) for r in rows] == [
        ("depot-mixed-3", 90.0),
        ("maze-33-8", 110.0),
    ]
    text = readme.read_text()
    assert "<!-- makespan-peer:begin -->" in text and "| maze-33-8 | 10 / 2 (1) |" in text
    assert "110 (1.0 s) | 1.10 |" in text  # peer makespan over actmap's routing makespan


def test_without_ortools_the_peer_run_says_how_to_install_it() -> None:
    bench = _module("bench_makespan", MAKESPAN / "bench_makespan.py")
    real = ortools_peer.available
    try:
        ortools_peer.available = lambda: False
        with pytest.raises(SystemExit, match=r"pip install .*\[peers\]"):
            bench.run_peer(SimpleNamespace(peer_instances=None))
    finally:
        ortools_peer.available = real
