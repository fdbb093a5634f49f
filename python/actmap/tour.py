"""Post-optimisation of each robot's coverage plan (beyond the paper; on by default).

The per-robot search (lazy GBFS, as LAMA's first iteration) finds a plan fast, but its walk
revisits cells and keeps stops whose goals other stops reach as well. ``improve_plan`` keeps
what the search chose to actuate and re-plans how: redundant stops dropped, the stops' order
improved by 2-opt/Or-opt on cell-graph distances, shortest paths between them (C++:
``cpp/include/actmap/coverage/tour_improvement.hpp``). The result is a plan of the same
single-robot task, never longer than the search's; the merged plan is validated as always.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from . import _core
from ._errors import InputError
from .waypoints import RobotCells, WaypointGrid

__all__ = ["TourImprovement", "improve_plan"]


@dataclass(frozen=True)
class TourImprovement:
    """The improved plan and what changed (stops = cells where the robot actuates)."""

    plan: list[str]
    stops_before: int
    stops_after: int
    length_before: int
    length_after: int
    seconds: float


def _cell(grid: WaypointGrid, name: str) -> int:
    try:
        prefix, i, j = name.split("_")
        if prefix != "wp":
            raise ValueError(name)
        return int(i) * grid.cell_cols + int(j)
    except ValueError as err:
        raise InputError(f"improve_plan: {name!r} is not a waypoint name wp_<row>_<col>") from err


def improve_plan(grid: WaypointGrid, robot: RobotCells, plan: Sequence[str], *,
                 time_limit: float = 5.0) -> TourImprovement:
    """Improves ``plan`` (IPC action strings of one robot of ``grid``) on its cell graph."""
    n = len(plan)
    kinds = np.empty(n, dtype=np.int32)
    a = np.empty(n, dtype=np.int32)
    b = np.empty(n, dtype=np.int32)
    name = robot.name.lower()
    for k, action in enumerate(plan):
        parts = action.strip("()").split()
        if len(parts) != 4 or parts[0] not in ("navigate", "actuate") or parts[1] != name:
            raise InputError(f"improve_plan: {action!r} is not a coverage action of '{robot.name}'")
        kinds[k] = 0 if parts[0] == "navigate" else 1
        a[k], b[k] = _cell(grid, parts[2]), _cell(grid, parts[3])
    out_kinds, out_a, out_b, info = _core.improve_coverage_plan(
        grid.cell_rows * grid.cell_cols, robot.edges, robot.reach, robot.start, kinds, a, b,
        time_limit)
    verbs = ("navigate", "actuate")
    names = [grid.waypoint_name(int(c)) for c in range(grid.cell_rows * grid.cell_cols)]
    improved = [f"({verbs[k]} {robot.name.lower()} {names[x]} {names[y]})"
                for k, x, y in zip(out_kinds.tolist(), out_a.tolist(), out_b.tolist())]
    return TourImprovement(improved, int(info["stops_before"]), int(info["stops_after"]),
                           int(info["length_before"]), int(info["length_after"]),
                           float(info["seconds"]))
