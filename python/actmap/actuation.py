"""Actuation spaces and actuation maps of robots (eq. 1-8 of the paper).

Conventions (pinned by tests): radii are in pixels; the disk of radius r is
``{(dy, dx): dy**2 + dx**2 <= r**2}``; pixels outside the image count as obstacles;

- ``free`` (C_free, eq. 2): pixels whose body disk holds no obstacle (exact EDT test
  ``squared distance to the nearest obstacle > r**2``);
- ``navigable`` (L, eq. 3): the 4- or 8-connected component of C_free holding the start;
- ``distance`` (eq. 5): BFS steps from the start inside L (unit cost, diagonals too with 8);
- ``actuation`` (A, eq. 4): L dilated by the actuation disk;
- ``cost`` (AM, eq. 8): ``1 + min{distance(p): p in L, |p - g| <= actuation_radius}``.

With ``line_of_sight=True`` (beyond the paper, whose disk reaches through walls) p must also
see g: no obstacle pixel's closed unit square meets the segment between the two pixel centres
(corners count, so g itself must be free; exact integer geometry). ``actuation`` and ``cost``
then hold only what is seen; nothing changes when ``actuation_radius <= radius``, because a
robot sees all of its own body disk. The rule and its proofs: C++
``actmap/actuation/line_of_sight.hpp``.

``distance`` and ``cost`` are int32 with -1 where undefined. All arrays are read-only views of
buffers owned by the returned C++ object (no copies); computing releases the GIL.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ._core import ActuationMap, StopToken
from ._core import actuation_map as _actuation_map
from ._core import actuation_maps as _actuation_maps
from ._errors import RobotError
from .names import pddl_name
from .occupancy import OccupancyMap
from .robot_ranges import CLEARANCE_RANGE, SPEED_RANGE, TIME_RANGE

__all__ = [
    "ActuationMap",
    "RobotModel",
    "actuation_map",
    "actuation_maps",
    "robot_int",
    "as_robot_model",
]


_INT32 = (-(2**31), 2**31 - 1)  # pixels and radii are 32-bit ints in the native core


def robot_int(value: Any, what: str, who: str) -> int:
    """``value`` as a 32-bit integer (the native core's pixels and radii); RobotError naming
    robot ``who`` and ``what`` otherwise."""
    if isinstance(value, bool):
        raise RobotError(f"robot '{who}': {what} must be an integer, got {value!r}")
    try:
        number = operator.index(value)
    except TypeError:
        raise RobotError(f"robot '{who}': {what} must be an integer, got {value!r:.60}") from None
    if not _INT32[0] <= number <= _INT32[1]:
        shown = str(number) if abs(number) < 10**30 else f"{str(number)[:20]}... "
        raise RobotError(
            f"robot '{who}': {what} {shown} is out of range [{_INT32[0]}, {_INT32[1]}]"
        )
    return number


def _as_start(value: Any, who: str) -> tuple[int, int]:
    # Only an ordered pair: a dict ({29: 0, 10: 0}) or a set unpacks too, into its keys in
    # insertion or hash order, and was taken for (29, 10).
    ordered = isinstance(value, (tuple, list, np.ndarray)) and not isinstance(value, str)
    try:
        if not ordered:
            raise TypeError
        row, col = value
    except (TypeError, ValueError):
        raise RobotError(
            f"robot '{who}': start must be a (row, col) pair (tuple, list or array), "
            f"got {value!r:.60}"
        ) from None
    return robot_int(row, "start row", who), robot_int(col, "start column", who)


def _grid(occupied: Any) -> Any:
    return occupied.occupied if isinstance(occupied, OccupancyMap) else occupied


@dataclass(frozen=True)
class RobotModel:
    """A robot, the one record every stage after loading hands on (the scenario makes it,
    ``actmap.scenario.Scenario.robot_pixels``; the bindings convert it to the C++ RobotModel).

    Geometry in pixels: ``radius`` (body), ``start`` ``(row, col)``, ``actuation_radius`` (reach;
    ``None`` means equal to ``radius``, the paper's case) and ``line_of_sight`` (the reach stops
    at walls; False is the paper's disk). Timing of the schedule: ``speed`` (m/s),
    ``actuation_time`` (seconds per actuated goal) and ``timing_given`` (the scenario set one of
    them itself: the makespan strategy then minimises seconds, ``actmap.makespan``).
    ``radius_m`` is the body radius in metres as the scenario gives it: the schedule keeps
    exactly that distance between robots, which the pixel radius only rounds (None when the
    robot was given in pixels only). ``stop_time`` (seconds per stop, on top of
    ``actuation_time`` per goal) and ``clearance`` (metres the schedule keeps free around the
    body: two robots stay ``r_i + r_j + c_i + c_j`` apart) complete the timing; the scenario has
    already folded the clearance into ``radius``, the pixel radius the robot navigates with
    (``round((radius_m + clearance) / resolution)``, ``actmap.scenario``). ``finish`` is the
    pixel ``(row, col)`` where its route ends (its start, or a dock), None when it ends at its
    last stop.

    The name follows the project's one name rule (C++ ``actuation/robot_model.hpp``), checked
    where a scenario is read (``actmap.scenario.check_name``) and by the native entry points
    (actuation maps, waypoint grid); this record checks only that it is a non-empty string.
    ``pddl_name`` is the robot's PDDL object, its name in lower case: how facts and plans spell
    it (PDDL is case-insensitive; the problem text lists the name as given)."""

    name: str
    radius: int
    start: tuple[int, int]
    actuation_radius: int | None = None
    line_of_sight: bool = False
    speed: float = 0.5
    actuation_time: float = 1.0
    timing_given: bool = False
    radius_m: float | None = None
    stop_time: float = 0.0
    clearance: float = 0.0
    finish: tuple[int, int] | None = None
    pddl_name: str = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise RobotError(f"robot name must be a non-empty string, got {self.name!r:.60}")
        object.__setattr__(self, "pddl_name", pddl_name(self.name))
        object.__setattr__(self, "radius", robot_int(self.radius, "radius", self.name))
        object.__setattr__(self, "start", _as_start(self.start, self.name))
        if self.actuation_radius is not None:
            object.__setattr__(
                self,
                "actuation_radius",
                robot_int(self.actuation_radius, "actuation radius", self.name),
            )
        for key in ("line_of_sight", "timing_given"):
            value = getattr(self, key)
            if not isinstance(value, (bool, np.bool_)):
                raise RobotError(
                    f"robot '{self.name}': {key} must be True or False, got {value!r:.60}"
                )
            object.__setattr__(self, key, bool(value))
        if self.finish is not None:
            try:
                row, col = self.finish
            except (TypeError, ValueError):
                raise RobotError(
                    f"robot '{self.name}': finish must be a (row, col) pair or None, got "
                    f"{self.finish!r:.60}"
                ) from None
            object.__setattr__(
                self,
                "finish",
                (
                    robot_int(row, "finish row", self.name),
                    robot_int(col, "finish column", self.name),
                ),
            )
        # (key, lowest, highest, lowest excluded): the scenario's physical ranges.
        ranges = (
            ("speed", *SPEED_RANGE, False),
            ("actuation_time", *TIME_RANGE, False),
            ("stop_time", *TIME_RANGE, False),
            ("clearance", *CLEARANCE_RANGE, False),
            ("radius_m", 0.0, math.inf, False),
        )
        for key, lo, hi, open_low in ranges:
            value = getattr(self, key)
            if value is None and key == "radius_m":
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float, np.number)):
                raise RobotError(f"robot '{self.name}': {key} must be a number, got {value!r:.60}")
            number = float(value)
            if (
                not math.isfinite(number)
                or number < lo
                or number > hi
                or (open_low and number <= lo)
            ):
                low = f"> {lo:g}" if open_low else f">= {lo:g}"
                high = "" if hi == math.inf else f" and <= {hi:g}"
                raise RobotError(
                    f"robot '{self.name}': {key} must be finite, {low}{high}, got {value!r:.60}"
                )
            object.__setattr__(self, key, number)

    @property
    def effective_actuation_radius(self) -> int:
        """The reach in effect: ``actuation_radius``, or ``radius`` when it is None."""
        return self.radius if self.actuation_radius is None else self.actuation_radius


def actuation_map(
    occupied: Any,
    radius: int,
    start: Sequence[int],
    *,
    actuation_radius: int | None = None,
    connectivity: int = 8,
    name: str = "robot",
    line_of_sight: bool = False,
    keepout: np.ndarray | None = None,
    stop: StopToken | None = None,
) -> ActuationMap:
    """Compute the actuation map of one robot on ``occupied`` (2-D numpy bool, True = obstacle,
    or an :class:`OccupancyMap`), ``radius``/``actuation_radius`` in pixels, ``start`` a
    ``(row, col)`` pair. Returns an :class:`ActuationMap` with ``free, navigable, actuation``
    (bool) and ``distance, cost`` (int32, -1 where undefined). With ``line_of_sight=True`` the
    robot actuates only what it sees (see the module docstring). ``keepout`` (a bool image of
    the map's shape) leaves its pixels out of L: the robot's centre never enters them, while the
    reach and line of sight pass over them (C++ ``actuation/area_masks.hpp``). Ctrl-C (in the
    main thread) and the :class:`~actmap.planning.StopToken` ``stop`` end even a large map
    within milliseconds (KeyboardInterrupt, or PlanningError for the token).

    Raises:
        MapError: ``occupied`` is not a non-empty 2-D numpy bool array.
        RobotError: a name that breaks the name rule (``actmap.scenario``), radius < 0 or
            larger than the map, start outside the image, on an obstacle or outside C_free,
            connectivity not 4 or 8, line_of_sight not a bool (the message names the robot).
    """
    robot = RobotModel(
        name,
        radius,
        start,
        actuation_radius,  # type: ignore[arg-type]
        line_of_sight,
    )
    from .planning import checked_stop

    return _actuation_map(
        _grid(occupied),
        robot,
        robot_int(connectivity, "connectivity", name),
        keepout,
        checked_stop(stop),
    )


def as_robot_model(index: int, robot: Any) -> RobotModel:
    """A :class:`RobotModel` from one entry of ``robots``: a RobotModel, a mapping with keys
    ``name`` (optional), ``radius``, ``start``, ``actuation_radius`` and ``line_of_sight``
    (optional), or a tuple ``(name, radius, start[, actuation_radius[, line_of_sight]])`` /
    ``(radius, start[, actuation_radius[, line_of_sight]])``.
    Robots without a name are called ``robot<index>``."""
    if isinstance(robot, RobotModel):
        return robot
    try:
        if isinstance(robot, Mapping):
            fields = dict(robot)
            fields.setdefault("name", f"robot{index}")
            return RobotModel(**fields)
        if isinstance(robot, (tuple, list)) and 2 <= len(robot) <= 5:
            if isinstance(robot[0], str):
                return RobotModel(*robot)
            if len(robot) <= 4:
                return RobotModel(f"robot{index}", *robot)
    except TypeError as err:
        raise RobotError(f"robots[{index}]: {err}") from err
    raise RobotError(
        f"robots[{index}]: expected an actmap.RobotModel, a mapping or a (name, radius, start"
        f"[, actuation_radius[, line_of_sight]]) tuple, got {robot!r}"
    )


def actuation_maps(
    occupied: Any,
    robots: Sequence[Any],
    *,
    connectivity: int = 8,
    keepout: np.ndarray | None = None,
    stop: StopToken | None = None,
) -> list[ActuationMap]:
    """Compute several robots' actuation maps in parallel native threads; the result follows
    the order of ``robots`` (each an :class:`RobotModel`, a mapping or a tuple: see
    ``as_robot_model``). A name that breaks the name rule, or repeats another robot's name in any
    case, is a :class:`RobotError` (checked natively, before any thread starts); the first
    failing robot's error is raised after all threads finished. ``keepout`` and ``stop`` as
    for ``actuation_map``."""
    from .planning import checked_stop

    if isinstance(robots, (str, bytes)) or not isinstance(robots, (Sequence, Iterable)):
        raise RobotError(f"actuation_maps: robots must be a sequence of robots, got {robots!r:.60}")
    models = [as_robot_model(i, robot) for i, robot in enumerate(robots)]
    return _actuation_maps(
        _grid(occupied),
        models,
        robot_int(connectivity, "connectivity", "*"),
        keepout,
        checked_stop(stop),
    )
