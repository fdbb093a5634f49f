"""The waypoint grid of a resumed task: the scenario's grid without the goals already done.

A goal waypoint is a cell whose centre pixel is free (``actmap.waypoints``); which pixels are
free is the only thing the grid's goal layout reads of the occupancy image. So the grid of the
remaining task is built from the true map's actuation maps (the robots drive and reach exactly
as before) with an occupancy image in which the centre pixels of the done goals are marked
occupied: those cells are no goals, every other cell, id and name stays what it was, and every
later stage (costs, routing, bounds, the PDDL files, validation) sees only the remaining goals.

One approximation, for robots whose reach stops at walls (``line_of_sight``): the native sweep
that decides what such a robot sees reads the same image, so a done goal's centre pixel hides
what lies exactly behind it. Disk robots (the default) are unaffected.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from ._errors import GridError
from .actuation import actuation_maps
from .waypoints import ActuationMasks, GridOfRobots, waypoint_grid

__all__ = ["done_goal_pixels", "grid_on_layout", "grid_without_goals"]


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


def grid_on_layout(
    occupied: np.ndarray,
    layout: np.ndarray,
    robots: Sequence[Any],
    spacing: int,
    *,
    connectivity: int = 8,
) -> GridOfRobots:
    """The waypoint grid of ``robots`` driving and reaching on ``occupied`` (their actuation
    maps) with its goals laid out on ``layout`` (an occupancy image of the same shape)."""
    t0 = time.perf_counter()
    maps = actuation_maps(occupied, robots, connectivity=connectivity)
    t1 = time.perf_counter()
    grid = waypoint_grid(layout, maps, spacing)
    masks = [ActuationMasks(np.asarray(m.navigable), np.asarray(m.actuation)) for m in maps]
    return GridOfRobots(grid, masks, t1 - t0, time.perf_counter() - t1)


def grid_without_goals(
    occupied: np.ndarray,
    robots: Sequence[Any],
    spacing: int,
    done: Sequence[str],
    *,
    connectivity: int = 8,
) -> tuple[GridOfRobots, np.ndarray]:
    """As ``waypoint_grid_of_robots(occupied, robots, spacing)``, without the goals ``done``
    (waypoint names) among the grid's goals (module docstring); and the occupancy image the
    goals were laid out on (``Geometry.layout``)."""
    # The names are read by the grid's own rule, on a grid of no robot (the same layout: it
    # depends on the image and the spacing only).
    pixels = done_goal_pixels(waypoint_grid(occupied, [], spacing), done)
    layout = np.array(occupied, dtype=bool, copy=True)
    layout[pixels[:, 0], pixels[:, 1]] = True
    return (
        grid_on_layout(occupied, layout, robots, spacing, connectivity=connectivity),
        layout,
    )
