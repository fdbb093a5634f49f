"""The timed schedule: every robot's motion in seconds and metres, collision-free.

The execution layer after parallelisation. It never changes the validated plan, it times it:
each robot drives through its route's stands (``actmap.routes``) in order, at its ``speed``,
stops ``stop_time + actuation_time x goals`` seconds at each, then drives to its ``finish``
when it has one (its start, or a dock: the makespan includes that way), and the team is
deconflicted so that no two robots ever come closer than ``r_i + r_j + c_i + c_j`` (radii and
clearances, metres). Motion is 8- or 4-connected, as the scenario's ``connectivity`` says. A
robot without stops never breaks the schedule: it is planned after everyone who works and
gets out of their way when one of them crosses its start.
The search is native (``cpp/include/actmap/execution/schedule_planner.hpp``: prioritised
planning with safe intervals on each robot's navigable pixels; a robot cut off by the resting
places of earlier robots is raised above them, other priority orders follow on other
failures); this module turns its knots into segments in the map frame.

``schedule.json``::

    {"frame": "map", "makespan_s": 312.5,
     "robots": {"r1": [{"t0": 0.0, "t1": 4.2, "kind": "navigate", "path": [[x, y], ...],
                        "goals": []},
                       {"t0": 4.2, "t1": 6.2, "kind": "actuate", "path": [[x, y]],
                        "goals": ["wp_3_4", "wp_3_5"]}, ...]}}

(Inside the run a segment's goals are cell ids; ``Schedule.to_json(grid)`` names them.)

Segments of a robot are contiguous: each starts when and where the previous one ended, the
first at t = 0 on the start. ``navigate`` drives the polyline at the robot's speed (its pixels
are navigable for the robot), ``wait`` and ``actuate`` stand still (actuate for
``stop_time`` + ``actuation_time`` per goal, within the actuation radius of every goal listed).
After its last segment a robot stays where it is.

Per robot the schedule measures (``Schedule.robot_metrics``): ``eta_s`` (the end of its last
segment), ``finish_s`` (when it reaches its finish, or ends its last stop; 0 without either),
``dwell_s`` (actuating), ``drive_s`` (navigating), ``wait_s``, ``distance_m``, and
``clearance_min_m``: the least gap, over its whole schedule, between its body (the metre radius)
and the nearest obstacle pixel's centre (pixels outside the map count as obstacles) or another
robot's body, from the schedule's own paths: exact between robots (both move linearly between
knots, so the least distance of each piece is closed-form), at every pixel centre its path
passes through against obstacles (between two neighbouring centres a point is at most half a
diagonal off them).
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import _core
from .routes import Route
from .waypoints import waypoint_names

__all__ = ["Segment", "Schedule", "build_schedule"]


@dataclass(frozen=True)
class Segment:
    """One piece of a robot's motion (see the module docstring)."""

    t0: float
    t1: float
    kind: str  # "navigate" | "actuate" | "wait"
    path: tuple[tuple[float, float], ...]
    goals: tuple[int, ...] = ()  # goal cell ids (named in schedule.json)

    def to_json(self, names: Mapping[int, str] | None = None) -> dict[str, Any]:
        """The segment's JSON object; ``names`` maps goal cells to waypoint names (without it
        the goals are written as cell ids)."""
        goals = [names[g] for g in self.goals] if names is not None else list(self.goals)
        return {
            "t0": self.t0,
            "t1": self.t1,
            "kind": self.kind,
            "path": [[x, y] for x, y in self.path],
            "goals": goals,
        }


@dataclass
class Schedule:
    """The team's schedule; ``ok`` False means none was found (``reason`` says why) and
    ``robots`` is then empty."""

    ok: bool
    reason: str
    robots: dict[str, list[Segment]] = field(default_factory=dict)
    priority: list[str] = field(default_factory=list)
    # The robots whose fixed timed path (build_schedule's ``fixed``) was kept as it was.
    kept: list[str] = field(default_factory=list)
    orders_tried: int = 0
    seconds: float = 0.0
    # Per robot: when it reaches its finish (None: it has none) and its least clearance (m).
    finish_at: dict[str, float | None] = field(default_factory=dict)
    clearance_min_m: dict[str, float] = field(default_factory=dict)

    @property
    def makespan_s(self) -> float:
        """The end of the last segment (0 when nobody moves)."""
        return max((segs[-1].t1 for segs in self.robots.values() if segs), default=0.0)

    def to_json(self, grid: Any = None) -> dict[str, Any]:
        """The content of schedule.json: goals by waypoint name when ``grid`` (the run's
        WaypointGrid) is given, by cell id otherwise. The names are made here, for the file."""
        names = None
        if grid is not None:
            cells = sorted({g for segs in self.robots.values() for s in segs for g in s.goals})
            names = dict(zip(cells, waypoint_names(grid, cells)))
        return {
            "frame": "map",
            "makespan_s": self.makespan_s,
            "robots": {
                name: [s.to_json(names) for s in segs] for name, segs in self.robots.items()
            },
        }

    def robot_metrics(self) -> dict[str, dict[str, float]]:
        """Per robot: ``eta_s`` (end of its last segment), ``distance_m`` (driven),
        ``wait_s`` (time in wait segments); then ``finish_s``, ``dwell_s``, ``drive_s`` and
        ``clearance_min_m`` (module docstring)."""
        out = {}
        for name, segs in self.robots.items():
            distance = sum(_length(s.path) for s in segs if s.kind == "navigate")
            wait = float(sum(s.t1 - s.t0 for s in segs if s.kind == "wait"))
            entry: dict[str, float] = {
                "eta_s": segs[-1].t1 if segs else 0.0,
                "distance_m": distance,
                "wait_s": wait,
            }
            finish = self.finish_at.get(name)
            if finish is None:
                finish = max((s.t1 for s in segs if s.kind == "actuate"), default=0.0)
            entry["finish_s"] = finish
            entry["dwell_s"] = float(sum(s.t1 - s.t0 for s in segs if s.kind == "actuate"))
            entry["drive_s"] = float(sum(s.t1 - s.t0 for s in segs if s.kind == "navigate"))
            if name in self.clearance_min_m:
                entry["clearance_min_m"] = self.clearance_min_m[name]
            out[name] = entry
        return out


def _length(path: Sequence[tuple[float, float]]) -> float:
    return float(sum(math.dist(a, b) for a, b in zip(path, path[1:])))


def _segments(
    pixels: np.ndarray, times: np.ndarray, arrivals: np.ndarray, route: Route, world: np.ndarray
) -> list[Segment]:
    """Knots -> segments: runs of moves are one navigate, a stop at a stand's arrival knot is
    its actuate, any other stop is a wait (consecutive waits merged)."""
    stop_at = {int(k): i for i, k in enumerate(arrivals.tolist())}
    out: list[Segment] = []
    n = len(pixels)
    k = 0
    while k + 1 < n:
        if pixels[k + 1] != pixels[k]:
            j = k
            while j + 1 < n and pixels[j + 1] != pixels[j]:
                j += 1
            out.append(
                Segment(
                    float(times[k]),
                    float(times[j]),
                    "navigate",
                    tuple((float(x), float(y)) for x, y in world[k : j + 1]),
                )
            )
            k = j
            continue
        point = ((float(world[k, 0]), float(world[k, 1])),)
        if k in stop_at:
            out.append(
                Segment(
                    float(times[k]),
                    float(times[k + 1]),
                    "actuate",
                    point,
                    route.stops[stop_at[k]].goals,
                )
            )
        elif times[k + 1] > times[k]:
            if out and out[-1].kind == "wait":
                out[-1] = Segment(out[-1].t0, float(times[k + 1]), "wait", point)
            else:
                out.append(Segment(float(times[k]), float(times[k + 1]), "wait", point))
        k += 1
    return out


def build_schedule(
    occupancy: Any,
    routes: Sequence[Route],
    navigable: Sequence[np.ndarray],
    radii_m: Sequence[float],
    speeds_mps: Sequence[float],
    actuation_times_s: Sequence[float],
    *,
    stop_times_s: Sequence[float] | None = None,
    clearances_m: Sequence[float] | None = None,
    connectivity: int = 8,
    time_limit: float = 60.0,
    max_orders: int = 8,
    stop: Any = None,
    polish_orders: int = 4,
    first_order: Sequence[int] = (),
    fixed: Sequence[tuple[np.ndarray, np.ndarray, np.ndarray] | None] = (),
) -> Schedule:
    """Times ``routes`` (one per robot, with its navigable mask, body radius in metres, speed in
    m/s, seconds per actuated goal and, optionally, seconds per stop and clearance in metres;
    each route's ``finish``, when set, is where it ends) on ``occupancy`` with ``connectivity``
    (8 or 4) motion; world outputs go through the map's transform
    (``OccupancyMap.pixels_to_world``). ``stop`` (an ``actmap.planning.StopToken``) ends the
    search from another thread: the schedule is then not ok, reason "stopped on request".
    ``polish_orders``: how many more priority orders the planner tries after its first
    schedule (the earliest-ending is kept); ``first_order``: a priority order (route indices)
    tried before the planner's own; ``fixed``: per route, a timed path (knot pixel ids, knot
    times, the arrival knot of each stop) to keep as a reservation where it stands
    (``ExecutionRobot::fixed``; None or no entry: timed by the search)."""
    t_start = time.perf_counter()
    res = float(occupancy.resolution)
    cols = int(occupancy.shape[1])
    n = len(routes)
    stop_times = [0.0] * n if stop_times_s is None else [float(v) for v in stop_times_s]
    clearances = [0.0] * n if clearances_m is None else [float(v) for v in clearances_m]
    robots = []
    for route, mask, radius, speed, act, per_stop, clearance in zip(
        routes, navigable, radii_m, speeds_mps, actuation_times_s, stop_times, clearances
    ):
        robots.append(
            {
                "name": route.robot,
                "navigable": np.ascontiguousarray(mask, dtype=bool),
                "start": route.start[0] * cols + route.start[1],
                "stands": np.array(
                    [s.pixel[0] * cols + s.pixel[1] for s in route.stops], dtype=np.int32
                ),
                # A stop: its stop time, then its goals' actuation (0.0 + x is x exactly, so
                # a team without stop times dwells as before).
                "dwell": np.array(
                    [per_stop + act * len(s.goals) for s in route.stops], dtype=np.float64
                ),
                # Body + clearance: the planner keeps the sum of two such radii between
                # centres, r_i + r_j + c_i + c_j.
                "radius": (radius + clearance) / res,
                "speed": speed / res,
                "finish": None
                if route.finish is None
                else route.finish[0] * cols + route.finish[1],
            }
        )
    for entry, path in zip(robots, fixed):
        entry["fixed"] = path
    result = _core.plan_schedule(
        robots,
        time_limit,
        max_orders,
        stop,
        connectivity,
        polish_orders=polish_orders,
        first_order=list(first_order),
    )
    schedule = Schedule(
        bool(result["ok"]),
        str(result["reason"]),
        priority=[routes[i].robot for i in result["priority"]],
        kept=[route.robot for route, kept in zip(routes, result["kept"]) if kept],
        orders_tried=int(result["orders_tried"]),
    )
    if schedule.ok:
        tracks = []
        for route, (pixels, times, arrivals) in zip(routes, result["timelines"]):
            rc = np.stack([pixels // cols, pixels % cols], axis=1).astype(np.float64)
            world = np.asarray(occupancy.pixels_to_world(rc))
            schedule.robots[route.robot] = _segments(pixels, times, arrivals, route, world)
            # The finish is reached at the last knot: the way there is the timeline's end.
            schedule.finish_at[route.robot] = None if route.finish is None else float(times[-1])
            tracks.append((rc, np.asarray(times, dtype=np.float64)))
        gaps = least_clearances(
            np.asarray(occupancy.occupied, dtype=bool), tracks, radii_m, res, clearances
        )
        schedule.clearance_min_m = {r.robot: g for r, g in zip(routes, gaps)}
    schedule.seconds = time.perf_counter() - t_start
    return schedule


def schedule_team(
    occupancy: Any,
    routes: Sequence[Route],
    navigable: Sequence[np.ndarray],
    robots: Sequence[Any],
    *,
    connectivity: int = 8,
    time_limit: float = 60.0,
    stop: Any = None,
    polish_orders: int = 4,
    first_order: Sequence[int] = (),
    fixed: Sequence[tuple[np.ndarray, np.ndarray, np.ndarray] | None] = (),
) -> Schedule:
    """:func:`build_schedule` for a team of :class:`actmap.RobotModel` records (one per route,
    in order): their metre radius (the pixel radius times the resolution when they have none),
    speed, actuation time, stop time and clearance."""
    res = float(occupancy.resolution)
    return build_schedule(
        occupancy,
        routes,
        navigable,
        [r.radius * res if r.radius_m is None else r.radius_m for r in robots],
        [r.speed for r in robots],
        [r.actuation_time for r in robots],
        stop_times_s=[r.stop_time for r in robots],
        clearances_m=[r.clearance for r in robots],
        connectivity=connectivity,
        time_limit=time_limit,
        stop=stop,
        polish_orders=polish_orders,
        first_order=first_order,
        fixed=fixed,
    )


def least_clearances(
    occupied: np.ndarray,
    tracks: Sequence[tuple[np.ndarray, np.ndarray]],
    radii_m: Sequence[float],
    resolution: float,
    clearances_m: Sequence[float] | None = None,
) -> list[float]:
    """Per robot, the least gap (metres) between its body and an obstacle pixel's centre or
    another robot's body along its track (knots: (row, col) pixels and times; after its last
    knot a robot stands still). Robots: exact per piece between the two tracks' merged knots,
    where both move linearly. Obstacles: at every pixel centre the path passes through (a
    timeline's knots are joined by straight runs of equal steps), by rings of growing distance
    around them all at once; the rings start beyond the robot's navigation radius
    (``radius + clearance``, less a pixel for its rounding), inside which a navigable pixel
    holds no obstacle, and stop at the first that meets one."""
    clearances = [0.0] * len(tracks) if clearances_m is None else list(clearances_m)
    lows = [
        max(0, int(math.floor((float(r) + float(c)) / resolution)) - 1)
        for r, c in zip(radii_m, clearances)
    ]
    far = 128  # px searched beyond the radius; farther counts as that far
    pad = max(lows, default=0) + far + 1
    padded = np.pad(np.asarray(occupied, dtype=bool), pad, constant_values=True)
    width = padded.shape[1]
    flat = padded.ravel()
    gaps = []
    for (rc, _), radius, low in zip(tracks, radii_m, lows):
        pixels = _path_pixels(np.rint(rc).astype(np.int64))
        if len(pixels) == 0:
            gaps.append(math.inf)
            continue
        ids = np.unique((pixels[:, 0] + pad) * width + pixels[:, 1] + pad)
        gaps.append(_ring_distance(flat, width, ids, low, low + far) * resolution - float(radius))
    # A pair whose tracks' bounding boxes lie farther apart than both robots' least gaps so
    # far cannot lower either: skipped (a 40-robot warehouse has 780 pairs).
    boxes = [
        (rc.min(axis=0), rc.max(axis=0)) if len(rc) else (np.zeros(2), np.zeros(2))
        for rc, _ in tracks
    ]
    for i in range(len(tracks)):
        for j in range(i + 1, len(tracks)):
            (lo_i, hi_i), (lo_j, hi_j) = boxes[i], boxes[j]
            apart = np.maximum(0.0, np.maximum(lo_i - hi_j, lo_j - hi_i))
            bound = float(np.hypot(*apart)) * resolution - float(radii_m[i]) - float(radii_m[j])
            if bound >= max(gaps[i], gaps[j]):
                continue
            d = _least_distance(tracks[i], tracks[j]) * resolution
            gap = d - float(radii_m[i]) - float(radii_m[j])
            gaps[i] = min(gaps[i], gap)
            gaps[j] = min(gaps[j], gap)
    return gaps


def _path_pixels(rc: np.ndarray) -> np.ndarray:
    """Every pixel of a knot sequence's path: consecutive knots are one pixel, or the ends of a
    straight run of equal unit steps (``compress`` in schedule_planner.cpp keeps no other)."""
    if len(rc) < 2:
        return rc
    d = np.diff(rc, axis=0)
    n = np.abs(d).max(axis=1)
    moving = n > 0
    d, n, origin = d[moving], n[moving], rc[:-1][moving]
    if len(n) == 0:
        return rc[:1]
    step = d // n[:, None]
    piece = np.repeat(np.arange(len(n)), n)
    k = np.arange(len(piece)) - np.repeat(np.cumsum(n) - n, n) + 1
    return np.concatenate([rc[:1], origin[piece] + step[piece] * k[:, None]])


_BANDS: dict[tuple[int, int, int], tuple[np.ndarray, np.ndarray, np.ndarray]] = {}


def _band(low: int, high: int, width: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The offsets (flat, rows ``width`` wide) of distance in (low, high], nearest first, the
    squared distances and where each distance's ring begins (cached: a map's robots share
    few radii)."""
    key = (low, high, width)
    if key not in _BANDS:
        dy, dx = np.mgrid[-high : high + 1, -high : high + 1]
        d2 = (dy * dy + dx * dx).ravel()
        keep = (d2 > low * low) & (d2 <= high * high)
        d2, offsets = d2[keep], (dy * width + dx).ravel()[keep]
        order = np.argsort(d2, kind="stable")
        d2, offsets = d2[order], offsets[order]
        starts = np.concatenate([[0], np.flatnonzero(np.diff(d2)) + 1, [len(d2)]])
        if len(_BANDS) >= 64:
            _BANDS.clear()
        _BANDS[key] = (offsets, d2, starts)
    return _BANDS[key]


def _ring_distance(flat: np.ndarray, width: int, ids: np.ndarray, low: int, high: int) -> float:
    """The least distance (px) from the pixels ``ids`` (flat ids of a padded grid ``width``
    wide) to a True pixel of ``flat``, known to exceed ``low``; ``high`` when none is nearer.
    Bands of 8 px, ring by ring: a robot's least gap is usually within a few pixels of its
    radius, so few rings are looked at."""
    for a in range(low, high, 8):
        offsets, d2, starts = _band(a, min(a + 8, high), width)
        for k in range(len(starts) - 1):
            ring = offsets[starts[k] : starts[k + 1]]
            # In chunks: a ring of a big robot times a building's path would be gigabytes.
            chunk = max(1, (1 << 22) // len(ring))
            for start in range(0, len(ids), chunk):
                if flat[ids[start : start + chunk, None] + ring[None, :]].any():
                    return math.sqrt(float(d2[starts[k]]))
    return float(high)


def _least_distance(a: tuple[np.ndarray, np.ndarray], b: tuple[np.ndarray, np.ndarray]) -> float:
    """The least distance (px) between two tracks over all time: on the merged knot times both
    move linearly, so each piece's least distance is that of a point to a segment."""
    (pa, ta), (pb, tb) = a, b
    if len(ta) == 0 or len(tb) == 0:
        return math.inf
    t = np.union1d(ta, tb)

    def at(p: np.ndarray, tp: np.ndarray) -> np.ndarray:
        # np.interp needs increasing times: a zero-length stop repeats a time at one place.
        keep = np.concatenate([np.diff(tp) > 0, [True]])
        return np.stack([np.interp(t, tp[keep], p[keep, k]) for k in (0, 1)], axis=1)

    d = at(pa, ta) - at(pb, tb)
    d0, e = d[:-1], d[1:] - d[:-1]
    ee = np.einsum("ij,ij->i", e, e)
    s = np.clip(-np.einsum("ij,ij->i", d0, e) / np.where(ee > 0, ee, 1.0), 0.0, 1.0)
    closest = d0 + e * s[:, None]
    least = np.sqrt(np.einsum("ij,ij->i", closest, closest)).min() if len(closest) else math.inf
    return float(min(least, float(np.hypot(*d[-1]))))
