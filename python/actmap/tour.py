"""Post-optimisation of each robot's coverage plan (beyond the paper; on by default).

The per-robot search (lazy GBFS, as LAMA's first iteration) finds a plan fast, but its walk
revisits cells and keeps stops whose goals other stops reach as well. ``improve_plan`` keeps
what the search chose to actuate and re-plans how: redundant stops dropped, the stops' order
improved by 2-opt/Or-opt on cell-graph distances, shortest paths between them (C++:
``cpp/include/actmap/coverage/tour_improvement.hpp``). The result is a plan of the same
single-robot task, never longer than the search's; the merged plan is validated as always.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from ._core import improve_coverage_plan as _improve_coverage_plan
from ._errors import InputError
from .waypoints import RobotCells, WaypointGrid

__all__ = ["OBJECTIVES", "TourImprovement", "improve_named_plan", "improve_plan"]


@dataclass(frozen=True)
class TourImprovement:
    """The improved plan and what changed (stops = cells where the robot actuates)."""

    plan: list[str]
    stops_before: int
    stops_after: int
    length_before: int
    length_after: int
    seconds: float


OBJECTIVES = ("length", "makespan")


def _improve_ids(num_cells: int, edges: np.ndarray, reach: np.ndarray, start: int,
                 steps: Sequence[tuple[int, int, int]], time_limit: float,
                 render: Callable[[int, int, int], str],
                 stops: Sequence[tuple[int, Sequence[int]]] | None = None,
                 objective: str = "length") -> TourImprovement:
    """The native pass on integer ids; ``steps`` are (kind, a, b), kind 0 = navigate;
    ``stops`` an extra candidate (cell, goal cells) in visiting order."""
    if objective not in OBJECTIVES:
        raise InputError(f"improve_plan: objective must be one of {OBJECTIVES}, got {objective!r}")
    kinds, a, b = (np.asarray(column, dtype=np.int32).reshape(-1)
                   for column in (zip(*steps) if steps else ((), (), ())))
    candidate: dict[str, np.ndarray] = {}
    if stops is not None:
        cells = np.asarray([int(c) for c, _ in stops], dtype=np.int32)
        lists = [np.asarray(list(g), dtype=np.int32).reshape(-1) for _, g in stops]
        offsets = np.zeros(len(lists) + 1, dtype=np.int32)
        offsets[1:] = np.cumsum([len(g) for g in lists])
        goals = np.concatenate(lists) if lists else np.zeros(0, dtype=np.int32)
        candidate = {"stop_cells": cells, "stop_goal_offsets": offsets, "stop_goals": goals}
    try:
        out_kinds, out_a, out_b, info = _improve_coverage_plan(
            num_cells, edges, reach, start, kinds, a, b, time_limit, objective=objective,
            **candidate)
    except ValueError as err:  # std::invalid_argument: a plan or candidate not of this graph
        raise InputError(str(err)) from err
    improved = [render(k, x, y)
                for k, x, y in zip(out_kinds.tolist(), out_a.tolist(), out_b.tolist())]
    return TourImprovement(improved, int(info["stops_before"]), int(info["stops_after"]),
                           int(info["length_before"]), int(info["length_after"]),
                           float(info["seconds"]))


def _split(action: object) -> list[str]:
    return str(action).strip().strip("()").lower().split()


def _cell(grid: WaypointGrid, name: str) -> int:
    try:
        return int(grid.cell_of_name(name))  # the naming rule's one parser (C++)
    except InputError as err:
        raise InputError(f"improve_plan: {err}") from None


def improve_plan(grid: WaypointGrid, robot: RobotCells, plan: Sequence[object], *,
                 time_limit: float = 5.0,
                 stops: Sequence[tuple[int, Sequence[int]]] | None = None,
                 objective: str = "length") -> TourImprovement:
    """Improves ``plan`` (IPC action strings of one robot of ``grid``) on its cell graph.

    ``stops``, (standing cell id, goal cell ids) in visiting order, is one more candidate (the
    min-makespan routing's, see ``actmap.makespan``): the result is never worse than it either,
    when it actuates every goal the plan does. ``objective`` "makespan" compares candidates by
    parallel steps (navigations + stops) before length."""
    name = robot.name.lower()
    steps = []
    for action in plan:
        parts = _split(action)
        if len(parts) != 4 or parts[0] not in ("navigate", "actuate") or parts[1] != name:
            raise InputError(f"improve_plan: {action!r} is not a coverage action of '{robot.name}'")
        steps.append((0 if parts[0] == "navigate" else 1, _cell(grid, parts[2]),
                      _cell(grid, parts[3])))
    # Names of the cells the improved plan uses only (a building's robot has ~6,000 actions
    # on a 46,000-cell grid: naming every cell cost 20-30 ms a robot under the GIL).
    names: dict[int, str] = {}

    def name_of(cell: int) -> str:
        text = names.get(cell)
        if text is None:
            text = names[cell] = grid.waypoint_name(cell)
        return text

    verbs = ("navigate", "actuate")
    return _improve_ids(grid.cell_rows * grid.cell_cols, robot.edges, robot.reach, robot.start,
                        steps, time_limit,
                        lambda k, x, y: f"({verbs[k]} {name} {name_of(x)} {name_of(y)})",
                        stops, objective)


def improve_named_plan(
    robot: str,
    start: str,
    connected: Iterable[tuple[str, str]],
    reachable: Iterable[tuple[str, str]],
    plan: Sequence[object],
    *,
    verbs: tuple[str, str] = ("navigate", "actuate"),
    time_limit: float = 5.0,
) -> TourImprovement:
    """The same pass for any coverage-like task given by waypoint names: ``connected`` pairs,
    ``reachable`` (standing, goal) pairs and a plan of ``(navigate robot from to)`` /
    ``(actuate robot at goal)`` actions (``verbs`` renames them, e.g. the authors'
    ``look-at-point``). The pass routes on an undirected graph: when some connection is one-way
    the plan is returned unchanged."""
    ids: dict[str, int] = {}

    def id_of(name: str) -> int:
        return ids.setdefault(name.lower(), len(ids))

    start_id = id_of(start)
    directed = {(id_of(a), id_of(b)) for a, b in connected}
    if any((b, a) not in directed for a, b in directed):
        n = len(plan)
        return TourImprovement([str(a) for a in plan], 0, 0, n, n, 0.0)
    edges = np.array(sorted((a, b) for a, b in directed if a < b), dtype=np.int32).reshape(-1, 2)
    reach = np.array(sorted({(id_of(a), id_of(b)) for a, b in reachable}),
                     dtype=np.int32).reshape(-1, 2)
    robot_l = robot.lower()
    verb_of = {verbs[0].lower(): 0, verbs[1].lower(): 1}
    steps = []
    for action in plan:
        parts = _split(action)
        if len(parts) != 4 or parts[0] not in verb_of or parts[1] != robot_l:
            raise InputError(f"improve_named_plan: {action!r} is not an action of '{robot}'")
        steps.append((verb_of[parts[0]], id_of(parts[2]), id_of(parts[3])))
    names = list(ids)
    return _improve_ids(len(names), edges, reach, start_id, steps, time_limit,
                        lambda k, x, y: f"({verbs[k]} {robot_l} {names[x]} {names[y]})")
