"""The downsampled waypoint grid, estimated costs (eq. 9) and per-robot cell graphs.

Cells: with spacing ``s`` (the paper's s_r: 10 for "H", 15 for "L"), cell ``(i, j)`` covers pixel
rows ``[i*s, min((i+1)*s, H))`` and columns ``[j*s, min((j+1)*s, W))``; there are
``ceil(H/s) x ceil(W/s)`` cells; id ``i * cell_cols + j``; centre pixel
``((r0 + r1 - 1) // 2, (c0 + c1 - 1) // 2)``. Goals are the cells whose centre pixel is free.

Per robot (its navigable set L, actuation radius a, connectivity k):

- it stands on every cell holding a pixel of L (``cells``);
- two k-neighbouring cells are connected (``edges``, pairs ``a < b``) when a pixel of L in one
  is a k-neighbour of a pixel of L in the other;
- ``reach`` holds pairs ``(from cell id, goal cell id)``: the goal's centre lies within ``a`` of
  a pixel of L in the cell;
- ``estimated_cost[g] = ceil(AM(centre(g)) / s)`` (eq. 9), -1 when outside A;
- ``task_cost[g]`` = 1 + cell-graph steps from the start cell to the nearest cell reaching g:
  the exact optimum for g alone in the generated task, -1 when unfeasible.

Waypoint names: cell ``(i, j)`` is the PDDL object ``wp_<i>_<j>``. The rule is written once, in
C++ (``WaypointGrid::waypoint_name`` and its inverse ``cell_of_name``; the PDDL writer of
``coverage_task.cpp`` formats the same names, tested against it): everything in Python names
cells and reads names through those two (``waypoint_names`` for many cells at once). Inside a
run cells are ids; names appear only where a file or a report is written.

The design rule, tested: ``estimated_cost[g] >= 0`` iff ``task_cost[g] >= 0`` iff g is
reachable in the generated PDDL facts. The centre is in A iff some pixel of L lies within a of it
iff that pixel's cell reaches g; and all cells holding pixels of L are connected to the start
cell, since L is k-connected and k-neighbouring pixels lie in equal or k-neighbouring cells.
"""

from __future__ import annotations

import operator
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from ._core import ActuationMap, RobotCells, StopToken, WaypointGrid
from ._core import waypoint_grid as _waypoint_grid
from ._core import waypoint_grid_of_robots as _waypoint_grid_of_robots
from ._errors import GridError, RobotError
from .occupancy import OccupancyMap

__all__ = [
    "ActuationMasks",
    "GridOfRobots",
    "RobotCells",
    "WaypointGrid",
    "cell_ids",
    "waypoint_grid",
    "waypoint_grid_of_robots",
    "waypoint_names",
]

_INT32_MAX = 2**31 - 1


def waypoint_grid(
    occupied: Any,
    maps: Sequence[Any],
    spacing: int,
    *,
    names: Sequence[str] | None = None,
) -> WaypointGrid:
    """Build the waypoint grid over ``occupied`` (2-D numpy bool or :class:`OccupancyMap`) for
    the robots' :class:`ActuationMap` objects ``maps`` (one native thread per robot, GIL
    released). ``names`` renames the robots (default: the maps' names).

    Returns a :class:`WaypointGrid` with ``spacing, cell_rows, cell_cols, goals`` (int32 cell
    ids, ascending), ``goal_pixels`` (int32 (G, 2)), ``unfeasible`` (bool (G,)), ``robots``
    (:class:`RobotCells` in map order) and ``waypoint_name(cell) -> "wp_<row>_<col>"``.

    Raises:
        GridError: spacing not an integer in [1, 2^31 - 1 - H * W], wrong number of names,
            maps that are not ActuationMap objects.
        MapError: a map's shape differs from ``occupied``.
        RobotError: a name that breaks the name rule (actmap.scenario), or two names that agree
            ignoring case (one PDDL object).
    """
    spacing = _checked_spacing(spacing)
    grid = occupied.occupied if isinstance(occupied, OccupancyMap) else occupied
    maps = _as_list(maps, "maps")
    for m in maps:
        if not isinstance(m, ActuationMap):
            raise GridError(f"waypoint_grid: maps must be ActuationMap objects, got {m!r:.60}")
    if names is not None:
        names = _as_list(names, "names")
        for name in names:
            if not isinstance(name, str):
                raise GridError(f"waypoint_grid: names must be strings, got {name!r:.60}")
    return _waypoint_grid(grid, maps, spacing, names)


def _checked_spacing(spacing: Any) -> int:
    try:
        spacing = operator.index(spacing) if not isinstance(spacing, bool) else spacing
    except TypeError:
        pass
    if isinstance(spacing, bool) or not isinstance(spacing, int):
        raise GridError(f"waypoint spacing must be an integer, got {spacing!r:.60}")
    if spacing < 1:
        raise GridError(f"waypoint spacing must be >= 1 px, got {spacing}")
    if spacing > _INT32_MAX:
        raise GridError(
            f"waypoint spacing {spacing:.6g} px is out of range (at most "
            f"{_INT32_MAX}, and pixels + spacing must stay below 2^31)"
        )
    return spacing


@dataclass(frozen=True)
class ActuationMasks:
    """Of a robot's actuation map, what a run keeps once its waypoint grid is built: its
    navigable set L and its actuation space A, bool images of the map's shape (2 of the full
    map's 11 bytes per pixel: no distance or cost images)."""

    navigable: np.ndarray
    actuation: np.ndarray


class GridOfRobots(NamedTuple):
    """What ``waypoint_grid_of_robots`` returns: the grid, each robot's masks (robot order),
    and the seconds its threads spent computing the maps and the cells, summed over robots."""

    grid: WaypointGrid
    masks: list[ActuationMasks]
    map_seconds: float
    cell_seconds: float


def waypoint_grid_of_robots(
    occupied: Any,
    robots: Sequence[Any],
    spacing: int,
    *,
    connectivity: int = 8,
    keepout: np.ndarray | None = None,
    goal_area: np.ndarray | None = None,
    stop: StopToken | None = None,
    known: Sequence[ActuationMasks | None] | None = None,
) -> GridOfRobots:
    """``waypoint_grid(occupied, actuation_maps(occupied, robots, connectivity=connectivity),
    spacing)``, the same grid, without every robot's actuation map alive at once: each native
    thread computes one robot's map and keeps of it only its cells and its
    :class:`ActuationMasks`. The maps held at once are one per thread, not one per robot: what
    bounds a large fleet's memory. Robots as for ``actuation_maps``; the errors of the two
    calls (the spacing's first). ``keepout`` and ``goal_area`` (bool images of the map's shape,
    C++ ``actuation/area_masks.hpp``) leave keepout pixels out of every robot's L and limit
    the goals to the goal area's cells (centre pixel inside); a mask of another shape is a
    MapError. Ctrl-C (main thread) and the StopToken ``stop`` (e.g. raised at a run's
    deadline) end the call within milliseconds, even inside one large map: KeyboardInterrupt,
    or PlanningError for the token.

    ``known`` (one entry per robot, None for none) gives robots' masks from an earlier build on
    the same map, robot geometry (radius, reach, line of sight), connectivity and keepout, the
    caller's to guarantee (``actmap.geometry_cache`` keys them by a hash of those): a robot
    whose known L holds its start skips its map (C++ ``waypoint_grid.hpp``), the grid is the
    same; any other robot's map is computed."""
    from .actuation import as_robot_model, robot_int
    from .planning import checked_stop

    spacing = _checked_spacing(spacing)
    if isinstance(robots, (str, bytes)) or not isinstance(robots, (Sequence, Iterable)):
        raise RobotError(
            f"waypoint_grid_of_robots: robots must be a sequence of robots, got {robots!r:.60}"
        )
    models = [as_robot_model(i, robot) for i, robot in enumerate(robots)]
    grid = occupied.occupied if isinstance(occupied, OccupancyMap) else occupied
    given = (
        None
        if known is None
        else [None if k is None else (k.navigable, k.actuation) for k in known]
    )
    built, masks, seconds = _waypoint_grid_of_robots(
        grid,
        models,
        spacing,
        robot_int(connectivity, "connectivity", "*"),
        keepout,
        goal_area,
        checked_stop(stop),
        given,
    )
    return GridOfRobots(
        built,
        [ActuationMasks(nav, act) for nav, act in masks],
        float(seconds["maps"]),
        float(seconds["cells"]),
    )


def _as_list(values: Any, what: str) -> list[Any]:
    if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        raise GridError(f"waypoint_grid: {what} must be a sequence, got {values!r:.60}")
    return list(values)


def waypoint_names(grid: WaypointGrid, cells: Any) -> list[str]:
    """The names ``wp_<row>_<col>`` of ``cells`` (cell ids, any integer array or sequence), in
    order: each distinct cell is named once by ``grid.waypoint_name`` (the rule's one writer).

    Raises:
        GridError: a cell id outside the grid.
    """
    ids = np.asarray(cells, dtype=np.int64).reshape(-1)
    if ids.size == 0:
        return []
    distinct, inverse = np.unique(ids, return_inverse=True)
    names = np.array([grid.waypoint_name(int(c)) for c in distinct.tolist()], dtype=object)
    return names[inverse].tolist()


def cell_ids(grid: WaypointGrid, names: Iterable[str]) -> np.ndarray:
    """The cell ids (int32) of waypoint names, by ``grid.cell_of_name`` (the rule's one
    parser), each distinct name read once: for plans and facts that come as text (a plan file,
    a task read from PDDL).

    Raises:
        GridError: a name that is not a waypoint of the grid (the message quotes it).
    """
    seen: dict[str, int] = {}
    out = []
    for name in names:
        cell = seen.get(name)
        if cell is None:
            cell = seen[name] = int(grid.cell_of_name(name))
        out.append(cell)
    return np.asarray(out, dtype=np.int32)
