"""A finished run read back from its output folder, and where it stands at a time T.

``read_plan_state(OUT_DIR)`` reads report.json (its ``config``: strategy, costs and the other
keys of :class:`MapmConfig`, and the scenario file it ran), schedule.json and the scenario.
:meth:`PlanState.done_at` and :meth:`PlanState.pose_at` answer what ``replan --at T`` and
``progress --at T`` need: the goals of the actuate segments that ended at or before T (a stop
under way at T is not done: its goals remain), and each robot's position at T on its
schedule (linear along a navigate segment's polyline, still during a stop or wait, where its
last segment ended after it).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from ._errors import ReplanError, ScenarioError
from .run_config import MapmConfig
from .scenario import Scenario, load_scenario

__all__ = [
    "RESUMED_SCENARIO",
    "PlanState",
    "read_plan_state",
    "position_on",
    "checked_time",
    "scenario_yaml",
    "PlanStops",
    "read_plan_stops",
]

#: The scenario file a replanned folder holds: the team as it continued (robots at their poses
#: then), so that a replanned run can be continued in turn.
RESUMED_SCENARIO = "scenario.yaml"

Segments = Sequence[Mapping[str, Any]]


def _read_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise ReplanError(f"{path}: missing (not a finished actmap output folder?)") from None
    except (OSError, ValueError) as err:
        raise ReplanError(f"{path}: not readable JSON: {err}") from None


def checked_time(at: Any) -> float:
    """``at`` as seconds: a finite number >= 0, ReplanError otherwise."""
    if isinstance(at, bool) or not isinstance(at, (int, float)):
        raise ReplanError(f"--at must be a number of seconds, got {at!r:.60}")
    if not math.isfinite(at) or at < 0:
        raise ReplanError(f"--at must be a finite number of seconds >= 0, got {at}")
    return float(at)


def _on_path(
    a: tuple[float, float], b: tuple[float, float], f: float, occupancy: Any
) -> tuple[float, float]:
    """The point a fraction ``f`` along the straight piece a -> b of a driven path, at the
    nearest pixel centre the robot drives through on it: the schedule's pieces join pixel
    centres by runs of equal pixel moves (axis-parallel or diagonal, in pixels), so those
    centres divide the piece evenly, and each is navigable for the robot (its own path)."""
    ra, ca = occupancy.world_to_pixel(*a)
    rb, cb = occupancy.world_to_pixel(*b)
    n = max(abs(rb - ra), abs(cb - ca))
    if n == 0:
        return a
    k = min(n, max(0, round(f * n)))
    row = ra + round(k * (rb - ra) / n)
    col = ca + round(k * (cb - ca) / n)
    x, y = occupancy.pixel_to_world(row, col)
    return (float(x), float(y))


def position_on(segments: Segments, at: float, occupancy: Any = None) -> tuple[float, float] | None:
    """Where a robot is at ``at`` on its segments (None without segments); with the run's
    ``occupancy`` (its map) a position mid-drive is the nearest pixel centre it drives through,
    without it the point linearly between the knots."""
    if not segments:
        return None
    for seg in segments:
        t0, t1 = float(seg["t0"]), float(seg["t1"])
        if at >= t1:
            continue
        path = [(float(x), float(y)) for x, y in seg["path"]]
        if at <= t0 or seg["kind"] != "navigate" or len(path) < 2 or t1 <= t0:
            return path[0]
        lengths = [math.dist(a, b) for a, b in zip(path, path[1:])]
        goal = (at - t0) / (t1 - t0) * sum(lengths)
        for (a, b), length in zip(zip(path, path[1:]), lengths):
            if goal <= length and length > 0:
                if occupancy is not None:
                    return _on_path(a, b, goal / length, occupancy)
                f = goal / length
                return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
            goal -= length
        return path[-1]
    x, y = segments[-1]["path"][-1]
    return (float(x), float(y))


@dataclass(frozen=True)
class PlanState:
    """A finished run: its folder, configuration, scenario, report.json and schedule (the
    segments of schedule.json by robot, as written)."""

    folder: Path
    config: MapmConfig
    scenario: Scenario
    report: Mapping[str, Any]
    schedule: Mapping[str, Segments]
    makespan_s: float
    occupancy: Any  # the run's map (OccupancyMap)
    # The goals done before this run began (a replanned run: its report's continues), and the
    # (goal, capability) units served before it on goals that still needed others.
    done_before: frozenset[str] = frozenset()
    units_before: frozenset[tuple[str, str]] = frozenset()

    @property
    def uses_capabilities(self) -> bool:
        """Whether the run's goals need capabilities: what is done is then per unit
        (``actmap.unit_progress``)."""
        return "unfeasible_units" in self.report

    @property
    def covered(self) -> set[str]:
        """Every goal the schedule actuates."""
        return {g for segs in self.schedule.values() for s in segs for g in s["goals"]}

    def done_at(self, at: float) -> dict[str, list[str]]:
        """Per robot, the goals of its actuate segments that ended at or before ``at``."""
        return {
            robot: [
                g
                for s in segs
                if s["kind"] == "actuate" and float(s["t1"]) <= at
                for g in s["goals"]
            ]
            for robot, segs in self.schedule.items()
        }

    def remaining_at(self, at: float) -> dict[str, list[str]]:
        """Per robot, the goals of its actuate segments that end after ``at``."""
        return {
            robot: [
                g
                for s in segs
                if s["kind"] == "actuate" and float(s["t1"]) > at
                for g in s["goals"]
            ]
            for robot, segs in self.schedule.items()
        }

    def stops(self, robot: str) -> list[Mapping[str, Any]]:
        """The robot's actuate segments in schedule order (its route's stops)."""
        return [s for s in self.schedule.get(robot, []) if s["kind"] == "actuate"]

    def pose_at(self, robot: str, at: float) -> tuple[float, float] | None:
        return position_on(self.schedule.get(robot, []), at, self.occupancy)


def scenario_yaml(scenario: Scenario) -> str:
    """``scenario`` in the scenario file format (the map, zone file and keepout mask by their
    absolute paths; the timing keys only of robots whose file gave them, so that the objective
    they select stays; capabilities and ``default_require`` where they are not the default)."""
    robots = []
    for r in scenario.robots:
        entry: dict[str, Any] = {
            "name": r.name,
            "radius": r.radius,
            "actuation_radius": r.actuation_radius,
            "line_of_sight": r.line_of_sight,
            "start": [float(v) for v in r.start],
            "clearance": r.clearance,
        }
        if r.timing_given:
            entry |= {"speed": r.speed, "actuation_time": r.actuation_time}
            entry["stop_time"] = r.stop_time
        if r.finish is not None:
            entry["finish"] = r.finish if isinstance(r.finish, str) else list(r.finish)
        if r.capabilities != ("any",):
            entry["capabilities"] = list(r.capabilities)
        robots.append(entry)
    data: dict[str, Any] = {"name": scenario.name, "map": str(scenario.map_path)}
    if scenario.resolution is not None:
        data["resolution"] = scenario.resolution
    data |= {
        "waypoint_spacing": scenario.waypoint_spacing,
        "connectivity": scenario.connectivity,
        "robots": robots,
    }
    if scenario.zones_path is not None:
        data["zones"] = str(scenario.zones_path)
    if scenario.keepout_mask is not None:
        data["keepout_mask"] = str(scenario.keepout_mask)
    if scenario.default_require != ("any",):
        data["default_require"] = list(scenario.default_require)
    return json.dumps(data, indent=1) + "\n"  # JSON is YAML: no YAML writer's quirks


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _points(path: Any) -> bool:
    """A non-empty list of [x, y] finite numbers (checked by numpy at once: a schedule holds
    many points)."""
    if not isinstance(path, list) or not path:
        return False
    try:
        xy = np.asarray(path)
    except (TypeError, ValueError):  # ragged
        return False
    return (
        xy.dtype.kind in "iuf" and xy.ndim == 2 and xy.shape[1] == 2 and bool(np.isfinite(xy).all())
    )


def _check_segments(where: Path, robot: Any, segments: Any) -> None:
    """A robot's segments as schedule.json writes them; ReplanError naming the first that is
    not (a folder may come from anywhere)."""
    if not isinstance(robot, str) or not isinstance(segments, list):
        raise ReplanError(f"{where}: robot {robot!r:.60}: expected a list of segments")
    for i, seg in enumerate(segments):
        ok = (
            isinstance(seg, dict)
            and _number(seg.get("t0"))
            and _number(seg.get("t1"))
            and seg.get("kind") in ("navigate", "actuate", "wait")
            and _points(seg.get("path"))
            and isinstance(seg.get("goals"), list)
            and all(isinstance(g, str) for g in seg["goals"])
        )
        if not ok:
            raise ReplanError(f"{where}: robot {robot}: segment {i} is not a schedule segment")


def _config(where: Path, data: Any) -> MapmConfig:
    if not isinstance(data, dict):
        raise ReplanError(f"{where}: report.json has no 'config' mapping")
    known = {f.name for f in fields(MapmConfig)}
    try:
        return MapmConfig(**{k: v for k, v in data.items() if k in known}).checked()
    except (TypeError, ValueError) as err:
        raise ReplanError(f"{where}: report.json's config is not a run's: {err}") from None


def read_plan_state(folder: str | Path) -> PlanState:
    """The finished run in ``folder`` (ReplanError: not an output folder with a valid plan and
    a schedule, or its scenario file is gone)."""
    folder = Path(folder)
    if not folder.is_dir():
        raise ReplanError(f"{folder}: not a folder")
    report = _read_json(folder / "report.json")
    if not isinstance(report, dict):
        raise ReplanError(f"{folder / 'report.json'}: not a run's report")
    if not report.get("valid") or not report.get("schedule_ok"):
        raise ReplanError(
            f"{folder}: the run has no valid plan with a schedule to continue "
            f"({report.get('reason') or report.get('schedule_reason') or 'no reason given'})"
        )
    config = _config(folder, report.get("config"))
    continues = report.get("continues")
    done_before: frozenset[str] = frozenset()
    units_before: frozenset[tuple[str, str]] = frozenset()
    scenario_file = report["config"].get("scenario")
    if isinstance(continues, dict):
        # A replanned run: its own task is the scenario it wrote (robots where they were then),
        # less what was done before it.
        scenario_file = str(folder / RESUMED_SCENARIO)
        done_before = frozenset(str(g) for g in continues.get("done_goals", []))
        units_before = _units(folder, continues.get("done_units", []))
    if not isinstance(scenario_file, str) or not Path(scenario_file).is_file():
        raise ReplanError(
            f"{folder}: the scenario the run planned ({scenario_file!r:.200}) is not a file here"
        )
    try:
        scenario = load_scenario(scenario_file)
    except ScenarioError as err:
        raise ReplanError(f"{folder}: its scenario no longer loads: {err}") from None
    data = _read_json(folder / "schedule.json")
    robots = data.get("robots") if isinstance(data, dict) else None
    if not isinstance(robots, dict):
        raise ReplanError(f"{folder / 'schedule.json'}: expected {{'robots': {{name: [...]}}}}")
    for robot, segments in robots.items():
        _check_segments(folder / "schedule.json", robot, segments)
    makespan = data.get("makespan_s", 0.0)
    if not _number(makespan):
        raise ReplanError(f"{folder / 'schedule.json'}: makespan_s is not a number")
    makespan = float(makespan)
    try:
        occupancy = scenario.load_map()
    except (OSError, ValueError) as err:
        raise ReplanError(f"{folder}: the run's map no longer loads: {err}") from None
    return PlanState(
        folder, config, scenario, report, robots, makespan, occupancy, done_before, units_before
    )


def _units(folder: Path, data: Any) -> frozenset[tuple[str, str]]:
    """report.json's ``continues.done_units``: [[goal, capability], ...]."""
    if not isinstance(data, list) or not all(
        isinstance(u, list) and len(u) == 2 and all(isinstance(v, str) for v in u) for u in data
    ):
        raise ReplanError(f"{folder / 'report.json'}: continues.done_units is not [[goal, cap]]")
    return frozenset((goal, capability) for goal, capability in data)


@dataclass(frozen=True)
class PlanStops:
    """One robot's plan read back by waypoint name: ``stops[i] = (cell, goals)`` in plan order
    and ``legs[i]``, the cells driven through from the node before stop i (its start, or stop
    i - 1) to it, both ends included."""

    stops: tuple[tuple[str, tuple[str, ...]], ...]
    legs: tuple[tuple[str, ...], ...]


def read_plan_stops(path: Path) -> dict[str, PlanStops]:
    """The stops and legs of each robot (by its PDDL name) in a run's plan.txt; ReplanError for
    a file that is missing or not a coverage plan."""
    try:
        text = path.read_text()
    except OSError as err:
        raise ReplanError(f"{path}: cannot read the run's plan: {err}") from None
    stops: dict[str, list[tuple[str, list[str]]]] = {}
    legs: dict[str, list[list[str]]] = {}
    driving: dict[str, list[str]] = {}
    for number, line in enumerate(text.splitlines(), 1):
        line = line.strip()
        if not line or line.startswith(";"):
            continue
        words = line.strip("()").split()
        if len(words) < 4 or words[0] not in ("navigate", "actuate"):
            raise ReplanError(f"{path}:{number}: not an action of the coverage domain")
        kind, robot, a, b = words[:4]
        mine = stops.setdefault(robot, [])
        if kind == "navigate":
            path_cells = driving.setdefault(robot, [])
            if not path_cells:
                path_cells.append(a)
            path_cells.append(b)
            continue
        leg = driving.pop(robot, [])
        if mine and not leg and mine[-1][0] == a:
            mine[-1][1].append(b)
            continue
        mine.append((a, [b]))
        legs.setdefault(robot, []).append(leg or [a])
    return {
        robot: PlanStops(
            tuple((cell, tuple(goals)) for cell, goals in found),
            tuple(tuple(leg) for leg in legs.get(robot, [])),
        )
        for robot, found in stops.items()
    }
