"""MAPM end to end (the paper's Figure 2): a scenario in, a validated parallel plan out.

::

    map + robots ─▶ geometry: actuation maps and the waypoint grid    (actmap.geometry)
                 ─▶ goal assignment (LB | BC | min-makespan routing)   line 1  (goal_assignment)
                 ─▶ per-robot planning, stop re-ordering, merge      lines 2-3 (robot_plans)
                 ─▶ validation and parallelisation                   lines 4-5 (plan_validation)
                 ─▶ execution: routes and the timed schedule                   (execution)
                 ─▶ report.json and the output folder               (run_report, run_folder)

Beside the stages, in one :class:`~actmap.background.Background`: the lower bounds (from the
grid on), the PDDL files (problem.pddl from the grid on, agents/ once the goals are assigned)
and the schedule (once the plans are merged, beside their validation). No PDDL text is made
during a run: each robot's task is built natively from the grid, the validator's model of the
full task answers from the grid's arrays, and plans stay structured (cell ids) until a file is
written. :func:`~actmap.assigned_plan.plan_assigned` is MAPM's lines 2-5 for any domain.
"""

from __future__ import annotations

import contextlib
import dataclasses
import time
from collections.abc import Callable
from concurrent.futures import Future
from pathlib import Path

import numpy as np

from .actuation_summary import write_actuation_summary
from .assigned_plan import (
    AssignedPlan,
    PlanCheck,
    RobotFailure,
    RobotPlan,
    check_plan,
    plan_assigned,
)
from .background import Background
from .capability_pddl import capability_model
from .coverage import coverage_model
from .execution import no_execution, plan_execution
from .geometry import build_geometry
from .goal_assignment import assign_scenario_goals
from .line_of_sight_report import line_of_sight_report
from .makespan import routing_timing
from .memory_release import release_freed_memory
from .output_dir import StagedOutput
from .pddl_files import PddlFiles
from .plan_validation import Validation, validate_plans
from .planning import StopToken
from .robot_plans import RobotPlans, plan_centralized, plan_robots
from .run_bounds import RunBounds
from .run_clock import RunBudget, StageTimer, stopping_on_error, timed
from .run_config import (
    COST_SOURCES,
    MapmConfig,
    Progress,
    check_run_arguments,
    resolve_config,
    silent,
)
from .run_folder import write_run_folder
from .run_report import build_report
from .run_result import MapmResult
from .scenario import Scenario, load_scenario
from .wait_repair import repair_schedule, repairs_waits

__all__ = [
    "COST_SOURCES",
    "DOMAIN_PATH",
    "MapmConfig",
    "MapmResult",
    "plan_scenario",
    "write_actuation_summary",
    "plan_assigned",
    "AssignedPlan",
    "RobotPlan",
    "RobotFailure",
    "PlanCheck",
    "check_plan",
]

DOMAIN_PATH = Path(__file__).resolve().parent / "data" / "domains" / "coverage.pddl"
# The typed domain of a scenario with capabilities (actmap.capability_pddl).
CAPABILITY_DOMAIN_PATH = DOMAIN_PATH.with_name("coverage-capabilities.pddl")
# A safety net for the lower bound's linear program (actmap.bounds decides by its size whether
# to solve it, so that a task always gets the same bound). It runs beside the stages and never
# holds the run up: when the run is done before it, the cheap bounds (computed beside it) are
# reported and bounds.method says the LP was left out.
BOUND_TIME_LIMIT = 30.0
# How long the end of a run waits for an unfinished LP: the larger of a second and a quarter
# of the run's time so far (never past the run's deadline). A small task's LP, started after
# the geometry, ends within it, so that it gets the same bound on any machine; a large one
# cannot hold its run up by more.
BOUND_GRACE_S = 1.0
BOUND_GRACE_SHARE = 0.25


def plan_scenario(
    scenario: Scenario | str | Path,
    strategy: str | None = None,
    costs: str | None = None,
    *,
    config: MapmConfig | None = None,
    centralized: bool | None = None,
    time_limit: float | None = None,
    improve: bool | None = None,
    progress: Progress | None = None,
    out_dir: str | Path | None = None,
    force: bool = False,
    animate: bool = False,
    objective: str | None = None,
) -> MapmResult:
    """Runs MAPM on ``scenario`` (a Scenario or a scenario file).

    Keyword arguments override ``config``. With ``out_dir`` the run's folder is written
    atomically, and everything that would stop it is checked before any work (see
    ``actmap.output_dir``): someone else's non-empty folder is refused unless ``force`` (which
    writes actmap's files into it and keeps the others), and another run writing the same folder
    is an ``OutputBusyError``. An invalid merged plan is never reported as a solution:
    ``report["valid"]`` is False, plan files are not written, and a valid earlier output in
    ``out_dir`` is kept: the failed run's folder is then ``<out_dir>.failed``
    (``result.out_dir`` says where it went). Arguments of the wrong type are InputErrors naming
    the argument. ``animate`` also writes ``animation.gif`` (needs Pillow).
    """
    t_start = time.perf_counter()
    started = time.monotonic()
    check_run_arguments(scenario, progress, out_dir, force, animate)
    config = resolve_config(config, strategy, costs, centralized, time_limit, improve, objective)
    say = progress or silent
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    with contextlib.ExitStack() as stack:
        # Made first, so that an unwritable or refused destination fails before any work.
        staged = stack.enter_context(StagedOutput(out_dir, force=force)) if out_dir else None
        budget = RunBudget(config.time_limit, started=started)
        stack.callback(budget.close)
        result = _run(scenario, config, say, t_start, budget, staged.path if staged else None)
        result.animate = animate
        if staged is not None:
            say("writing", str(staged.target))
            write_run_folder(result, staged.path, t_start)
            result.out_dir = staged.commit(valid=result.valid)
            if staged.diverted:
                say(
                    "writing",
                    f"the run failed: the valid earlier output in {staged.target} is "
                    f"kept; this run's report is in {result.out_dir}",
                )
    say(
        "done",
        f"valid={result.valid} plan length {result.plan_length} "
        f"makespan {result.makespan} in {result.report['times']['total']:.2f} s",
    )
    return result


def _run(
    scenario: Scenario,
    config: MapmConfig,
    say: Progress,
    t_start: float,
    budget: RunBudget,
    folder: Path | None,
) -> MapmResult:
    """The stages in order, under ``budget`` (the run's one deadline); with ``folder`` (the
    staged output) the PDDL files are written there beside them."""
    timer = StageTimer()
    # The native geometry stops at the deadline (an incomplete Geometry: later stages see the
    # budget spent, and the run is out of time in stage "geometry").
    geo = build_geometry(scenario, say, timer, budget)
    budget.lap("geometry")
    # Stopped inside the geometry, no robot's facts were computed: no task files to write.
    folder_pddl = folder if geo.complete else None
    with Background(budget.stop) as background, stopping_on_error(budget.clock):
        # Seconds are minimised and bounded unless the objective is the paper's steps.
        # (A geometry stopped at the deadline has a grid without robots: timed as such.)
        timing = routing_timing(
            geo.robots if geo.complete else [],
            geo.occupancy.resolution,
            config.objective,
            grid=geo.grid,
        )
        units = geo.units  # None: the paper's task; else the typed one (actmap.capabilities)
        bounds = RunBounds(
            background,
            geo.grid,
            timing,
            budget,
            lp_time_limit=BOUND_TIME_LIMIT,
            grace=(BOUND_GRACE_S, BOUND_GRACE_SHARE),
            units=units,
        )
        if units is None:
            domain = DOMAIN_PATH.read_text()
            problem_model = coverage_model(geo.grid, name=scenario.name)
        else:
            domain = CAPABILITY_DOMAIN_PATH.read_text()
            problem_model = capability_model(geo.grid, units, name=scenario.name)
        pddl = PddlFiles(geo.grid, scenario.name, units=units)
        writes = _beside(background, folder_pddl, pddl.write_problem)
        timer.lap("task_generation")
        say(
            "waypoint grid",
            f"{len(geo.goal_names)} goal waypoints, {int((~geo.unfeasible).sum())} "
            f"feasible, spacing {scenario.waypoint_spacing} px",
        )
        if config.centralized:
            # The full problem's text is not made when the clock ran out before it.
            problem = "" if budget.spent() else pddl.problem_text()
            plans, goals = plan_centralized(config, geo, domain, problem, budget, say, timer)
            writes += _beside(background, folder_pddl, pddl.write_agents)
        else:
            goals = assign_scenario_goals(config, geo, timing, budget, say, timer)
            budget.lap("assignment")
            release_freed_memory()  # the routing's freed arrays, before the planning's
            pddl.agents.update(goals.agent_goals)
            if units is not None and goals.assignment is not None:
                pddl.agent_units.update(
                    (robot.name, np.asarray(goals.assignment.goals_of[r], dtype=np.int64))
                    for r, robot in enumerate(geo.robots)
                )
            writes += _beside(background, folder_pddl, pddl.write_agents)
            plans = plan_robots(config, geo, goals, budget, say, timer)
        budget.lap("planning")
        schedule = None
        if plans.ok and budget.ran_out_in is None:
            say("schedule", "routes in the map frame, timed and deconflicted (beside validation)")
            # The clock token: the deadline (or an error) ends the schedule.
            schedule = background.submit(plan_execution, geo, plans.agent_plans, budget.clock)
        if plans.ok and budget.ran_out_in is not None:
            plans, verdict = _out_of_time(plans, budget, say)
        else:
            verdict = validate_plans(domain, problem_model, plans, say, timer)
            budget.lap("validation")
        execution = (
            schedule.result()
            if schedule is not None and verdict.valid
            else no_execution("no valid plan to time")
        )
        timer.lap("waiting_for_schedule")
        budget.lap("schedule")
        if (
            verdict.valid
            and execution.schedule.ok
            and repairs_waits(config)
            and budget.ran_out_in is None
        ):
            plans, verdict, execution = repair_schedule(
                geo, plans, verdict, execution, domain, problem_model, background.stop, say, timer
            )
            budget.lap("schedule repair")
        if verdict.valid and budget.ran_out_in is not None:
            plans, verdict = _out_of_time(plans, budget, say)
            execution = no_execution("the run's time limit was reached")
        elif verdict.valid and not execution.schedule.ok:
            say("schedule", f"no collision-free schedule: {execution.schedule.reason}")
        pddl_seconds = sum(w.result() for w in writes)  # re-raises a failed write
        pddl.written_into = folder
        timer.lap("write")
        bound = bounds.result(time.perf_counter() - t_start)
    timer.lap("waiting_for_bounds")
    times = timer.times | {"schedule": execution.seconds, "bounds": bound.seconds}
    if folder is not None:
        times["pddl_write"] = pddl_seconds  # its own wall time, overlapping the stages
    for key in ("assignment", "validation", "parallelisation", "merge", "improvement"):
        times.setdefault(key, 0.0)
    times["total"] = time.perf_counter() - t_start
    los = (
        line_of_sight_report(geo, scenario.waypoint_spacing, goals.assigned)
        if geo.complete
        else None  # no robot's masks to look at
    )
    report = build_report(
        scenario, config, geo, goals, plans, verdict, execution, bound, times, los
    )
    return MapmResult(scenario, config, report, geo, goals, plans, verdict, execution, domain, pddl)


def _out_of_time(
    plans: RobotPlans, budget: RunBudget, say: Progress
) -> tuple[RobotPlans, Validation]:
    """The plans came in time, a later stage did not (``budget.ran_out_in``): the run is out of
    time all the same, its failure is the run's (robot None) in that stage."""
    overrun = budget.failure(None, "validation")
    say("limit", overrun.text())
    failed = dataclasses.replace(plans, failures=[*plans.failures, overrun])
    return failed, Validation(False, "run stopped: " + overrun.text())


def _beside(
    background: Background, folder: Path | None, write: Callable[[Path, StopToken], None]
) -> list[Future[float]]:
    """``write(folder, stop)`` started in the background when there is a folder to write."""
    if folder is None:
        return []
    return [background.submit(timed, write, folder, background.stop)]
