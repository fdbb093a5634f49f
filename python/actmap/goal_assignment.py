"""MAPM's line 1 on the waypoint grid: which robot is given which goals (Load-Balance or
Best-Cost over a cost table, or the min-makespan routing of goals, stops and their order)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import makespan
from ._errors import BudgetSpent
from .assignment import Assignment, assign_goals
from .cost_table import cost_table
from .geometry import Geometry
from .makespan import MakespanRoutes, RoutingTiming, route_min_makespan
from .robot_failure import RobotFailure
from .run_clock import RunBudget, StageTimer
from .run_config import MapmConfig, Progress
from .stand_reach import single_stand_reach

__all__ = ["GoalAssignment", "assign_scenario_goals"]


@dataclass(frozen=True)
class GoalAssignment:
    """The goals each robot is given. ``assigned``: robot name -> goal names (report.json's
    ``assignment``); ``agent_goals``: robot name -> (its index in the grid, its goal cells),
    the task of agents/<robot>.pddl. With capabilities (``geo.units``) ``assignment`` is over
    the (goal, capability) units and ``assigned`` lists the goals of a robot's units.
    ``assignment`` is None when the strategy could not run (``failure`` says why: the time
    limit ran out in the cost table) and for a centralized run, whose goals follow from its
    plan; ``routing`` holds the makespan strategy's routes."""

    assignment: Assignment | None
    assigned: dict[str, list[str]]
    agent_goals: dict[str, tuple[int, np.ndarray]] = field(default_factory=dict)
    routing: MakespanRoutes | None = None
    failure: RobotFailure | None = None


def assign_scenario_goals(
    config: MapmConfig,
    geo: Geometry,
    timing: RoutingTiming | None,
    budget: RunBudget,
    progress: Progress,
    timer: StageTimer,
) -> GoalAssignment:
    """Assigns the grid's goals by ``config.strategy`` (``assignment`` lap on ``timer``)."""
    grid, robots, units = geo.grid, geo.robots, geo.units
    routing: MakespanRoutes | None = None
    if budget.spent():  # the run's clock ran out before (the geometry): no work past it
        failure = budget.failure(None, "assignment")
        progress("assignment", failure.text())
        return GoalAssignment(None, {}, failure=failure)
    what = "goals" if units is None else "(goal, capability) units"
    if config.strategy == "makespan":
        progress("assignment", f"min-makespan routing of {what} and stops")
        reach = None
        if timing is not None and makespan.SINGLE_STAND:
            # With capabilities the routing's goals are the units (virtual cells past the
            # grid's), each at its goal's cell.
            virtual = None
            if units is not None:
                virtual = np.concatenate(
                    [np.arange(units.num_cells), np.asarray(grid.goals)[units.goal]]
                )
            reach = [
                single_stand_reach(
                    grid,
                    r,
                    robot,
                    geo.masks[r].navigable,
                    geo.occupancy.occupied,
                    pairs=None if units is None else units.reach[r],
                    goal_cells=virtual,
                )
                for r, robot in enumerate(robots)
            ]
        routing = route_min_makespan(
            grid, timing=timing, units=units, stop=budget.stop, reach=reach
        )
        assignment = routing.assignment
    else:
        progress("assignment", f"{config.strategy.upper()} of {what} over {config.costs} costs")
        feasible = np.flatnonzero(~geo.unfeasible)
        try:
            costs = cost_table(config.costs, grid, geo.goal_names, feasible, budget)
        except BudgetSpent as spent:
            timer.lap("assignment")
            failure = budget.failure(spent.robot, f"{config.costs} cost table")
            progress("assignment", f"robot {spent.robot}: {failure.text()}")
            return GoalAssignment(None, {}, failure=failure)
        if units is not None:
            # A unit costs what its goal costs the robot, if the robot has the capability.
            costs = np.where(units.feasible, costs[:, units.goal], -1)
        assignment = assign_goals(costs, config.strategy)
    timer.lap("assignment")
    names = geo.goal_names
    goal_ids = np.asarray(grid.goals)
    # Goal indices of each robot: its goals, or the goals of its units (each once).
    mine = [
        np.asarray(assignment.goals_of[r], dtype=np.int64)
        if units is None
        else np.unique(units.goal[list(assignment.goals_of[r])])
        for r in range(len(robots))
    ]
    assigned = {robots[r].name: [names[g] for g in mine[r].tolist()] for r in range(len(robots))}
    agent_goals = {
        robot.name: (r, np.unique(goal_ids[mine[r]]).astype(np.int32))
        for r, robot in enumerate(robots)
    }
    return GoalAssignment(assignment, assigned, agent_goals, routing)
