"""The timed paths that robots continuing unchanged keep, read from the run's own schedule.

``replan --at T`` keeps the continuing robots' remaining stops (``actmap.replan_routes``). A
robot whose route the repair left as it was (the same stands, goals and dwell after T, from
its pose at T, to the same finish) can keep its timed path as well: the run's schedule from
T on, shifted to begin at 0. The schedule planner then takes such a path as a fixed
reservation (``ExecutionRobot::fixed``, checked there against the other kept paths: one that
would not stand is planned again like any other) and only times the robots whose routes
changed around them; that is most of a large team's schedule time saved.

Where the robot stands at T (``actmap.plan_state.position_on``): during a stop, the stop is
not done and is made again in full from 0 (its stand reached at 0, the rest of the path
``T - t0`` later than in the run); during a wait, the wait goes on; mid-drive, at the pixel
centre nearest its position on the path, reached at time t_p of the run: the path from there
is the run's, at the run's times less min(T, t_p) (after t_p > T the robot waits there
``t_p - T`` first, so that it is where the run had it from then on).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from .routes import Route

__all__ = ["Timeline", "kept_timeline", "kept_timelines"]

#: A timed path as the schedule planner takes it: knot pixels (row * cols + col), knot times
#: (seconds) and, per stand, the index of the knot at which the robot arrives there.
Timeline = tuple[np.ndarray, np.ndarray, np.ndarray]

_EPS = 1e-6


def _knots(
    segments: Sequence[Mapping[str, Any]], pid: Callable[[float, float], int]
) -> tuple[list[int], list[float], list[int]]:
    """The run's segments as knots (pixel ids, times: a navigate segment's vertices at times
    in proportion to the length driven, a stop's two ends) and each segment's first knot."""
    pixels: list[int] = []
    times: list[float] = []
    firsts: list[int] = []

    def knot(p: int, t: float) -> None:
        if not (pixels and pixels[-1] == p and abs(times[-1] - t) <= _EPS):
            pixels.append(p)
            times.append(t)

    for seg in segments:
        t0, t1 = float(seg["t0"]), float(seg["t1"])
        path = [(float(x), float(y)) for x, y in seg["path"]]
        knot(pid(*path[0]), t0)
        firsts.append(len(pixels) - 1)
        if seg["kind"] == "navigate" and len(path) >= 2:
            lengths = [math.dist(a, b) for a, b in zip(path, path[1:])]
            total = sum(lengths)
            done = 0.0
            for b, length in zip(path[1:], lengths):
                done += length
                knot(pid(*b), t0 + (t1 - t0) * done / total if total > 0 else t1)
        else:  # a stop's end (a zero dwell too: the arrival knot and the one after it)
            pixels.append(pixels[-1])
            times.append(t1)
    return pixels, times, firsts


def kept_timeline(
    segments: Sequence[Mapping[str, Any]],
    at: float,
    route: Route,
    dwell: Sequence[float],
    cols: int,
    pixel_of: Callable[[float, float], tuple[int, int]],
    goal_names: Callable[[Sequence[int]], list[str]],
) -> tuple[Route, Timeline] | None:
    """The robot's timed path from ``at`` on (module docstring) and its route with the stands
    of the run (where it actuated each stop's goals), or None when its ``route`` (the repaired
    one, ``dwell`` seconds per stop) is not the run's remaining route: another start, other
    stops (goals, in order), dwell or finish."""
    if not segments:
        return None

    def pid(x: float, y: float) -> int:
        row, col = pixel_of(x, y)
        return int(row) * cols + int(col)

    pixels, times, firsts = _knots(segments, pid)
    # The remaining stops: the actuate segments that end after T (their arrival knots).
    ahead = [
        (firsts[i], s) for i, s in enumerate(segments) if s["kind"] == "actuate" and s["t1"] > at
    ]
    remaining = [k for k, _ in ahead]
    first = next((i for i, s in enumerate(segments) if float(s["t1"]) > at), None)
    if first is None:  # done: it rests where its last segment ended
        anchor, p, t_p = len(pixels) - 1, pixels[-1], at
    else:
        seg = segments[first]
        anchor = firsts[first]
        p, t_p = pixels[anchor], times[anchor]
        if seg["kind"] == "wait" or (seg["kind"] == "navigate" and at <= t_p):
            t_p = max(at, t_p)
        elif seg["kind"] == "navigate":
            # Mid-drive: the piece a -> b under way at T, its pixels evenly apart in time; the
            # pixel nearest the position at T (as position_on finds it).
            j = anchor
            while j + 1 < len(pixels) and times[j + 1] <= at:
                j += 1
            if j + 1 >= len(pixels):
                return None
            a, b = pixels[j], pixels[j + 1]
            ra, ca, rb, cb = a // cols, a % cols, b // cols, b % cols
            n = max(abs(rb - ra), abs(cb - ca))
            ta, tb = times[j], times[j + 1]
            f = (at - ta) / (tb - ta) if tb > ta else 1.0
            k = min(n, max(0, round(f * n))) if n else 0
            anchor, p, t_p = j, a, ta
            if n and k == n:
                anchor, p, t_p = j + 1, b, tb
            elif k > 0:
                p = (ra + round(k * (rb - ra) / n)) * cols + ca + round(k * (cb - ca) / n)
                t_p = ta + (tb - ta) * k / n
                pixels.insert(j + 1, p)
                times.insert(j + 1, t_p)
                remaining = [i + 1 if i > j else i for i in remaining]
                anchor = j + 1
        # (an actuate under way: its stand reached at 0, the stop made again in full)
    if route.start[0] * cols + route.start[1] != p:
        return None
    if len(remaining) != len(route.stops) or len(dwell) != len(route.stops):
        return None
    if any(i < anchor for i in remaining):
        return None
    cells = sorted({g for s in route.stops for g in s.goals})
    by_cell = dict(zip(cells, goal_names(cells)))
    stops = []
    for i, stop, seconds, (_, seg) in zip(remaining, route.stops, dwell, ahead):
        if sorted(by_cell[g] for g in stop.goals) != sorted(seg["goals"]):
            return None
        # The stand the run actuated these goals from (the route's own can differ where it
        # was chosen from another position: the first stop after a pose mid-drive).
        stops.append(dataclasses.replace(stop, pixel=(pixels[i] // cols, pixels[i] % cols)))
        if abs((times[i + 1] - times[i]) - float(seconds)) > 1e-6 * max(1.0, float(seconds)):
            return None
    if route.finish is not None and pixels[-1] != route.finish[0] * cols + route.finish[1]:
        return None
    shift = min(at, t_p)
    out_p, out_t = [p], [0.0]
    if t_p > at + _EPS:  # it waits where it stands until the run has it there
        out_p.append(p)
        out_t.append(t_p - at)
    offset = len(out_p) - 1
    for i in range(anchor + 1, len(pixels)):
        out_p.append(pixels[i])
        out_t.append(max(out_t[-1], times[i] - shift))
    return dataclasses.replace(route, stops=tuple(stops)), (
        np.asarray(out_p, dtype=np.int32),
        np.asarray(out_t, dtype=np.float64),
        np.asarray([i - anchor + offset for i in remaining], dtype=np.int32),
    )


def kept_timelines(
    schedule: Mapping[str, Sequence[Mapping[str, Any]]],
    at: float,
    routes: Sequence[Route],
    dwell: Mapping[str, Sequence[float]],
    cols: int,
    pixel_of: Callable[[float, float], tuple[int, int]],
    goal_names: Callable[[Sequence[int]], list[str]],
) -> list[tuple[Route, Timeline] | None]:
    """Per route (in order), the robot's route and kept timed path (:func:`kept_timeline`),
    or None."""
    return [
        kept_timeline(
            schedule.get(route.robot, []),
            at,
            route,
            dwell[route.robot],
            cols,
            pixel_of,
            goal_names,
        )
        for route in routes
    ]
