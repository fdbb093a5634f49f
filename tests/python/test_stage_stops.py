"""Every slow native stage takes a stop (issue 27): the stop re-ordering, one large actuation map
and the waypoint grid from robots end when their StopToken is raised before or while they run,
and a run's time limit stops the geometry itself (the run is then out of time in stage
"geometry", its folder written). Bounded tests, not speed tests: the timings asserted are
loose, the latencies are measured in benchmarks/interrupt."""

from __future__ import annotations

import json
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from actmap import PlanningError, RobotModel, actuation_map, plan_scenario, waypoint_grid_of_robots
from actmap.planning import StopToken
from actmap.tour import improve_named_plan
from PIL import Image


def _pillars(size: int) -> np.ndarray:
    """An outer wall and single-pixel pillars every 7 px: line of sight sweeps many shadows, so
    one map with a long reach takes seconds on a few million pixels."""
    occ = np.zeros((size, size), dtype=bool)
    occ[:2, :] = occ[-2:, :] = occ[:, :2] = occ[:, -2:] = True
    occ[3::7, 3::7] = True
    return occ


def _stopped() -> StopToken:
    token = StopToken()
    token.stop()
    return token


def _stop_later(token: StopToken, seconds: float) -> threading.Timer:
    timer = threading.Timer(seconds, token.stop)
    timer.start()
    return timer


# ---- the stop re-ordering ---------------------------------------------------------------------


def _path_task(n: int) -> tuple[list[tuple[str, str]], list[tuple[str, str]], list[str]]:
    """A path of n waypoints, each reaching its own goal, and a zig-zag plan: to the far end
    first, then back for the rest (a sweep is far shorter)."""
    names = [f"w{i}" for i in range(n)]
    connected = [(names[i], names[i + 1]) for i in range(n - 1)]
    connected += [(b, a) for a, b in connected]
    reachable = [(w, w) for w in names]
    plan = ["(actuate r w0 w0)"]
    for i in range(n - 1):
        plan.append(f"(navigate r w{i} w{i + 1})")
    plan.append(f"(actuate r w{n - 1} w{n - 1})")
    for i in range(n - 1, 1, -1):
        plan.append(f"(navigate r w{i} w{i - 1})")
    for i in range(1, n - 1):
        if i > 1:
            plan.append(f"(navigate r w{i - 1} w{i})")
        plan.append(f"(actuate r w{i} w{i})")
    return connected, reachable, plan


def test_a_stop_raised_before_the_reordering_returns_the_plan_given() -> None:
    connected, reachable, plan = _path_task(40)
    improved = improve_named_plan("r", "w0", connected, reachable, plan)
    assert improved.length_after < improved.length_before  # the pass does improve this plan
    stopped = improve_named_plan("r", "w0", connected, reachable, plan, stop=_stopped())
    assert stopped.plan == plan  # no candidate routed: the input, still a plan of the task
    assert stopped.length_after == stopped.length_before == len(plan)


def test_a_stop_raised_while_the_reordering_runs_ends_it() -> None:
    # 6,400 stops in a scrambled order on a 240 x 240 grid: the pass takes about 0.15 s
    # alone on an idle machine (60 s allowed); a stop 10 ms in ends it with a valid plan.
    from actmap._core import improve_coverage_plan

    n = 240
    cells = np.arange(n * n).reshape(n, n)
    edges = np.concatenate(
        [
            np.stack([cells[:, :-1].ravel(), cells[:, 1:].ravel()], axis=1),
            np.stack([cells[:-1, :].ravel(), cells[1:, :].ravel()], axis=1),
        ]
    ).astype(np.int32)
    reach = np.stack([cells.ravel(), cells.ravel()], axis=1).astype(np.int32)
    goals = cells[::3, ::3].ravel()
    order = goals[(np.arange(len(goals)) * 3989) % len(goals)]
    kinds, a, b = [], [], []
    at = int(order[0])
    for goal in order.tolist():
        while at != goal:  # rows first, then columns: shortest grid paths
            r, c, gr, gc = at // n, at % n, goal // n, goal % n
            nxt = at + (n if gr > r else -n) if r != gr else at + (1 if gc > c else -1)
            kinds.append(0), a.append(at), b.append(nxt)
            at = nxt
        kinds.append(1), a.append(at), b.append(goal)
    arrays = [np.asarray(x, dtype=np.int32) for x in (kinds, a, b)]
    token = StopToken()
    timer = _stop_later(token, 0.01)
    t0 = time.monotonic()
    out_kinds, _, out_b, info = improve_coverage_plan(
        n * n, edges, reach, int(order[0]), *arrays, 60.0, stop=token
    )
    seconds = time.monotonic() - t0
    timer.cancel()
    assert info["stopped"], f"the pass ended on its own after {seconds:.1f} s"
    assert seconds < 20.0  # bounded: far below its 60 s
    assert set(out_b[out_kinds == 1].tolist()) == set(goals.tolist())
    assert len(out_kinds) <= len(kinds)


# ---- one large actuation map and the waypoint grid --------------------------------------------


def test_a_stop_raised_before_the_geometry_ends_it() -> None:
    occ = _pillars(200)
    with pytest.raises(PlanningError, match="stopped"):
        actuation_map(occ, 1, (5, 5), actuation_radius=20, line_of_sight=True, stop=_stopped())
    with pytest.raises(PlanningError, match="stopped"):
        waypoint_grid_of_robots(occ, [RobotModel("uv", 1, (5, 5), 20)], 10, stop=_stopped())
    # An unraised token changes nothing.
    plain = actuation_map(occ, 1, (5, 5), actuation_radius=20, line_of_sight=True)
    polled = actuation_map(
        occ, 1, (5, 5), actuation_radius=20, line_of_sight=True, stop=StopToken()
    )
    assert np.array_equal(plain.cost, polled.cost)


@pytest.mark.parametrize("call", ["actuation_map", "waypoint_grid_of_robots"])
def test_a_stop_raised_inside_one_large_map_ends_it(call: str) -> None:
    # One robot: before, a stop was seen only between robots (after this map), and
    # actuation_map took none at all. 0.2 s in, the map itself must end.
    occ = _pillars(2500)
    robot = RobotModel("uv", 1, (5, 5), 60, line_of_sight=True)
    token = StopToken()
    timer = _stop_later(token, 0.01)
    t0 = time.monotonic()
    with pytest.raises(PlanningError, match="stopped"):
        if call == "actuation_map":
            actuation_map(occ, 1, (5, 5), actuation_radius=60, line_of_sight=True, stop=token)
        else:
            waypoint_grid_of_robots(occ, [robot], 20, stop=token)
    timer.cancel()
    assert time.monotonic() - t0 < 10.0  # bounded, not a speed test


# ---- a run's time limit inside the geometry ---------------------------------------------------


def test_the_time_limit_stops_the_geometry_and_the_run_says_so(tmp_path: Path) -> None:
    # One robot with line of sight on a 2500 x 2500 px pillar field: its map alone takes
    # seconds. With --time-limit 0.5 the geometry stops at the deadline: the run is out of time
    # in stage "geometry", its folder written as for any stage that ran out (no task files:
    # no robot's facts were computed).
    Image.fromarray(np.where(_pillars(2500), 0, 255).astype(np.uint8)).save(tmp_path / "p.png")
    scenario = tmp_path / "pillars.yaml"
    scenario.write_text(
        "name: pillars\nmap: p.png\nresolution: 0.05\nwaypoint_spacing: 20\nrobots:\n"
        "  - name: uv\n    radius: 0.05\n    actuation_radius: 3.0\n    line_of_sight: true\n"
        f"    start: [{5.5 * 0.05:.3f}, {(2500 - 5.5) * 0.05:.3f}]\n"
    )
    t0 = time.monotonic()
    result = plan_scenario(scenario, time_limit=0.5, out_dir=tmp_path / "out")
    wall = time.monotonic() - t0
    assert result.report["valid"] is False
    assert result.report["failures"] == [
        {
            "robot": None,
            "status": "limit_reached",
            "limit": "time",
            "stage": "geometry",
            "time_limit": 0.5,
        }
    ]
    assert not result.geometry.complete  # stopped inside, not after it
    assert result.report["unfeasible_goals"] == []  # not known, so not claimed
    assert result.report["feasibility_known"] is False  # and the report says it is not known
    written = json.loads((tmp_path / "out" / "report.json").read_text())
    assert written["failures"] == result.report["failures"]
    assert not (tmp_path / "out" / "problem.pddl").exists()
    assert wall < 30.0  # bounded, not a speed test
