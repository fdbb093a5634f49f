"""Fixed timed paths in the schedule planner (``ExecutionRobot::fixed``, the robot dict's
``fixed``): a path that stands among the other kept ones is kept exactly, one that would
collide is planned again like any other robot, the others are timed around them, and a
malformed path is a typed error.

Judged here, not by the planner: legal motion (at most the robot's speed, navigable pixels),
every stop kept for its dwell, and no two robots closer than their radii at any instant
(positions interpolated every 0.01 s).
"""

from __future__ import annotations

import numpy as np
import pytest
from actmap import _core
from timeline_check import check_timelines

ROWS, COLS = 40, 120
RADIUS = 3.0  # px
SPEED = 10.0  # px/s


def _pid(row: int, col: int) -> int:
    return row * COLS + col


def _floor() -> np.ndarray:
    nav = np.zeros((ROWS, COLS), dtype=bool)
    nav[3 : ROWS - 3, 3 : COLS - 3] = True
    return nav


def _robot(name: str, start: tuple[int, int], stands: list[tuple[int, int]], **more) -> dict:
    return {
        "name": name,
        "navigable": _floor(),
        "start": _pid(*start),
        "stands": np.array([_pid(*s) for s in stands], dtype=np.int32),
        "dwell": np.full(len(stands), 2.0),
        "radius": RADIUS,
        "speed": SPEED,
        **more,
    }


def _straight(start: tuple[int, int], stand: tuple[int, int], wait: float = 0.0) -> tuple:
    """A path that drives straight along a row to one stand at SPEED and dwells 2 s there
    (after waiting ``wait`` s at its start)."""
    t = abs(stand[1] - start[1]) / SPEED
    pixels = [_pid(*start)]
    times = [0.0]
    if wait:
        pixels.append(_pid(*start))
        times.append(wait)
    pixels += [_pid(*stand), _pid(*stand)]
    times += [wait + t, wait + t + 2.0]
    return (
        np.array(pixels, dtype=np.int32),
        np.array(times),
        np.array([len(pixels) - 2], dtype=np.int32),
    )


def _check(robots: list[dict], timelines: list) -> None:
    check_timelines(
        robots,
        timelines,
        [r["navigable"] for r in robots],
        cols=COLS,
        speed=SPEED,
        radius=RADIUS,
    )


def test_paths_that_stand_are_kept_exactly_and_the_others_timed_around_them() -> None:
    a_path = _straight((10, 10), (10, 100))
    b_path = _straight((30, 100), (30, 10))
    robots = [
        _robot("A", (10, 10), [(10, 100)], fixed=a_path),
        _robot("B", (30, 100), [(30, 10)], fixed=b_path),
        # C crosses both lanes, top to bottom, where A and B drive: timed around them.
        _robot("C", (5, 55), [(35, 55)]),
    ]
    out = _core.plan_schedule(robots, connectivity=8)
    assert out["ok"], out["reason"]
    assert out["kept"] == [True, True, False]
    for (pixels, times, arrivals), path in zip(out["timelines"][:2], (a_path, b_path)):
        assert np.array_equal(pixels, path[0])
        assert np.array_equal(times, path[1])
        assert np.array_equal(arrivals, path[2])
    # The fixed ones come first in the priority, whatever order is asked for first.
    assert sorted(out["priority"][:2]) == [0, 1]
    first = _core.plan_schedule(robots, connectivity=8, first_order=[2, 1, 0])
    assert first["priority"] == [1, 0, 2] and first["kept"] == [True, True, False]
    _check(robots, out["timelines"])


def test_a_path_that_would_collide_is_planned_again() -> None:
    # Head-on on one lane at the same time: the second cannot keep its path.
    a_path = _straight((20, 10), (20, 100))
    b_path = _straight((20, 110), (20, 60))
    robots = [
        _robot("A", (20, 10), [(20, 100)], fixed=a_path),
        _robot("B", (20, 110), [(20, 60)], fixed=b_path),
    ]
    out = _core.plan_schedule(robots, connectivity=8)
    assert out["ok"], out["reason"]
    assert out["kept"] == [True, False]
    _check(robots, out["timelines"])
    # Without fixed paths the same team is timed as before (nobody kept).
    plain = [{k: v for k, v in r.items() if k != "fixed"} for r in robots]
    again = _core.plan_schedule(plain, connectivity=8)
    assert again["ok"] and again["kept"] == [False, False]


def test_a_kept_path_may_wait_and_a_later_robot_waits_for_it() -> None:
    # A waits 3 s at its start before it drives; B's lane is A's stand's row: B is searched.
    a_path = _straight((20, 10), (20, 60), wait=3.0)
    robots = [
        _robot("A", (20, 10), [(20, 60)], fixed=a_path),
        _robot("B", (20, 110), [(20, 30)]),
    ]
    out = _core.plan_schedule(robots, connectivity=8)
    assert out["ok"], out["reason"]
    assert out["kept"] == [True, False]
    assert np.array_equal(out["timelines"][0][1], a_path[1])
    _check(robots, out["timelines"])


@pytest.mark.parametrize(
    ("change", "words"),
    [
        (lambda p: (p[0][1:], p[1][1:], p[2] - 1), "begin on the start"),
        (lambda p: (p[0], p[1] + 1.0, p[2]), "begin on the start"),
        (lambda p: (p[0], np.array([0.0, 5.0, 4.0]), p[2]), "non-decreasing"),
        (lambda p: (p[0], p[1], np.array([0], dtype=np.int32)), "arrival 0"),
        (lambda p: (p[0], p[1], np.array([], dtype=np.int32)), "one arrival per stand"),
        (
            lambda p: (
                np.array([_pid(20, 10), _pid(23, 60), _pid(23, 60)], dtype=np.int32),
                p[1][:3],
                np.array([1], dtype=np.int32),
            ),
            "straight run",
        ),
        (lambda p: (p[0], p[1][:2], p[2]), "one length"),
    ],
)
def test_a_malformed_fixed_path_is_a_typed_error(change, words: str) -> None:
    path = change(_straight((20, 10), (20, 60)))
    robots = [_robot("A", (20, 10), [(20, 60)], fixed=path)]
    with pytest.raises(ValueError, match=words):
        _core.plan_schedule(robots, connectivity=8)


def test_a_fixed_path_through_an_obstacle_is_a_typed_error() -> None:
    robot = _robot("A", (20, 10), [(20, 60)], fixed=_straight((20, 10), (20, 60)))
    robot["navigable"][20, 30] = False
    with pytest.raises(ValueError, match="not a navigable pixel"):
        _core.plan_schedule([robot], connectivity=8)
