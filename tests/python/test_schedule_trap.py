"""A stop that ends in a trap: the earliest arrival at a stand leaves the robot dwelling there
until just before an earlier robot passes close by, too late to step away (one move takes
1/speed s). Nobody rests in its way and the floor is open, so neither the repair of cut-off
robots nor another order is what it needs: the planner must time that stop later, in the same
priority order (warehouse-10 failed in all 36 orders this way: a 16 px robot 19 px from a
small robot's lane, with 0.08 s of safety left after its dwell).

The geometry is computed, not tuned: A drives along row 40 at SPEED from t = 0 (planned first:
its route is the longer); B's stand P is 6 px above the lane, unsafe while A's centre is within
sqrt(clear^2 - 6^2) columns of it; B's dwell at P ends 0.05 s (half a move) before that.
"""

from __future__ import annotations

import math

import numpy as np
from actmap import _core
from timeline_check import check_timelines

ROWS, COLS = 60, 200
RADIUS = 3.0  # px, both robots
SPEED = 10.0  # px/s
CLEAR = 2 * RADIUS + math.sqrt(2.0) / 2.0  # the planner's clearance (radii + half a diagonal)


def _pid(row: int, col: int) -> int:
    return row * COLS + col


def _team() -> tuple[list[dict], np.ndarray]:
    nav = np.zeros((ROWS, COLS), dtype=bool)
    nav[3 : ROWS - 3, 3 : COLS - 3] = True
    lane, a_start, a_stand = 40, 10, 190
    b_start, p = (10, 100), (34, 100)
    # A's centre comes within CLEAR of P when it is `reach` columns from it.
    reach = math.sqrt(CLEAR**2 - (lane - p[0]) ** 2)
    unsafe_from = (p[1] - reach - a_start) / SPEED
    b_arrival = (p[0] - b_start[0]) / SPEED  # straight down, nobody in the way
    dwell = unsafe_from - b_arrival - 0.5 / SPEED
    robots = [
        {
            "name": "A",
            "navigable": nav,
            "start": _pid(lane, a_start),
            "stands": np.array([_pid(lane, a_stand)], dtype=np.int32),
            "dwell": np.array([1.0]),
            "radius": RADIUS,
            "speed": SPEED,
        },
        {
            "name": "B",
            "navigable": nav,
            "start": _pid(*b_start),
            "stands": np.array([_pid(*p), _pid(*b_start)], dtype=np.int32),
            "dwell": np.array([dwell, 1.0]),
            "radius": RADIUS,
            "speed": SPEED,
        },
    ]
    return robots, nav


def _check(robots: list[dict], timelines: list, nav: np.ndarray) -> None:
    """Independent of the planner (timeline_check): legal motion, every stop kept, and no
    overlap."""
    check_timelines(
        robots,
        timelines,
        [nav] * len(robots),
        cols=COLS,
        speed=SPEED,
        radius=RADIUS,
        exact_dwell=True,
        tolerance=1e-9,
    )


def test_a_stop_that_ends_in_a_trap_is_timed_later_in_the_same_order() -> None:
    robots, nav = _team()
    # No polishing: the check is that the first order works, not which order ends first.
    result = _core.plan_schedule(robots, 30.0, 8, polish_orders=0)
    assert result["ok"], result["reason"]
    # Before the fix the first order (A first) failed: "robot 'B': no collision-free way to
    # stand 1"; the schedule then came from B first, a second order.
    assert result["priority"] == [0, 1]
    assert result["orders_tried"] == 1
    _check(robots, result["timelines"], nav)
    # B reached P in a later safe interval: after A has passed, not at its earliest arrival.
    pixels, times, arrivals = result["timelines"][1]
    at_p = float(np.asarray(times)[arrivals[0]])
    b_arrival = (34 - 10) / SPEED
    assert at_p > b_arrival + 1.0
