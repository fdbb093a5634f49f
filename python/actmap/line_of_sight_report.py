"""What line of sight changed in a run, against the same team with the paper's disk reach."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .geometry import Geometry
from .waypoints import waypoint_grid_of_robots

__all__ = ["LineOfSightReport", "line_of_sight_report"]


@dataclass(frozen=True)
class LineOfSightReport:
    """report.json's ``line_of_sight``:

    - ``robots``: the robots whose reach stops at walls;
    - ``hidden_goals``: per such robot, the goals its disk reaches but its line of sight does
      not (drawn as hollow squares in map.png);
    - ``unfeasible``: goals no robot reaches any more that some robot's disk reached;
    - ``handed_over``: hidden goals some other robot now covers, goal -> robot.
    """

    robots: list[str]
    hidden_goals: dict[str, list[str]]
    unfeasible: list[str]
    handed_over: dict[str, str]

    def to_json(self) -> dict[str, Any]:
        return {
            "robots": self.robots,
            "hidden_goals": self.hidden_goals,
            "unfeasible": self.unfeasible,
            "handed_over": self.handed_over,
        }


def line_of_sight_report(
    geo: Geometry, waypoint_spacing: int, assigned: dict[str, list[str]]
) -> LineOfSightReport | None:
    """The report of a team with line-of-sight robots (None without any): their disk-reach
    twins' grid is built again to compare."""
    seeing = [i for i, r in enumerate(geo.robots) if r.line_of_sight]
    if not seeing:
        return None
    goal_names = geo.goal_names
    disk_models = [replace(geo.robots[i], line_of_sight=False) for i in seeing]
    disk_grid = waypoint_grid_of_robots(
        geo.occupancy.occupied,
        disk_models,
        waypoint_spacing,
        connectivity=geo.connectivity,
        keepout=geo.areas.keepout if geo.areas else None,
        goal_area=geo.goal_area,
    ).grid
    disk_feasible = ~geo.unfeasible
    hidden: dict[str, list[str]] = {}
    for k, i in enumerate(seeing):
        reached = np.asarray(disk_grid.robots[k].feasible, dtype=bool)
        lost = reached & ~np.asarray(geo.grid.robots[i].feasible, dtype=bool)
        disk_feasible |= reached
        hidden[geo.robots[i].name] = [goal_names[g] for g in np.flatnonzero(lost)]
    unfeasible = geo.unfeasible & disk_feasible
    owner = {goal: robot for robot, goals in assigned.items() for goal in goals}
    handed = {
        goal: owner[goal]
        for name, goals in hidden.items()
        for goal in goals
        if goal in owner and owner[goal] != name
    }
    return LineOfSightReport(
        [geo.robots[i].name for i in seeing],
        hidden,
        [goal_names[g] for g in np.flatnonzero(unfeasible)],
        dict(sorted(handed.items())),
    )
