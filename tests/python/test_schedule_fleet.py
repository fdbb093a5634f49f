"""A fleet where finished robots rest in the way of others: the schedule planner must order
the team so that nobody is cut off, and still rest every robot where its work ends.

Eight robots, four one-lane dead-end corridors off a hall. In each corridor a *blocker*
finishes at the corridor's mouth early, and a *worker* must go deep into the same corridor
later (after long actuations in the hall). Whoever is planned first, a blocker resting at the
mouth cuts its worker off for good; nothing in the stands alone shows it (the blocker rests
far from the worker's stands). The fixed orders the planner starts from get some pairs wrong
(longest route first is wrong for two pairs, its reverse and the input order for the other
two), so before the repair of cut-off robots the planner fell back to sending every robot
home (here) or ran out of time (the 40-robot warehouse). The timelines are checked here by an
independent sampler (positions interpolated every 0.05 s, its own distance and mask tests).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from actmap import _core

ROWS, COLS = 120, 200
HALL = 40  # rows [0, HALL) are the hall
CORRIDORS = (20, 70, 120, 170)  # left column of each 7 px corridor
RADIUS = 3.0  # px
SPEED = 10.0  # px/s


def _navigable() -> np.ndarray:
    free = np.zeros((ROWS, COLS), dtype=bool)
    free[2:HALL, 2 : COLS - 2] = True
    for c in CORRIDORS:
        free[HALL : ROWS - 2, c : c + 7] = True
    # Pixels where a disk of RADIUS fits (outside counts as obstacle).
    nav = np.zeros_like(free)
    r = int(RADIUS)
    offsets = [
        (dr, dc)
        for dr in range(-r, r + 1)
        for dc in range(-r, r + 1)
        if dr * dr + dc * dc <= RADIUS * RADIUS
    ]
    for row in range(ROWS):
        for col in range(COLS):
            nav[row, col] = all(
                0 <= row + dr < ROWS and 0 <= col + dc < COLS and free[row + dr, col + dc]
                for dr, dc in offsets
            )
    return nav


def _pid(row: int, col: int) -> int:
    return row * COLS + col


def _team(nav: np.ndarray) -> list[dict]:
    robots = []
    for k, c in enumerate(CORRIDORS):
        lane = c + 3
        mouth, deep = _pid(HALL + 5, lane), _pid(ROWS - 8, lane)
        far = (lane + 90) % (COLS - 20) + 10
        if k < 2:
            # The blocker's route is the longer one: longest-first plans it first.
            blocker = {"start": _pid(6, far), "stands": [_pid(30, far), mouth], "dwell": [1.0, 1.0]}
            worker = {
                "start": _pid(20, lane),
                "stands": [_pid(30, lane + 8), deep],
                "dwell": [60.0, 1.0],
            }
            pair = [("blocker", blocker), ("worker", worker)]
        else:
            # The worker's route is the longer one, and it is listed first: the reverse of
            # longest-first and the reverse of the input order plan the blocker first.
            blocker = {"start": _pid(30, lane), "stands": [mouth], "dwell": [1.0]}
            worker = {"start": _pid(6, far), "stands": [_pid(30, far), deep], "dwell": [30.0, 1.0]}
            pair = [("worker", worker), ("blocker", blocker)]
        for role, spec in pair:
            robots.append(
                {
                    "name": f"{role}{k}",
                    "navigable": nav,
                    "radius": RADIUS,
                    "speed": SPEED,
                    "start": spec["start"],
                    "stands": np.array(spec["stands"], dtype=np.int32),
                    "dwell": np.array(spec["dwell"], dtype=np.float64),
                }
            )
    for robot in robots:
        for p in [robot["start"], *robot["stands"].tolist()]:
            assert nav[p // COLS, p % COLS], (robot["name"], divmod(p, COLS))
    return robots


def _check(robots: list[dict], timelines: list, nav: np.ndarray) -> None:
    """Independent of the planner: the motion is legal and nobody ever overlaps."""
    ends = []
    tracks = []
    for robot, (pixels, times, arrivals) in zip(robots, timelines):
        pixels, times = np.asarray(pixels), np.asarray(times, dtype=float)
        rc = np.stack([pixels // COLS, pixels % COLS], axis=1).astype(float)
        assert pixels[0] == robot["start"] and times[0] == 0.0
        assert np.all(np.diff(times) >= 0)
        for (a, b), t0, t1 in zip(zip(rc, rc[1:]), times, times[1:]):
            length = float(np.linalg.norm(b - a))
            assert length <= SPEED * (t1 - t0) + 1e-9, "faster than its speed"
            n = int(np.abs(b - a).max())
            for j in range(n + 1):
                r, c = np.rint(a + (b - a) * j / max(n, 1)).astype(int)
                assert nav[r, c], f"{robot['name']} drives over ({r}, {c})"
        arrivals = np.asarray(arrivals)
        assert len(arrivals) == len(robot["stands"])
        for k, stand, dwell in zip(arrivals, robot["stands"], robot["dwell"]):
            assert pixels[k] == stand and pixels[k + 1] == stand
            assert math.isclose(times[k + 1] - times[k], dwell, rel_tol=1e-9)
        assert np.all(np.diff(arrivals) > 0)
        ends.append(times[-1])
        tracks.append((rc, times))
    horizon = max(ends)
    t = np.arange(0.0, horizon + 1.0, 0.05)
    pos = [
        np.stack([np.interp(t, times, rc[:, 0]), np.interp(t, times, rc[:, 1])], axis=1)
        for rc, times in tracks
    ]
    for i in range(len(robots)):
        for j in range(i + 1, len(robots)):
            gap = np.linalg.norm(pos[i] - pos[j], axis=1)
            worst = int(np.argmin(gap))
            need = robots[i]["radius"] + robots[j]["radius"]
            assert gap[worst] >= need - 1e-9, (
                f"{robots[i]['name']} and {robots[j]['name']} overlap at t={t[worst]:.2f}"
            )


@pytest.fixture(scope="module")
def nav() -> np.ndarray:
    return _navigable()


def test_robots_resting_in_each_others_way_are_ordered_not_sent_home(nav: np.ndarray) -> None:
    robots = _team(nav)
    # The four deterministic orders only (longest first and the input order, each reversed),
    # all wrong for some pair. Before the repair the planner then went through every variant
    # and found a schedule only by sending every robot back to its start: 13 attempts.
    result = _core.plan_schedule(robots, 30.0, 4)
    assert result["ok"], result["reason"]
    _check(robots, result["timelines"], nav)
    # Every worker is planned before its blocker, by repairs (one per pair at most).
    rank = {robots[i]["name"]: r for r, i in enumerate(result["priority"])}
    for k in range(len(CORRIDORS)):
        assert rank[f"worker{k}"] < rank[f"blocker{k}"]
    assert result["orders_tried"] <= 1 + len(CORRIDORS)
    # Everybody rests where its work ends: at its last stand, or (a blocker whose mouth a
    # worker crosses later) at the nearest place out of the way; nobody drives home.
    for robot, (pixels, _, _) in zip(robots, result["timelines"]):
        end, last = divmod(int(pixels[-1]), COLS), divmod(int(robot["stands"][-1]), COLS)
        assert pixels[-1] != robot["start"], robot["name"]
        assert math.dist(end, last) <= 40.0, (robot["name"], end, last)


def test_the_sampler_catches_an_overlap(nav: np.ndarray) -> None:
    """The independent check is not vacuous: the same schedule with blocker0 resting at its
    corridor's mouth for good (its timeline cut after its last actuation, the resting place
    that cuts worker0 off) fails it when worker0 drives through."""
    robots = _team(nav)
    result = _core.plan_schedule(robots, 30.0, 4)
    timelines = list(result["timelines"])
    _check(robots, timelines, nav)
    index = [r["name"] for r in robots].index("blocker0")
    pixels, times, arrivals = timelines[index]
    end = int(arrivals[-1]) + 2  # arrival at the mouth and the end of its actuation there
    timelines[index] = (pixels[:end], times[:end], arrivals)
    with pytest.raises(AssertionError, match="overlap"):
        _check(robots, timelines, nav)


def test_a_stop_token_ends_the_schedule(nav: np.ndarray) -> None:
    """The run's schedule thread takes its stop token (raised on Ctrl-C in the main thread):
    raised, it ends the search with a reason, not a schedule; a token never raised changes
    nothing. (Raised mid-search on building-20, whose schedule takes 8 s, the run ended 0.2 s
    after SIGINT.)"""
    from actmap import planning

    robots = _team(nav)
    assert _core.plan_schedule(robots, 30.0, 4, planning.StopToken())["ok"]
    stop = planning.StopToken()
    stop.stop()
    result = _core.plan_schedule(robots, 30.0, 4, stop)
    assert not result["ok"] and result["reason"] == "stopped on request"
    assert result["timelines"] == []


def test_polishing_keeps_the_schedule_that_ends_first(nav: np.ndarray) -> None:
    """After the first order that works the planner tries more (polish_orders) and keeps the
    earliest-ending schedule: never later than the first one found, and still legal."""

    def end(result: dict) -> float:
        return max(float(times[-1]) for _, times, _ in result["timelines"])

    robots = _team(nav)
    first = _core.plan_schedule(robots, 30.0, 8, polish_orders=0)
    polished = _core.plan_schedule(robots, 30.0, 8, polish_orders=4)
    assert first["ok"] and polished["ok"], (first["reason"], polished["reason"])
    assert polished["orders_tried"] > first["orders_tried"]
    assert end(polished) <= end(first) + 1e-9
    _check(robots, polished["timelines"], nav)
