"""What ``plan_scenario`` returns: every stage's typed result and the report made of them."""

from __future__ import annotations

import functools
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .actuation import ActuationMap, RobotModel, actuation_maps
from .assignment import Assignment
from .coverage_plan import CoveragePlan
from .execution import Execution
from .geometry import Geometry
from .goal_assignment import GoalAssignment
from .occupancy import OccupancyMap
from .output_dir import StagedOutput
from .parallel_plan import ParallelPlan
from .pddl_files import AgentTexts, PddlFiles
from .plan_validation import Validation
from .robot_plans import RobotPlans
from .routes import Route
from .run_config import MapmConfig
from .run_folder import write_run_folder
from .run_report import RunReport
from .scenario import Scenario
from .schedule import Schedule
from .waypoints import ActuationMasks, WaypointGrid

__all__ = ["MapmResult"]


@dataclass
class MapmResult:
    """Everything a run produced: the stages' results (``geometry``, ``goal_assignment``,
    ``planned``, ``validation``, ``execution``), the PDDL files and ``run_report``, the source
    of truth of report.json (``report`` is its content)."""

    scenario: Scenario
    config: MapmConfig
    run_report: RunReport
    geometry: Geometry = field(repr=False)
    goal_assignment: GoalAssignment = field(repr=False)
    planned: RobotPlans = field(repr=False)
    validation: Validation = field(repr=False)
    execution: Execution = field(repr=False)
    domain: str = field(repr=False)
    pddl: PddlFiles = field(repr=False)
    animate: bool = False
    #: Where the run's folder was written (None until written): the ``out_dir`` asked for, or
    #: ``<out_dir>.failed`` when a failed run met a valid earlier output there.
    out_dir: Path | None = field(default=None, repr=False)

    @functools.cached_property
    def report(self) -> dict[str, Any]:
        """The content of report.json (its ``times`` complete once the folder is written)."""
        return self.run_report.to_json()

    @property
    def valid(self) -> bool:
        return self.run_report.valid

    @property
    def plan_length(self) -> int:
        return self.run_report.plan_length

    @property
    def makespan(self) -> int:
        return self.run_report.makespan

    @property
    def grid(self) -> WaypointGrid:
        return self.geometry.grid

    @property
    def occupancy(self) -> OccupancyMap:
        return self.geometry.occupancy

    @property
    def robots(self) -> list[RobotModel]:
        return self.geometry.robots

    @property
    def masks(self) -> list[ActuationMasks]:
        """Per robot (grid order), what the run kept of its actuation map: navigable set and
        actuation space. ``maps`` gives the full maps (distance and cost too), recomputed."""
        return self.geometry.masks

    @property
    def assignment(self) -> Assignment | None:
        return self.goal_assignment.assignment

    @property
    def coverage_plan(self) -> CoveragePlan:
        """The merged plan, structured (cell ids); empty for an invalid run."""
        return self.planned.merged if self.valid else CoveragePlan.empty(self.grid)

    @property
    def parallel_plan(self) -> ParallelPlan | None:
        return self.validation.parallel_plan

    @property
    def robot_plans(self) -> dict[str, CoveragePlan]:
        """Each solved robot's final plan, structured."""
        return self.planned.agent_plans

    @property
    def routes(self) -> list[Route]:
        return self.execution.routes

    @property
    def schedule(self) -> Schedule:
        return self.execution.schedule

    @functools.cached_property
    def maps(self) -> list[ActuationMap]:
        """Each robot's full actuation map (grid order), computed again on first access: the run
        keeps only their ``masks`` (2 of a map's 11 bytes per pixel)."""
        areas = self.geometry.areas
        return actuation_maps(
            self.occupancy.occupied,
            self.robots,
            connectivity=self.geometry.connectivity,
            keepout=areas.keepout if areas else None,
        )

    @property
    def problem(self) -> str:
        """The text of problem.pddl (rendered on each call, natively; the run holds no text)."""
        return self.pddl.problem_text()

    @property
    def agent_problems(self) -> Mapping[str, str]:
        """Each robot's task as planned (agents/<robot>.pddl), rendered on access."""
        return AgentTexts(self.pddl)

    @functools.cached_property
    def plan(self) -> list[str]:
        """The merged plan's IPC actions (plan.txt without its cost line), rendered once."""
        return self.coverage_plan.lines()

    @functools.cached_property
    def agent_plans(self) -> dict[str, list[str]]:
        """Each robot's final plan as IPC actions, rendered once."""
        return {name: plan.lines() for name, plan in self.robot_plans.items()}

    def parallel_plan_lines(self) -> list[str]:
        """``step: (action ...)`` lines, steps from 0 (empty for an invalid plan)."""
        return self.parallel_plan.lines(self.plan) if self.parallel_plan else []

    def write(self, out_dir: str | Path, *, force: bool = False) -> Path:
        """Writes the run's folder atomically and returns where it went (see ``output_dir``:
        someone else's non-empty folder is refused unless ``force``; a failed run never
        replaces a valid earlier output, it goes to ``<out_dir>.failed``). The time taken is
        added to ``report["times"]["write"]`` and ``["total"]``."""
        with StagedOutput(out_dir, force=force) as out:
            started = time.perf_counter() - self.run_report.times["total"]
            write_run_folder(self, out.path, started)
            self.out_dir = out.commit(valid=self.valid)
        return self.out_dir
