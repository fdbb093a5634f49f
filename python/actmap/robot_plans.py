"""MAPM's lines 2-3 on the waypoint grid: each robot's goals planned by the native planner
(as a goal agenda, on a relevance-pruned copy of its task), its stops re-ordered on its cell
graph, the plans merged in robot order; or, centralized, one search over the full task."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import planning
from ._errors import PlanningError
from .assigned_plan import Improver, solve_assigned
from .capability_plans import serve_units
from .coverage_plan import ACTUATE, CoveragePlan
from .geometry import Geometry
from .goal_agenda import AgendaResult, GoalAgenda
from .goal_assignment import GoalAssignment
from .robot_failure import RobotFailure
from .run_clock import RunBudget, StageTimer
from .run_config import MapmConfig, Progress
from .tour import TourImprovement, improve_plan
from .waypoints import waypoint_names

__all__ = ["PRUNE_MARGIN", "SearchReport", "RobotPlans", "plan_robots", "plan_centralized"]

# The search of a robot runs on the cells that reach its goals, the breadth-first-tree paths
# from its start to them, and the cells within this many steps of those
# (actmap.coverage.robot_facts); None searches the robot's whole cell graph. Margin 0 was
# chosen by measurement: final plans (after the stop re-ordering on the whole graph) within
# 0.1 % of unpruned ones, searches several times faster on large fleets
# (benchmarks/scale/README.md).
PRUNE_MARGIN: int | None = 0

_SEARCH_KEYS = (
    "expansions",
    "evaluations",
    "generated",
    "search_time",
    "grounding_time",
    "parse_time",
    "peak_memory_kb",
    "plan_length",
)


@dataclass(frozen=True)
class SearchReport:
    """One search as report.json's ``robots.<name>`` lists it: its status and statistics, the
    robot's goal count, its goal agenda's parts (when more than one) and the stop re-ordering's
    effect (when it ran)."""

    status: str
    stats: dict[str, Any]
    goals: int | None = None
    agenda_parts: int | None = None
    improvement: TourImprovement | None = None

    @classmethod
    def of(cls, result: planning.SearchResult | AgendaResult, **more: Any) -> SearchReport:
        stats = result.stats
        found = {
            key: stats[key] if isinstance(stats, dict) else getattr(stats, key, None)
            for key in _SEARCH_KEYS
        }
        return cls(result.status, {k: v for k, v in found.items() if v is not None}, **more)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"status": self.status, **self.stats}
        if self.goals is not None:
            out["goals"] = self.goals
        if self.agenda_parts is not None:
            out["agenda_parts"] = self.agenda_parts
        if self.improvement is not None:
            better = self.improvement
            out["improvement"] = {
                "length_before": better.length_before,
                "length_after": better.length_after,
                "stops_before": better.stops_before,
                "stops_after": better.stops_after,
            }
        return out


@dataclass(frozen=True)
class RobotPlans:
    """What planning produced: the merged plan (empty when planning failed), each solved
    robot's final plan, the searches' reports (robot name, or ``centralized``) and the
    failures."""

    merged: CoveragePlan
    agent_plans: dict[str, CoveragePlan]
    searches: dict[str, SearchReport] = field(default_factory=dict)
    failures: list[RobotFailure] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.failures


def plan_robots(
    config: MapmConfig,
    geo: Geometry,
    goals: GoalAssignment,
    budget: RunBudget,
    progress: Progress,
    timer: StageTimer,
) -> RobotPlans:
    """Each robot with goals plans them as a goal agenda in native threads under ``budget``,
    then (``config.improve``) its stops are re-ordered on its whole cell graph, with the
    makespan routing's stops as one more candidate; the plans are merged in robot order
    (``task_generation``, ``planning``, ``improvement``, ``merge`` laps)."""
    grid, robots = geo.grid, geo.robots
    assignment = goals.assignment
    if assignment is None:
        assert goals.failure is not None
        return RobotPlans(CoveragePlan.empty(grid), {}, failures=[goals.failure])
    planners = list(assignment.planning_robots)
    index = {robot.name: r for r, robot in enumerate(robots)}

    def agenda(r: int) -> GoalAgenda:
        # The robot's goals in parts of nearby goals (one part up to WHOLE_GOALS), each part's
        # task pruned to what can matter to it (every plan of it is a plan of the robot's
        # task); the parts' tasks are built as they are planned.
        return GoalAgenda(grid, r, goals.agent_goals[robots[r].name][1], margin=PRUNE_MARGIN)

    with ThreadPoolExecutor(max_workers=max(1, min(len(robots), os.cpu_count() or 1))) as pool:
        agendas = dict(zip((robots[r].name for r in planners), pool.map(agenda, planners)))
    timer.lap("task_generation")
    run = solve_assigned(
        agendas,
        time_limit=budget.left(),
        max_expansions=config.max_expansions,
        improve=_reorder(geo, goals, planners, budget.stop) if config.improve else None,
        stop=budget.stop,
        progress=progress,
    )
    timer.add(run.times)
    searches: dict[str, SearchReport] = {}
    agent_plans: dict[str, CoveragePlan] = {}
    for name, part in run.robots.items():
        if part.search is not None:
            parts = part.search.parts if isinstance(part.search, AgendaResult) else 1
            searches[name] = SearchReport.of(
                part.search,
                goals=len(goals.assigned[name]),
                agenda_parts=parts if parts > 1 else None,
                improvement=part.improvement,
            )
        if part.solved:
            assert isinstance(part.actions, CoveragePlan)  # the grid's tasks are CoverageTasks
            agent_plans[name] = part.actions
    failures = [budget.failure(f.robot, "search") if f.limit == "time" else f for f in run.failures]
    for failure in failures:
        progress("planning", f"robot {failure.robot}: {failure.text()}")
    merged = run.merged if isinstance(run.merged, CoveragePlan) else CoveragePlan.empty(grid)
    if geo.units is not None:
        # The typed domain's plans: each robot's actuations serve its units (capability_plans).
        agent_plans = {
            name: serve_units(plan, geo.units, index[name], assignment.goals_of[index[name]])
            for name, plan in agent_plans.items()
        }
        order = [r.name for r in robots if r.name in agent_plans]
        merged = (
            CoveragePlan.concat(grid, [agent_plans[n] for n in order])
            if order and not failures
            else CoveragePlan.empty(grid, geo.units.capabilities)
        )
    return RobotPlans(merged, agent_plans, searches, failures)


def _reorder(
    geo: Geometry, goals: GoalAssignment, planners: list[int], stop: planning.StopToken
) -> Improver:
    """The stop re-ordering of each robot's plan on its whole cell graph (its task,
    agents/<robot>.pddl: shortcuts through cells the search's pruned copy left out are allowed
    again), with the routing's stops as one more candidate, compared by parallel steps; under
    the seconds objective the routing's stops as they are (``keep_candidate``). It has
    its own 5 s budget per robot and stops at the run's deadline too; ``stop`` (the run's,
    raised on Ctrl-C or an error) ends it within milliseconds."""
    grid, routing = geo.grid, goals.routing
    index = {geo.robots[r].name: r for r in planners}

    def reorder(name: str, plan: CoveragePlan, left: float | None) -> TourImprovement:
        r = index[name]
        return improve_plan(
            grid,
            grid.robots[r],
            plan,
            time_limit=5.0 if left is None else min(5.0, left),
            stops=None if routing is None else routing.routes[r].stops,
            objective="length" if routing is None else "makespan",
            stop=stop,
            # Under the seconds objective the routing's stops are one stand each and ordered by
            # its seconds (actmap.stand_reach): the steps compared here would misjudge them.
            keep_candidate=routing is not None and routing.objective == "seconds",
        )

    return reorder


def plan_centralized(
    config: MapmConfig,
    geo: Geometry,
    domain: str,
    problem: str,
    budget: RunBudget,
    progress: Progress,
    timer: StageTimer,
) -> tuple[RobotPlans, GoalAssignment]:
    """The paper's LAMA column: one search over the full task (read from its PDDL text, so its
    plan comes as names: read once into a CoveragePlan), and the goals each robot actuated in
    it, the assignment it implies (``planning`` and ``merge`` laps)."""
    progress("planning", "centralized: one search over the full task")
    grid = geo.grid
    task = _from_pddl(domain, problem, budget)
    searches: dict[str, SearchReport] = {}
    failures: list[RobotFailure] = []
    plan = CoveragePlan.empty(grid)
    if task is None or budget.spent():
        timer.lap("planning")
        failures.append(budget.failure(None, "grounding" if task is None else "search"))
    else:
        result = planning.solve(
            task, time_limit=budget.left(), max_expansions=config.max_expansions, stop=budget.stop
        )
        timer.lap("planning")
        searches["centralized"] = SearchReport.of(result)
        if result.status == "solved":
            caps = geo.units.capabilities if geo.units is not None else ()
            plan = CoveragePlan.from_actions(grid, result.plan, caps)
        elif result.stats.limit == "time":
            failures.append(budget.failure(None, "search"))
        else:
            failures.append(RobotFailure(None, result.status, result.stats.limit or None))
    for failure in failures:
        progress("planning", f"centralized: {failure.text()}")
    agent_plans = {robot.name: plan.of(r) for r, robot in enumerate(geo.robots)}
    assigned = _actuated_by(plan, geo)
    timer.lap("merge")
    return RobotPlans(plan, agent_plans, searches, failures), GoalAssignment(None, assigned)


def _from_pddl(domain: str, problem: str, budget: RunBudget) -> planning.Task | None:
    """The task, or None when the budget ran out before or during grounding."""
    if budget.spent():
        return None
    try:
        return planning.Task.from_pddl(domain, problem, time_limit=budget.left(), stop=budget.stop)
    except PlanningError:
        if budget.spent():
            return None  # grounding ran into the deadline
        raise


def _actuated_by(plan: CoveragePlan, geo: Geometry) -> dict[str, list[str]]:
    """For a centralized plan: the goals each robot actuated (the implied assignment), by
    name as report.json lists them."""
    out: dict[str, list[str]] = {}
    for r, robot in enumerate(geo.robots):
        goals = np.unique(plan.b[(plan.kinds == ACTUATE) & (plan.robots == r)])
        out[robot.name] = sorted(waypoint_names(plan.grid, goals))
    return out
