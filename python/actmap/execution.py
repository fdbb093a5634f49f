"""The execution stage: each robot's route in the map frame from its validated plan (its
actions on cell ids, unchanged), then the timed, collision-free schedule of the team."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from . import planning
from .coverage_plan import CoveragePlan
from .geometry import Geometry
from .routes import Route, plan_route
from .schedule import Schedule, schedule_team

__all__ = ["Execution", "plan_execution", "no_execution"]


@dataclass(frozen=True)
class Execution:
    """The routes (one per robot, grid order; empty without a plan to time), the schedule (its
    ``ok`` and ``reason`` say whether a collision-free one was found), the stage's own wall
    time and the moves of the schedule repair that made it (``actmap.wait_repair``)."""

    routes: list[Route]
    schedule: Schedule
    seconds: float = field(default=0.0, compare=False)
    # The schedule repair's kept moves (actmap.wait_repair, report.json schedule_repairs).
    repairs: tuple[dict[str, Any], ...] = ()


def no_execution(reason: str) -> Execution:
    """The execution of a run that has nothing to time (``reason`` says why)."""
    return Execution([], Schedule(False, reason))


def plan_execution(
    geo: Geometry,
    plans: Mapping[str, CoveragePlan],
    stop: planning.StopToken | None = None,
    *,
    polish_orders: int = 4,
    first_order: Sequence[int] = (),
    fixed: Callable[[list[Route]], Sequence[Any]] | None = None,
) -> Execution:
    """Each robot's route from its plan (an empty one when it has none), then their timed
    collision-free schedule; ``stop`` ends the work between routes and inside the schedule.
    ``polish_orders`` and ``first_order`` go to the schedule planner (``build_schedule``), and
    per route the (route, timed path) or None that ``fixed(routes)`` gives: the route replaces
    the robot's, the timed path is its ``fixed`` reservation."""
    t = time.perf_counter()
    empty = CoveragePlan.empty(geo.grid)
    routes = []
    for robot, masks in zip(geo.robots, geo.masks):
        if stop is not None and stop.stopped:
            return Execution([], Schedule(False, "stopped on request"), time.perf_counter() - t)
        routes.append(
            plan_route(
                geo.grid,
                robot,
                masks.navigable,
                plans.get(robot.name, empty),
                geo.occupancy.occupied,
            )
        )
    # The kept timed paths, with their routes (the stands they actuate from).
    kept = list(fixed(routes)) if fixed is not None else []
    for r, k in enumerate(kept):
        if k is not None:
            routes[r] = k[0]
    timed = schedule_team(
        geo.occupancy,
        routes,
        [m.navigable for m in geo.masks],
        geo.robots,
        connectivity=geo.connectivity,
        stop=stop,
        polish_orders=polish_orders,
        first_order=first_order,
        fixed=[None if k is None else k[1] for k in kept],
    )
    return Execution(routes, timed, time.perf_counter() - t)
