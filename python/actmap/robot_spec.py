"""A robot as a scenario file gives it (:class:`RobotSpec`: metres, world coordinates), and the
reading of one ``robots`` entry: every key checked, bounded to its physical range, named in the
error when wrong."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any

from ._errors import ScenarioError
from .capabilities import capability_list
from .names import check_name
from .names import short_repr as _short
from .robot_ranges import CLEARANCE_RANGE, SPEED_RANGE, TIME_RANGE
from .strict_yaml import LOOSE_NUMBER

__all__ = ["RobotSpec", "robot_spec", "checked_number"]

_WAYPOINT = re.compile(r"wp_[0-9]+_[0-9]+", re.IGNORECASE)


@dataclass(frozen=True)
class RobotSpec:
    """A robot as the scenario file gives it, in metres and world coordinates: the scenario's
    parse of its file, turned into an :class:`actmap.RobotModel` by ``Scenario.robot_pixels``
    (see the module docstring for why it is not one already)."""

    name: str
    radius: float
    actuation_radius: float
    start: tuple[float, float]
    speed: float = 0.5  # m/s
    actuation_time: float = 1.0  # seconds per actuated goal
    line_of_sight: bool = False
    # Whether the file sets speed, actuation_time or stop_time itself: the makespan strategy
    # then minimises seconds rather than the paper's steps (actmap.makespan.routing_timing).
    timing_given: bool = False
    stop_time: float = 0.0  # seconds per stop, on top of actuation_time per goal
    clearance: float = 0.0  # metres kept free around the body (module docstring)
    # None: the route ends at its last stop; "start": back to its start; (x, y): a dock, metres
    # in the map frame.
    finish: str | tuple[float, float] | None = None
    # What work it does (actmap.capabilities): lower case, file order; ("any",) by default.
    capabilities: tuple[str, ...] = ("any",)


def checked_number(
    where: str, key: str, value: Any, *, positive: bool, integer: bool = False
) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        hint = ""
        if isinstance(value, str) and LOOSE_NUMBER.fullmatch(value.strip()):
            hint = " (a number in quotes is a string)"
        raise ScenarioError(f"{where}: key '{key}' must be a number, got {_short(value)}{hint}")
    try:
        number = float(value)
    except OverflowError:  # a YAML integer with hundreds of digits
        number = math.inf
    if not math.isfinite(number):
        raise ScenarioError(f"{where}: key '{key}' must be a finite number, got {_short(value)}")
    if integer and not number.is_integer():
        raise ScenarioError(f"{where}: key '{key}' must be an integer, got {_short(value)}")
    if number <= 0 if positive else number < 0:
        bound = "> 0" if positive else ">= 0"
        raise ScenarioError(f"{where}: key '{key}' must be {bound}, got {_short(value)}")
    return number


def robot_spec(where: str, index: int, entry: Any) -> RobotSpec:
    key = f"robots[{index}]"
    if not isinstance(entry, dict):
        raise ScenarioError(f"{where}: key '{key}' must be a mapping with name, radius, start")
    for required in ("name", "radius", "start"):
        if required not in entry:
            raise ScenarioError(f"{where}: key '{key}.{required}' is missing")
    name = entry["name"]
    if isinstance(name, int) and not isinstance(name, bool):
        name = str(name)  # "1r" style names are refused below with the naming rule
    name = check_name(name, f"{where}: key '{key}.name'")
    if _WAYPOINT.fullmatch(name):
        raise ScenarioError(
            f"{where}: key '{key}.name' = {_short(name)}: clashes with the "
            "waypoint names wp_<row>_<col> (robots and waypoints are objects of "
            "one PDDL problem)"
        )
    radius = checked_number(where, f"{key}.radius", entry["radius"], positive=False)
    act = entry.get("actuation_radius", radius)
    act = checked_number(where, f"{key}.actuation_radius", act, positive=False)
    start = entry["start"]
    if not isinstance(start, (list, tuple)) or len(start) != 2:
        raise ScenarioError(
            f"{where}: robot '{name}': key '{key}.start' must be [x, y] in metres, got "
            f"{_short(start)}"
        )
    xy = tuple(_coordinate(where, f"{key}.start", name, v) for v in start)
    # Timing of the schedule, in physical ranges (module docstring): a robot that never
    # arrives is a typo; a goal may take no time (a lamp that doses in passing).
    speed = _ranged(where, key, name, "speed", entry.get("speed", 0.5), SPEED_RANGE, "m/s", True)
    act_time = _ranged(
        where, key, name, "actuation_time", entry.get("actuation_time", 1.0), TIME_RANGE, "s"
    )
    stop_time = _ranged(where, key, name, "stop_time", entry.get("stop_time", 0.0), TIME_RANGE, "s")
    clearance = _ranged(
        where, key, name, "clearance", entry.get("clearance", 0.0), CLEARANCE_RANGE, "m"
    )
    finish = _finish(where, key, name, entry.get("finish"))
    line_of_sight = entry.get("line_of_sight", False)
    if not isinstance(line_of_sight, bool):
        raise ScenarioError(
            f"{where}: robot '{name}': key '{key}.line_of_sight' must be true or false, got "
            f"{_short(line_of_sight)}"
        )
    capabilities = ("any",)
    if "capabilities" in entry:
        capabilities = capability_list(
            entry["capabilities"], f"{where}: robot '{name}'", f"{key}.capabilities", ScenarioError
        )
    return RobotSpec(
        name,
        radius,
        act,
        (xy[0], xy[1]),
        speed,
        act_time,
        line_of_sight,
        "speed" in entry or "actuation_time" in entry or "stop_time" in entry,
        stop_time,
        clearance,
        finish,
        capabilities,
    )


def _ranged(
    where: str,
    key: str,
    robot: str,
    name: str,
    value: Any,
    bounds: tuple[float, float],
    unit: str,
    open_low: bool = False,
) -> float:
    """A robot's number within its physical range (``open_low``: the low end excluded)."""
    number = checked_number(where, f"{key}.{name} (robot '{robot}')", value, positive=open_low)
    lo, hi = bounds
    if number < lo or number > hi:
        raise ScenarioError(
            f"{where}: key '{key}.{name}' (robot '{robot}') = {_short(value)} is outside "
            f"the physical range [{lo:g}, {hi:g}] {unit}"
        )
    return number


def _finish(where: str, key: str, robot: str, value: Any) -> str | tuple[float, float] | None:
    """``finish``: omitted (None), ``start``, or ``[x, y]`` in metres, map frame."""
    if value is None or value == "start":
        return value
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise ScenarioError(
            f"{where}: robot '{robot}': key '{key}.finish' must be 'start' or [x, y] in metres, "
            f"got {_short(value)}"
        )
    x, y = (_coordinate(where, f"{key}.finish", robot, v) for v in value)
    return (x, y)


def _coordinate(where: str, key: str, robot: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ScenarioError(
            f"{where}: robot '{robot}': key '{key}' must be [x, y] in metres, got {_short(value)}"
        )
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise ScenarioError(
            f"{where}: robot '{robot}': key '{key}' must hold finite numbers, got {_short(value)}"
        )
    return number


# YAML 1.2's float forms that YAML 1.1 (PyYAML) reads as strings: no dot before the exponent.
