"""The goals of a resumed task: the scenario's goal area without the goals already done.

A goal waypoint is a cell whose centre pixel is free and, when the grid is given a goal area,
inside it (``actmap.waypoints``, the zones' ``goal_area``). So the grid of the remaining task
is the scenario's grid with the centre pixels of the done goals taken out of its goal area:
the robots drive and reach exactly as before (their actuation maps, line of sight included,
read the true map), those cells are no goals, every other cell, id and name stays what it was,
and every later stage (costs, routing, bounds, the PDDL files, validation) sees only the
remaining goals.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ._errors import GridError
from .waypoints import waypoint_grid

__all__ = ["done_goal_pixels", "goal_area_without"]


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
