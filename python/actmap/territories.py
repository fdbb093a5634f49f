"""Territories: how contiguous each robot's share of the floor is (report.json's
``territories`` and ``interleave``).

A goal belongs to the robot that first actuates it: the earliest actuation in the timed
schedule (ties: the robot listed first), or, without a schedule, the first robot the goal is
assigned to. Two goals are neighbours when their waypoint cells are 8-neighbours on the grid.
Per robot, ``fragments`` counts the connected patches of its goals under that relation (1: one
territory); the run's ``interleave`` is the share of neighbouring goal pairs whose goals belong
to different robots (0: every boundary between robots is a clean line; None: no pair of
neighbouring goals belongs to robots at all). A supervisor reads them as "does each cleaner
keep to its own floor"; interleaving also costs travel and waits.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["Territories", "first_owners", "neighbour_pairs", "territories"]

# The four half-neighbourhoods of 8-connectivity: right, down, down-right, down-left; every
# neighbouring pair of cells is counted once.
_HALF = ((0, 1), (1, 0), (1, 1), (1, -1))


def neighbour_pairs(cell_shape: tuple[int, int], cells: np.ndarray) -> np.ndarray:
    """(k, 2) int32 index pairs (i, j), i != j, of the entries of ``cells`` (cell ids,
    row-major on a grid of ``cell_shape`` cells) that are neighbours in this module's sense
    (8-neighbours), each pair once: what the min-makespan routing's territory pass
    (``actmap.makespan``) reads."""
    rows, cols = cell_shape
    cells = np.asarray(cells, dtype=np.int64)
    where = np.full(rows * cols, -1, dtype=np.int64)
    where[cells] = np.arange(len(cells))
    grid = where.reshape(rows, cols)
    out = []
    for dr, dc in _HALF:
        j0, j1 = max(0, -dc), cols - max(0, dc)
        a = grid[: rows - dr, j0:j1]
        b = grid[dr:, j0 + dc : j1 + dc]
        both = (a >= 0) & (b >= 0)
        out.append(np.stack([a[both], b[both]], axis=1))
    return np.concatenate(out).astype(np.int32) if out else np.zeros((0, 2), dtype=np.int32)


@dataclass(frozen=True)
class Territories:
    """Per robot (scenario order) its goals and fragments; the run's interleave."""

    robots: dict[str, tuple[int, int]]
    interleave: float | None

    def to_json(self) -> dict[str, Any]:
        return {name: {"goals": g, "fragments": f} for name, (g, f) in self.robots.items()}


def first_owners(
    robots: Sequence[str],
    schedule: Any,
    assigned: Mapping[str, Sequence[str]],
    goal_name: Mapping[int, str],
) -> dict[str, str]:
    """Goal name -> the robot that first actuates it (module docstring). ``schedule`` is an
    :class:`actmap.schedule.Schedule` (used when ``ok``), ``goal_name`` names its goal cells."""
    owners: dict[str, str] = {}
    if schedule is not None and schedule.ok:
        first: dict[str, tuple[float, int]] = {}
        for rank, robot in enumerate(robots):
            for seg in schedule.robots.get(robot, ()):
                if seg.kind != "actuate":
                    continue
                for cell in seg.goals:
                    name = goal_name.get(int(cell))
                    if name is None:
                        continue
                    key = (float(seg.t0), rank)
                    if name not in first or key < first[name]:
                        first[name] = key
        return {name: robots[rank] for name, (_, rank) in first.items()}
    for robot in robots:
        for name in assigned.get(robot, ()):
            owners.setdefault(name, robot)
    return owners


def territories(
    cell_shape: tuple[int, int],
    goal_cells: Sequence[int],
    goal_names: Sequence[str],
    robots: Sequence[str],
    owners: Mapping[str, str],
) -> Territories:
    """The territories of ``owners`` (goal name -> robot) over goals at ``goal_cells`` (cell
    ids, row-major on a grid of ``cell_shape`` cells), in the order of ``goal_names``."""
    # scipy.ndimage when a report is made, not when the package is imported (0.2 s).
    from scipy import ndimage

    rows, cols = cell_shape
    index = {name: r for r, name in enumerate(robots)}
    owner = np.full(rows * cols, -1, dtype=np.int64)
    for cell, name in zip(goal_cells, goal_names):
        robot = owners.get(name)
        if robot is not None and robot in index:
            owner[int(cell)] = index[robot]
    grid = owner.reshape(rows, cols)
    eight = np.ones((3, 3), dtype=bool)
    per_robot: dict[str, tuple[int, int]] = {}
    for r, robot in enumerate(robots):
        mine = grid == r
        count = int(mine.sum())
        per_robot[robot] = (count, int(ndimage.label(mine, structure=eight)[1]) if count else 0)
    pairs = different = 0
    for dr, dc in _HALF:
        # Cell (i, j) and its neighbour (i + dr, j + dc), over every i, j where both exist.
        j0, j1 = max(0, -dc), cols - max(0, dc)
        a = grid[: rows - dr, j0:j1]
        b = grid[dr:, j0 + dc : j1 + dc]
        both = (a >= 0) & (b >= 0)
        pairs += int(both.sum())
        different += int((both & (a != b)).sum())
    return Territories(per_robot, different / pairs if pairs else None)
