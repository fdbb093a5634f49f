"""Reach pairs that one stand serves whole, for the min-makespan routing's seconds model.

A robot's reach pairs (cell c, goal g) say that *some* pixel of c in its navigable set reaches
g (the waypoint grid's rule, eq. 8 of the paper at the goal's centre). The timed schedule
stands on pixels (``actmap.routes``: a greedy cover of a stop's goals by the pixels of its
cell), so a stop whose goals no single pixel reaches is driven as several stands, each a drive
and a stop that the routing's model does not price. Measured before this module: depot-fleet's
scrubber (0.5 m body, goals 0.7 m apart) had 157 stops driven as 289 stands, 1,104 s by the
routing's model, 1,377 s in the schedule; warehouse-mixed-4's scrubbers about 40 % more driving
than the model.

:func:`single_stand_reach` keeps of each cell's pairs the goals its best pixel reaches (the
pixel of the cell reaching the most of the cell's goals, the first in row-major order on ties;
for a robot whose reach stops at walls, also seen from there), so that a stop of the routing is
one stand. A goal that no cell's best pixel reaches keeps all its pairs: what is feasible stays
feasible (its stop may then take a second stand). Every pair kept is a pair of the grid, so the
routing's plans stay plans of the run's task.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _core
from .makespan import cell_centres
from .waypoints import WaypointGrid

__all__ = ["single_stand_reach"]

# Reach pairs handled at once: each holds spacing^2 pixels (14 px cells: 196), so a chunk is a
# few MB whatever the robot's reach.
_CHUNK_PAIRS = 8192


def single_stand_reach(
    grid: WaypointGrid,
    r: int,
    robot: Any,
    navigable: np.ndarray,
    occupied: np.ndarray | None = None,
    *,
    pairs: np.ndarray | None = None,
    goal_cells: np.ndarray | None = None,
) -> np.ndarray:
    """Robot ``r``'s reach pairs of ``grid`` (k x 2, int32) that its best pixel of each cell
    serves (module docstring). ``robot`` is its :class:`actmap.RobotModel` (actuation radius in
    pixels, line of sight), ``navigable`` its navigable set on the map; ``occupied`` the map's
    obstacles, needed when the robot's reach stops at walls and goes beyond its body.

    ``pairs`` replaces the robot's pairs of the grid, e.g. its (stand cell, virtual goal) pairs
    of the capabilities' units (``actmap.capabilities``), with ``goal_cells[v]`` the grid cell
    of virtual goal v."""
    if pairs is None:
        pairs = grid.robots[r].reach
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    if len(pairs) == 0:
        return pairs.astype(np.int32)
    pairs = pairs[np.argsort(pairs[:, 0], kind="stable")]
    # The cell whose centre each pair's goal is.
    target = pairs[:, 1] if goal_cells is None else np.asarray(goal_cells, np.int64)[pairs[:, 1]]
    s = int(grid.spacing)
    height, width = grid.shape
    cols = int(grid.cell_cols)
    radius = int(robot.effective_actuation_radius)
    sight = bool(robot.line_of_sight) and radius > robot.radius
    centres = cell_centres(grid).astype(np.int64)
    navigable = np.asarray(navigable, dtype=bool)
    dy, dx = np.divmod(np.arange(s * s, dtype=np.int64), s)
    # Chunks end where a cell's pairs end (a cell's best pixel is over all its pairs).
    cut_at = np.flatnonzero(np.diff(pairs[:, 0])) + 1
    bounds = [0]
    for cut in cut_at.tolist():
        if cut - bounds[-1] >= _CHUNK_PAIRS:
            bounds.append(cut)
    bounds.append(len(pairs))

    # Per chunk which pixels of each pair's cell reach its goal (pairs x spacing^2 booleans),
    # gathered from two tables: the navigable set cut into the cells' blocks (row-major pixels
    # of each cell), and which of a block's pixels lie within the radius of a point at a given
    # offset from the block's corner (the goal centres lie on the cells' lattice, so a robot's
    # pairs take few offsets).
    cell_rows = int(grid.cell_rows)
    padded = np.zeros((cell_rows * s, cols * s), dtype=bool)
    h, w = min(height, cell_rows * s), min(width, cols * s)
    padded[:h, :w] = navigable[:h, :w]
    blocks = padded.reshape(cell_rows, s, cols, s).transpose(0, 2, 1, 3).reshape(-1, s * s)
    offsets = np.stack(
        [
            centres[target, 0] - pairs[:, 0] // cols * s,
            centres[target, 1] - pairs[:, 0] % cols * s,
        ],
        axis=1,
    )
    # One key per offset (rows of a 2-D unique sort slowly: 0.26 s for 200,000 pairs).
    low = offsets.min(axis=0)
    span = int(offsets[:, 1].max() - low[1]) + 1
    keys, which = np.unique(
        (offsets[:, 0] - low[0]) * span + (offsets[:, 1] - low[1]), return_inverse=True
    )
    unique = np.stack([keys // span + low[0], keys % span + low[1]], axis=1)
    which = which.reshape(-1)
    within = (dy[None, :] - unique[:, :1]) ** 2 + (dx[None, :] - unique[:, 1:]) ** 2 <= radius**2
    reaches_of = [
        blocks[pairs[lo:hi, 0]] & within[which[lo:hi]] for lo, hi in zip(bounds[:-1], bounds[1:])
    ]

    def choose(weight: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per pair whether its cell's best pixel under ``weight`` (per pair) reaches it, and
        that pixel (flat index on the map)."""
        keep = np.zeros(len(pairs), dtype=bool)
        best_pixel = np.zeros(len(pairs), dtype=np.int64)
        for (lo, hi), reaches in zip(zip(bounds[:-1], bounds[1:]), reaches_of):
            cells = pairs[lo:hi, 0]
            # Per cell the pixel of most weight (argmax: the first, row-major).
            starts = np.concatenate(([0], np.flatnonzero(np.diff(cells)) + 1))
            counts = np.add.reduceat(reaches * weight[lo:hi, None], starts, axis=0)
            best = np.argmax(counts, axis=1)
            per_pair = np.repeat(best, np.diff(np.append(starts, len(cells))))
            keep[lo:hi] = reaches[np.arange(len(cells)), per_pair]
            best_pixel[lo:hi] = (cells // cols * s + dy[per_pair]) * width + (
                cells % cols * s + dx[per_pair]
            )
        return keep, best_pixel

    # First the pixel reaching most goals; then, twice, cells re-choose with the goals no best
    # pixel serves weighing more than all others together (a wall's goal that only its
    # neighbour's pixels reach), the served set kept where it serves more goals.
    goal_count = int(pairs[:, 1].max()) + 1
    weight = np.ones(len(pairs), dtype=np.int64)
    keep, best_pixel = choose(weight)
    for _ in range(2):
        served = np.zeros(goal_count, dtype=bool)
        served[pairs[keep, 1]] = True
        if served[pairs[:, 1]].all():
            break
        weight = np.where(served[pairs[:, 1]], 1, s * s * 64).astype(np.int64)
        again, pixel_again = choose(weight)
        served_again = np.zeros(goal_count, dtype=bool)
        served_again[pairs[again, 1]] = True
        if served_again.sum() <= served.sum():
            break
        keep, best_pixel = again, pixel_again
    if sight and occupied is not None and keep.any():
        kept = np.flatnonzero(keep)
        start = np.stack(np.divmod(best_pixel[kept], width), axis=1)
        seen = _core.segments_clear(np.asarray(occupied, dtype=bool), start, centres[target[kept]])
        keep[kept[~np.asarray(seen, dtype=bool)]] = False
    # A goal no best pixel serves keeps every pair it had.
    served = np.zeros(int(pairs[:, 1].max()) + 1, dtype=bool)
    served[pairs[keep, 1]] = True
    keep |= ~served[pairs[:, 1]]
    return np.ascontiguousarray(pairs[keep], dtype=np.int32)
