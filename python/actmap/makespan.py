"""The ``makespan`` strategy: goals, stops and their order chosen to finish the coverage soonest.

LB balances goal counts and BC ignores balance; neither looks at what a robot's plan costs in
parallel steps. Here the assignment comes from a min-max covering-tour search over every robot's
cell graph at once (C++: ``cpp/include/actmap/coverage/makespan_routing.hpp``): per robot an
ordered list of stops, each with the goals it actuates. MAPM then goes on as for LB and BC: each
robot's task holds the goals of its stops, the native planner plans it, and the stop
re-ordering (``actmap.tour``) gets the routing's stops as one more candidate, compared by
parallel steps, so a robot's final plan is never worse than the routing's route (nor than what
the search and the greedy set cover give). The merged plan is validated and parallelised as
always; its makespan is the largest robot's navigations + stops.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import _core
from ._errors import InputError
from .assignment import Assignment
from .waypoints import WaypointGrid

__all__ = ["MakespanRoutes", "RobotStops", "route_min_makespan", "routing_budget"]


@dataclass(frozen=True)
class RobotStops:
    """One robot's route: ``stops[i] = (cell id, goal cell ids actuated there)`` in order."""

    stops: tuple[tuple[int, tuple[int, ...]], ...]
    navigations: int

    @property
    def steps(self) -> int:
        """Parallel steps of the route's plan: navigations + stops."""
        return self.navigations + len(self.stops)


@dataclass(frozen=True)
class MakespanRoutes:
    """The routing's outcome: one route per robot, the assignment it implies, statistics."""

    routes: tuple[RobotStops, ...]
    assignment: Assignment
    stats: dict[str, Any] = field(default_factory=dict)

    @property
    def makespan(self) -> int:
        return max((r.steps for r in self.routes), default=0)


def routing_budget(grid: WaypointGrid) -> tuple[float, int]:
    """(wall seconds, iterations) for the routing of ``grid``, scaled to the instance.

    The search stops on its iteration limit (deterministic) long before the seconds cap on the
    shipped scenarios; the cap keeps huge maps bounded. Both grow with goals x robots, the size of
    a re-cover move's candidate set, so that small problems stay fast (the strategy has to run
    within a few times LB's wall time)."""
    feasible = int((~np.asarray(grid.unfeasible, dtype=bool)).sum())
    size = feasible * max(1, len(grid.robots))
    seconds = min(60.0, 2.0 + size * 2e-3)
    iterations = int(min(40000, max(1000, size * 3 // 2)))
    return seconds, iterations


def route_min_makespan(
    grid: WaypointGrid,
    *,
    time_limit: float | None = None,
    max_iterations: int | None = None,
    stall_iterations: int | None = None,
    target_makespan: int = 0,
    seed: int = 1,
) -> MakespanRoutes:
    """Min-makespan routes over ``grid``'s robots covering every feasible goal.

    ``target_makespan`` (e.g. a proven lower bound, ``actmap.bounds``) stops the search once
    reached. Limits default to :func:`routing_budget`.
    """
    auto_seconds, auto_iterations = routing_budget(grid)
    seconds = auto_seconds if time_limit is None else float(time_limit)
    iterations = auto_iterations if max_iterations is None else int(max_iterations)
    stall = max(500, iterations // 2) if stall_iterations is None else int(stall_iterations)
    if not seconds >= 0 or iterations < 0 or stall < 0:
        raise InputError("route_min_makespan: limits must be >= 0")
    goal_cells = np.asarray(grid.goals, dtype=np.int32)
    unfeasible = np.asarray(grid.unfeasible, dtype=bool)
    robots = list(grid.robots)
    try:
        raw, stats = _core.route_min_makespan(
            grid.cell_rows * grid.cell_cols, [r.edges for r in robots],
            [r.reach for r in robots], [int(r.start) for r in robots], goal_cells[~unfeasible],
            seconds, iterations, stall, int(target_makespan), int(seed))
    except ValueError as err:  # std::invalid_argument from the native routing
        raise InputError(str(err)) from err
    index_of = {int(c): g for g, c in enumerate(goal_cells.tolist())}
    routes = []
    robot_of = np.full(len(goal_cells), -1, dtype=np.int64)
    for r, (cells, offsets, goals, navigations) in enumerate(raw):
        stops = []
        for i, cell in enumerate(cells.tolist()):
            mine = tuple(int(g) for g in goals[offsets[i]:offsets[i + 1]].tolist())
            for g in mine:
                robot_of[index_of[g]] = r
            stops.append((int(cell), mine))
        routes.append(RobotStops(tuple(stops), int(navigations)))
    goals_of = tuple(tuple(int(g) for g in np.flatnonzero(robot_of == r))
                     for r in range(len(robots)))
    assignment = Assignment("makespan", robot_of, goals_of,
                            tuple(int(g) for g in np.flatnonzero(unfeasible)))
    return MakespanRoutes(tuple(routes), assignment, dict(stats))
