"""Post-optimisation of each robot's coverage plan (beyond the paper; on by default).

The per-robot search (lazy GBFS, as LAMA's first iteration) finds a plan fast, but its walk
revisits cells and keeps stops whose goals other stops reach as well. ``improve_plan`` keeps
what the search chose to actuate and re-plans how: redundant stops dropped, the stops' order
improved by 2-opt/Or-opt on cell-graph distances, shortest paths between them (C++:
``cpp/include/actmap/coverage/tour_improvement.hpp``). The result is a plan of the same
single-robot task, never longer than the search's; the merged plan is validated as always.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._core import improve_coverage_plan as _improve_coverage_plan
from ._errors import InputError
from .coverage_plan import CoveragePlan
from .planning import StopToken, checked_stop
from .validation.plan import as_plan_steps
from .waypoints import RobotCells, WaypointGrid

__all__ = ["OBJECTIVES", "TourImprovement", "improve_named_plan", "improve_plan"]


@dataclass(frozen=True)
class TourImprovement:
    """The improved plan and what changed (stops = cells where the robot actuates). ``plan``
    has the form of the plan given: a :class:`~actmap.coverage_plan.CoveragePlan`, or IPC
    action strings."""

    plan: Any
    stops_before: int
    stops_after: int
    length_before: int
    length_after: int
    seconds: float


OBJECTIVES = ("length", "makespan")


def _improve_ids(
    num_cells: int,
    edges: np.ndarray,
    reach: np.ndarray,
    start: int,
    kinds: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    time_limit: float,
    stops: Sequence[tuple[int, Sequence[int]]] | None = None,
    objective: str = "length",
    stop: StopToken | None = None,
    keep_candidate: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict]:
    """The native pass on integer ids: a plan of steps (kinds[i], a[i], b[i]), kind 0 =
    navigate; ``stops`` an extra candidate (cell, goal cells) in visiting order. Returns the
    improved step arrays and the pass's counters. Ctrl-C (main thread) and ``stop`` end it
    within milliseconds with the best plan so far."""
    if objective not in OBJECTIVES:
        raise InputError(f"improve_plan: objective must be one of {OBJECTIVES}, got {objective!r}")
    candidate: dict[str, np.ndarray] = {}
    if stops is not None:
        cells = np.asarray([int(c) for c, _ in stops], dtype=np.int32)
        lists = [np.asarray(list(g), dtype=np.int32).reshape(-1) for _, g in stops]
        offsets = np.zeros(len(lists) + 1, dtype=np.int32)
        offsets[1:] = np.cumsum([len(g) for g in lists])
        goals = np.concatenate(lists) if lists else np.zeros(0, dtype=np.int32)
        candidate = {"stop_cells": cells, "stop_goal_offsets": offsets, "stop_goals": goals}
    try:
        return _improve_coverage_plan(
            num_cells,
            edges,
            reach,
            start,
            kinds,
            a,
            b,
            time_limit,
            objective=objective,
            stop=checked_stop(stop),
            keep_candidate=keep_candidate,
            **candidate,
        )
    except ValueError as err:  # std::invalid_argument: a plan or candidate not of this graph
        raise InputError(str(err)) from err


def _improvement(plan: Any, info: dict) -> TourImprovement:
    return TourImprovement(
        plan,
        int(info["stops_before"]),
        int(info["stops_after"]),
        int(info["length_before"]),
        int(info["length_after"]),
        float(info["seconds"]),
    )


def improve_plan(
    grid: WaypointGrid,
    robot: RobotCells,
    plan: CoveragePlan | Sequence[object],
    *,
    time_limit: float = 5.0,
    stops: Sequence[tuple[int, Sequence[int]]] | None = None,
    objective: str = "length",
    stop: StopToken | None = None,
    keep_candidate: bool = False,
) -> TourImprovement:
    """Improves ``plan``, one robot's plan of ``grid`` (a
    :class:`~actmap.coverage_plan.CoveragePlan`, or its IPC action strings: then read once and
    the improved plan given back as strings), on the robot's cell graph.

    ``stops``, (standing cell id, goal cell ids) in visiting order, is one more candidate (the
    min-makespan routing's, see ``actmap.makespan``): the result is never worse than it either,
    when it actuates every goal the plan does. ``objective`` "makespan" compares candidates by
    parallel steps (navigations + stops) before length. ``keep_candidate`` returns ``stops`` as
    they are (their goals and order), routed along shortest paths, when they actuate every goal
    the plan does: for stops chosen under a cost model this pass does not know (the routing's
    seconds and stands, ``actmap.stand_reach``). Ctrl-C (in the main thread) and the
    :class:`~actmap.planning.StopToken` ``stop`` (from any thread) end the pass within
    milliseconds; it then returns the best complete plan found so far (``plan`` itself when
    none), still a plan of the same task."""
    index = [k for k, r in enumerate(grid.robots) if r.name == robot.name]
    as_text = not isinstance(plan, CoveragePlan)
    if as_text:
        try:
            plan = CoveragePlan.from_actions(grid, plan)
        except InputError as err:
            raise InputError(f"improve_plan: {err}") from None
    if plan.grid is not grid:
        raise InputError("improve_plan: the plan is a CoveragePlan of another waypoint grid")
    if not index or len(plan) and not bool(np.all(plan.robots == index[0])):
        raise InputError(f"improve_plan: the plan holds actions that are not of '{robot.name}'")
    kinds, a, b, info = _improve_ids(
        grid.cell_rows * grid.cell_cols,
        robot.edges,
        robot.reach,
        robot.start,
        plan.kinds,
        plan.a,
        plan.b,
        time_limit,
        stops,
        objective,
        stop,
        keep_candidate=keep_candidate,
    )
    better = CoveragePlan.of_robot(grid, index[0], kinds, a, b)
    return _improvement(better.lines() if as_text else better, info)


def improve_named_plan(
    robot: str,
    start: str,
    connected: Iterable[tuple[str, str]],
    reachable: Iterable[tuple[str, str]],
    plan: Sequence[object],
    *,
    verbs: tuple[str, str] = ("navigate", "actuate"),
    time_limit: float = 5.0,
    stop: StopToken | None = None,
) -> TourImprovement:
    """The same pass for any coverage-like task given by waypoint names: ``connected`` pairs,
    ``reachable`` (standing, goal) pairs and a plan of ``(navigate robot from to)`` /
    ``(actuate robot at goal)`` actions (``verbs`` renames them, e.g. the authors'
    ``look-at-point``). The pass routes on an undirected graph: when some connection is one-way
    the plan is returned unchanged. ``stop`` as for :func:`improve_plan`."""
    ids: dict[str, int] = {}

    def id_of(name: str) -> int:
        return ids.setdefault(name.lower(), len(ids))

    start_id = id_of(start)
    directed = {(id_of(a), id_of(b)) for a, b in connected}
    if any((b, a) not in directed for a, b in directed):
        n = len(plan)
        return TourImprovement([str(a) for a in plan], 0, 0, n, n, 0.0)
    edges = np.array(sorted((a, b) for a, b in directed if a < b), dtype=np.int32).reshape(-1, 2)
    reach = np.array(sorted({(id_of(a), id_of(b)) for a, b in reachable}), dtype=np.int32).reshape(
        -1, 2
    )
    robot_l = robot.lower()
    verb_of = {verbs[0].lower(): 0, verbs[1].lower(): 1}
    steps = []
    # The plan comes as names (a task read from PDDL): read by the validator's plan reader.
    for action, step in zip(plan, as_plan_steps(list(plan))):
        if len(step.args) != 3 or step.name not in verb_of or step.args[0] != robot_l:
            raise InputError(f"improve_named_plan: {action!r} is not an action of '{robot}'")
        steps.append((verb_of[step.name], id_of(step.args[1]), id_of(step.args[2])))
    names = list(ids)
    kinds, a, b = (
        np.asarray(column, dtype=np.int32).reshape(-1)
        for column in (zip(*steps) if steps else ((), (), ()))
    )
    kinds, a, b, info = _improve_ids(
        len(names), edges, reach, start_id, kinds, a, b, time_limit, stop=stop
    )
    return _improvement(
        [
            f"({verbs[k]} {robot_l} {names[x]} {names[y]})"
            for k, x, y in zip(kinds.tolist(), a.tolist(), b.tolist())
        ],
        info,
    )
