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

import operator
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._core import ActuationMap
from ._core import actuation_map as _actuation_map
from ._core import actuation_maps as _actuation_maps
from ._errors import RobotError
from .occupancy import OccupancyMap

__all__ = ["ActuationMap", "RobotModel", "actuation_map", "actuation_maps"]


_INT32 = (-(2**31), 2**31 - 1)  # pixels and radii are 32-bit ints in the native core


def _as_int(value: Any, what: str, who: str) -> int:
    if isinstance(value, bool):
        raise RobotError(f"robot '{who}': {what} must be an integer, got {value!r}")
    try:
        number = operator.index(value)
    except TypeError:
        raise RobotError(f"robot '{who}': {what} must be an integer, got {value!r:.60}") from None
    if not _INT32[0] <= number <= _INT32[1]:
        shown = str(number) if abs(number) < 10**30 else f"{str(number)[:20]}... "
        raise RobotError(f"robot '{who}': {what} {shown} is out of range [{_INT32[0]}, "
                         f"{_INT32[1]}]")
    return number


def _as_start(value: Any, who: str) -> tuple[int, int]:
    try:
        row, col = value
    except (TypeError, ValueError):
        raise RobotError(f"robot '{who}': start must be a (row, col) pair, got {value!r}") from None
    return _as_int(row, "start row", who), _as_int(col, "start column", who)


def _grid(occupied: Any) -> Any:
    return occupied.occupied if isinstance(occupied, OccupancyMap) else occupied


@dataclass(frozen=True)
class RobotModel:
    """A robot in pixels: ``radius`` (body), ``start`` ``(row, col)``, ``actuation_radius``
    (reach; ``None`` means equal to ``radius``, the paper's case) and ``line_of_sight`` (the
    reach stops at walls; False is the paper's disk)."""

    name: str
    radius: int
    start: tuple[int, int]
    actuation_radius: int | None = None
    line_of_sight: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise RobotError(f"robot name must be a non-empty string, got {self.name!r}")
        object.__setattr__(self, "radius", _as_int(self.radius, "radius", self.name))
        object.__setattr__(self, "start", _as_start(self.start, self.name))
        if self.actuation_radius is not None:
            object.__setattr__(
                self,
                "actuation_radius",
                _as_int(self.actuation_radius, "actuation radius", self.name),
            )
        if not isinstance(self.line_of_sight, (bool, np.bool_)):
            raise RobotError(f"robot '{self.name}': line_of_sight must be True or False, "
                             f"got {self.line_of_sight!r}")
        object.__setattr__(self, "line_of_sight", bool(self.line_of_sight))


def actuation_map(
    occupied: Any,
    radius: int,
    start: Sequence[int],
    *,
    actuation_radius: int | None = None,
    connectivity: int = 8,
    name: str = "robot",
    line_of_sight: bool = False,
) -> ActuationMap:
    """Compute the actuation map of one robot on ``occupied`` (2-D numpy bool, True = obstacle,
    or an :class:`OccupancyMap`), ``radius``/``actuation_radius`` in pixels, ``start`` a
    ``(row, col)`` pair. Returns an :class:`ActuationMap` with ``free, navigable, actuation``
    (bool) and ``distance, cost`` (int32, -1 where undefined). With ``line_of_sight=True`` the
    robot actuates only what it sees (see the module docstring).

    Raises:
        MapError: ``occupied`` is not a non-empty 2-D numpy bool array.
        RobotError: radius < 0 or larger than the map, start outside the image, on an obstacle
            or outside C_free, connectivity not 4 or 8, line_of_sight not a bool (the message
            names the robot).
    """
    robot = RobotModel(name, radius, start, actuation_radius,  # type: ignore[arg-type]
                       line_of_sight)
    return _actuation_map(
        _grid(occupied),
        robot.radius,
        robot.start,
        robot.actuation_radius,
        _as_int(connectivity, "connectivity", name),
        robot.name,
        robot.line_of_sight,
    )


def _as_model(index: int, robot: Any) -> RobotModel:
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
    occupied: Any, robots: Sequence[Any], *, connectivity: int = 8
) -> list[ActuationMap]:
    """Compute several robots' actuation maps in parallel native threads; the result follows
    the order of ``robots`` (each an :class:`RobotModel`, a mapping or a tuple: see
    ``_as_model``). Duplicate names are a :class:`RobotError`; the first failing robot's error
    is raised after all threads finished."""
    if isinstance(robots, (str, bytes)) or not isinstance(robots, (Sequence, Iterable)):
        raise RobotError(f"actuation_maps: robots must be a sequence of robots, got {robots!r:.60}")
    models = [_as_model(i, robot) for i, robot in enumerate(robots)]
    seen: set[str] = set()
    for robot in models:
        if robot.name in seen:
            raise RobotError(f"robot '{robot.name}': duplicate robot name")
        seen.add(robot.name)
    return _actuation_maps(
        _grid(occupied),
        [(r.name, r.radius, r.start, r.actuation_radius, r.line_of_sight) for r in models],
        _as_int(connectivity, "connectivity", "*"),
    )
