"""The goals of a resumed task: the scenario's goal area without the goals already done.

A goal waypoint is a cell whose centre pixel is free and, when the grid is given a goal area,
inside it (``actmap.waypoints``, the zones' ``goal_area``). So the grid of the remaining task
is the scenario's grid with the centre pixels of the done goals taken out of its goal area:
the robots drive and reach exactly as before (their actuation maps, line of sight included,
read the true map), those cells are no goals, every other cell, id and name stays what it was,
and every later stage (costs, routing, bounds, the PDDL files, validation) sees only the
remaining goals.

With capabilities (``actmap.capabilities``) what is done is per (goal, capability) *unit*: a
goal all of whose needs are served is done as above (:func:`served_goals`); a goal with some
served stays a goal, needing the others only (:func:`needs_without`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ._errors import GridError
from .capabilities import goal_needs
from .waypoints import waypoint_grid

__all__ = ["done_goal_pixels", "goal_area_without", "needs_without", "served_goals"]

Unit = tuple[str, str]  # (goal waypoint name, capability)


def done_goal_pixels(grid: Any, names: Sequence[str]) -> np.ndarray:
    """The centre pixels ((N, 2) int) of the goal waypoints ``names`` on ``grid``; GridError
    naming a name that is no waypoint, or no goal, of the grid."""
    goals = set(np.asarray(grid.goals).tolist())
    out = []
    for name in names:
        cell = int(grid.cell_of_name(name))
        if cell not in goals:
            raise GridError(f"done goal {name!r}: not a goal waypoint of this map's grid")
        out.append(grid.centre_pixel(cell))
    return np.asarray(out, dtype=np.int64).reshape(-1, 2)


def goal_area_without(
    occupied: np.ndarray,
    spacing: int,
    done: Sequence[str],
    goal_area: np.ndarray | None = None,
) -> np.ndarray:
    """``goal_area`` (None: the whole map) without the centre pixels of the goals ``done``
    (waypoint names), as a new bool mask of the map's shape."""
    # The names are read by the grid's own rule, on a grid of no robot (the same cells: they
    # depend on the image and the spacing only).
    pixels = done_goal_pixels(waypoint_grid(occupied, [], spacing), done)
    shape = np.asarray(occupied).shape
    area = np.ones(shape, dtype=bool) if goal_area is None else np.array(goal_area, dtype=bool)
    area[pixels[:, 0], pixels[:, 1]] = False
    return area


def served_goals(
    occupied: np.ndarray,
    spacing: int,
    units: Sequence[Unit],
    zones: Sequence[Any] = (),
    zone_masks: Sequence[np.ndarray] = (),
    default_require: tuple[str, ...] = ("any",),
) -> tuple[str, ...]:
    """The goals (sorted names) among ``units``' whose every capability needed (by the zones'
    ``require`` and ``default_require``, as ``actmap.capabilities.goal_needs`` says) is served
    by ``units``; GridError for a unit whose goal is no goal waypoint of the map's grid."""
    names = sorted({goal for goal, _ in units})
    if not names:
        return ()
    pixels = done_goal_pixels(waypoint_grid(occupied, [], spacing), names)
    needs = goal_needs(zones, zone_masks, pixels, default_require)
    served: dict[str, set[str]] = {}
    for goal, capability in units:
        served.setdefault(goal, set()).add(capability)
    return tuple(name for name, need in zip(names, needs) if set(need) <= served[name])


def needs_without(
    needs: Sequence[tuple[str, ...]], goal_names: Sequence[str], units: Sequence[Unit]
) -> tuple[tuple[str, ...], ...]:
    """``needs`` (per goal, in the order of ``goal_names``) less the capabilities ``units``
    serve on each goal (a unit of a goal not in ``goal_names``, or of a capability the goal
    does not need, takes nothing away)."""
    served: dict[str, set[str]] = {}
    for goal, capability in units:
        served.setdefault(goal, set()).add(capability)
    return tuple(
        tuple(c for c in need if c not in served.get(name, ())) if name in served else need
        for name, need in zip(goal_names, needs)
    )
