"""The run's report: a dataclass holding every stage's result, the source of truth, and its
serialisation, report.json (the keys and their order are a contract with outside readers)."""

from __future__ import annotations

import platform
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from ._core import __version__
from .actuation import RobotModel
from .bounds import Bounds
from .execution import Execution
from .geometry import Geometry
from .goal_assignment import GoalAssignment
from .line_of_sight_report import LineOfSightReport
from .makespan import MakespanRoutes
from .plan_validation import Validation
from .robot_failure import RobotFailure
from .robot_plans import RobotPlans, SearchReport
from .routes import covered_area_m2, waypoints_xy
from .run_config import MapmConfig
from .scenario import Scenario
from .schedule import Schedule
from .territories import Territories, first_owners, territories
from .zone_report import ZoneReport, unfeasible_units, zone_report

__all__ = ["TIMES_INCLUDE", "RunReport", "build_report", "versions"]

# What report.json's times measure (written next to them, so that a figure is never read as
# more or less than it is).
TIMES_INCLUDE = {
    "total": "wall clock of plan_scenario from its call: reading the scenario and map, every "
    "stage below, and writing the output folder (all files but report.json itself, and "
    "the final move into place); no interpreter start",
    "write": "writing the output folder's files (all but report.json); for the PDDL files, "
    "only the wait for the thread that writes them during the run (pddl_write)",
    "pddl_write": "writing problem.pddl and agents/: the writer thread's own wall time, beside "
    "the stages from task generation on (overlapping them, not one of the laps)",
    "stages": "map_load, actuation_maps, waypoint_grid, task_generation (the validator's model "
    "and each robot's grounded task, built from the grid without text), assignment, "
    "planning (search), improvement, merge, validation, parallelisation, "
    "waiting_for_schedule, waiting_for_bounds: wall clock of each, disjoint laps of "
    "the total; actuation_maps and waypoint_grid are one native stage (each robot's "
    "map, then its cells, per thread), whose wall clock is split between them in "
    "proportion to the robots' summed times of the two steps",
    "schedule": "routes and the timed schedule (routes + SIPP + segments), its own wall time: "
    "it starts once the robots' plans are merged and runs beside validation and "
    "parallelisation, overlapping them (waiting_for_schedule is the lap after them; "
    "a centralized run times it as a lap instead)",
    "bounds": "the lower bounds' own wall time: computed in a thread beside the stages, so it "
    "overlaps them and is not one of the laps",
}

_NO_METRICS = dict.fromkeys(
    ("eta_s", "distance_m", "wait_s", "finish_s", "dwell_s", "drive_s", "clearance_min_m")
)


@dataclass(frozen=True)
class RunReport:
    """What a run found, from every stage. ``to_json`` is report.json; ``times`` (wall seconds
    per stage, see ``TIMES_INCLUDE``) is completed when the folder is written."""

    name: str
    valid: bool
    reason: str
    plan_length: int
    makespan: int
    bounds: Bounds
    goals: int
    waypoints: dict[str, list[int]]
    waypoints_xy: dict[str, list[float]]
    area_m2: float
    unfeasible_goals: list[str]
    assignment: dict[str, list[str]]
    times: dict[str, float]
    config: MapmConfig
    scenario: str
    map: str
    waypoint_spacing: int
    robot_models: list[RobotModel]
    searches: dict[str, SearchReport]
    failures: list[RobotFailure]
    routing: MakespanRoutes | None
    versions: dict[str, str]
    schedule: Schedule
    line_of_sight: LineOfSightReport | None
    schedule_repairs: tuple[dict[str, Any], ...] = ()
    zones: dict[str, ZoneReport] | None = None  # None: the scenario has no zones
    territories: Territories | None = None
    # (goal, capability) units nobody can serve (actmap.capabilities); None: no capabilities
    unfeasible_units: list[dict[str, str]] | None = None
    # False when the run's time limit stopped the geometry before the robots' maps: which goals
    # no robot can achieve is then not known (unfeasible_goals is empty for that reason)
    feasibility_known: bool = True

    @property
    def gap(self) -> float | None:
        """makespan / the proven bound (None without a valid plan)."""
        if not self.valid:
            return None
        return float(self.makespan) / self.bounds.makespan if self.bounds.makespan > 0 else 1.0

    @property
    def makespan_s(self) -> float | None:
        return self.schedule.makespan_s if self.schedule.ok else None

    def to_json(self) -> dict[str, Any]:
        """report.json's content."""
        out: dict[str, Any] = {
            "name": self.name,
            "valid": self.valid,
            "reason": self.reason,
            "plan_length": self.plan_length,
            "makespan": self.makespan,
            # A proven lower bound on every valid plan of problem.pddl (actmap.bounds), and how
            # far this plan is from it.
            "bounds": self.bounds.report(),
            "gap": self.gap,
            "goals": self.goals,
            "waypoints": self.waypoints,
            "waypoints_xy": self.waypoints_xy,
            "area_m2": self.area_m2,
            "unfeasible_goals": self.unfeasible_goals,
            **({} if self.feasibility_known else {"feasibility_known": False}),
            "assignment": self.assignment,
            "times": self.times,
            "config": asdict(self.config)
            | {
                "scenario": self.scenario,
                "map": self.map,
                "waypoint_spacing": self.waypoint_spacing,
                "robots": [_robot_config(r) for r in self.robot_models],
            },
            "robots": self._robots(),
            "failures": [f.to_json() for f in self.failures],
            "routing": self.routing.report() if self.routing is not None else None,
            "versions": self.versions,
            "schedule_ok": self.schedule.ok,
            "schedule_reason": self.schedule.reason,
            "makespan_s": self.makespan_s,
            "schedule_priority": self.schedule.priority,
            "schedule_repairs": list(self.schedule_repairs),
            "gap_s": self.bounds.gap_s(self.makespan_s),
            # Who keeps to which floor (actmap.territories): per robot its goals and their
            # connected patches, and the share of neighbouring goals of different robots.
            "territories": self.territories.to_json() if self.territories else {},
            "interleave": self.territories.interleave if self.territories else None,
        }
        if self.line_of_sight is not None:
            out["line_of_sight"] = self.line_of_sight.to_json()
        if self.zones is not None:
            out["zones"] = {name: zone.to_json() for name, zone in self.zones.items()}
        if self.unfeasible_units is not None:
            out["unfeasible_units"] = self.unfeasible_units
        out["times_include"] = TIMES_INCLUDE
        return out

    def _robots(self) -> dict[str, dict[str, Any]]:
        """Per robot (and ``centralized``): its search, then its schedule's metrics (null
        without a schedule)."""
        robots = {name: search.to_json() for name, search in self.searches.items()}
        metrics = self.schedule.robot_metrics() if self.schedule.ok else {}
        for robot in self.robot_models:
            robots.setdefault(robot.name, {}).update(metrics.get(robot.name, _NO_METRICS))
        return robots


def _robot_config(robot: RobotModel) -> dict[str, Any]:
    """A robot in report.json's ``config.robots``: its geometry in pixels, keys in the order
    they always had; line_of_sight only where set, so that reports of disk-only teams stay as
    they were (the timing is the scenario's, reported by the schedule)."""
    out: dict[str, Any] = {
        "name": robot.name,
        "radius": robot.radius,
        "actuation_radius": robot.effective_actuation_radius,
        "start": list(robot.start),
    }
    if robot.line_of_sight:
        out["line_of_sight"] = True
    return out


def versions() -> dict[str, str]:
    """The versions a run was made with."""
    return {
        "actmap": __version__,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "platform": platform.platform(),
    }


def build_report(
    scenario: Scenario,
    config: MapmConfig,
    geo: Geometry,
    goals: GoalAssignment,
    plans: RobotPlans,
    verdict: Validation,
    execution: Execution,
    bounds: Bounds,
    times: dict[str, float],
    line_of_sight: LineOfSightReport | None,
) -> RunReport:
    """The report of a run from its stages' results."""
    names = geo.goal_names
    unfeasible = geo.unfeasible
    robot_names = [r.name for r in geo.robots]
    goal_cells = [int(c) for c in geo.grid.goals]
    owners = first_owners(
        robot_names, execution.schedule, goals.assigned, dict(zip(goal_cells, names))
    )
    return RunReport(
        name=scenario.name,
        valid=verdict.valid,
        reason=verdict.reason,
        plan_length=len(plans.merged) if verdict.valid else 0,
        makespan=verdict.parallel_plan.makespan if verdict.parallel_plan else 0,
        bounds=bounds,
        goals=int((~unfeasible).sum()),
        waypoints={n: [int(v) for v in p] for n, p in zip(names, geo.grid.goal_pixels)},
        waypoints_xy=waypoints_xy(geo.occupancy, names, geo.grid.goal_pixels),
        area_m2=covered_area_m2(geo.grid, geo.occupancy, execution.routes),
        unfeasible_goals=[names[g] for g in np.flatnonzero(unfeasible)],
        assignment=goals.assigned,
        times=times,
        config=config,
        scenario=str(scenario.source or scenario.name),
        map=str(scenario.map_path),
        waypoint_spacing=scenario.waypoint_spacing,
        robot_models=geo.robots,
        searches=plans.searches,
        failures=plans.failures,
        routing=goals.routing,
        versions=versions(),
        schedule=execution.schedule,
        schedule_repairs=execution.repairs,
        line_of_sight=line_of_sight,
        zones=zone_report(geo, plans.merged, verdict.valid),
        unfeasible_units=unfeasible_units(geo),
        feasibility_known=geo.complete,
        territories=territories(
            (geo.grid.cell_rows, geo.grid.cell_cols), goal_cells, names, robot_names, owners
        ),
    )
