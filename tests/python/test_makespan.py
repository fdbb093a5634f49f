"""The ``makespan`` strategy end to end: valid plans (judged by the independent validator on the
written files), makespans no worse than LB-EC's and BC-EC's on the paper's problems and a real
map, routes consistent with the grid, the routing's tours kept by the stop re-ordering, and the
pinned report keys ``bounds`` and ``gap`` in every report."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import actmap
import numpy as np
import pytest
from actmap import validation
from actmap.bench import CONFIGS
from actmap.makespan import route_min_makespan
from actmap.mapm import _geometry, _silent, plan_scenario
from actmap.scenario import load_scenario
from actmap.tour import improve_plan

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"
PAPER = ["corridor-high", "corridor-low", "extremities-high", "extremities-low", "mutex-high",
         "mutex-low"]


def _valid_on_disk(folder: Path) -> validation.ValidationResult:
    return validation.validate(folder / "domain.pddl", folder / "problem.pddl",
                               folder / "plan.txt")


def _steps_of(plan: list[str]) -> int:
    """One robot's parallel steps (navigations + runs of actuations), as parallel_plan counts
    them (checked against it in test_a_robot_plan_is_never_worse_than_its_route)."""
    steps, previous = 0, None
    for action in plan:
        verb = action.strip("()").split()[0]
        steps += verb == "navigate" or previous != "actuate"
        previous = verb
    return steps


@pytest.mark.slow
@pytest.mark.parametrize("name", [*PAPER, "turtlebot3-world"])
def test_makespan_strategy_is_valid_and_beats_lb_and_bc(name: str, tmp_path: Path) -> None:
    result = plan_scenario(SCENARIOS / f"{name}.yaml", "makespan", out_dir=tmp_path / "m")
    assert result.valid, result.report["reason"]
    verdict = _valid_on_disk(tmp_path / "m")
    assert verdict.valid, verdict.reason
    lb = plan_scenario(SCENARIOS / f"{name}.yaml", "lb")
    bc = plan_scenario(SCENARIOS / f"{name}.yaml", "bc")
    assert result.makespan <= min(lb.makespan, bc.makespan)
    bounds = result.report["bounds"]
    assert bounds == lb.report["bounds"] == bc.report["bounds"]  # of the task, deterministic
    assert bounds["makespan"] <= result.makespan and bounds["length"] <= result.plan_length
    assert result.report["gap"] == pytest.approx(result.makespan / bounds["makespan"])
    # Every robot's task holds exactly the goals the routing gave it.
    assigned = result.report["assignment"]
    agents = {p.stem: p.read_text() for p in (tmp_path / "m" / "agents").glob("*.pddl")}
    for robot, goals in assigned.items():
        for goal in goals:
            assert f"(actuated {goal})" in agents[robot]
    assert result.report["routing"]["makespan"] >= result.makespan


def test_routes_cover_every_feasible_goal_once_from_cells_that_reach_it() -> None:
    grid = _geometry(load_scenario(SCENARIOS / "mutex-low.yaml"), _silent).grid
    routes = route_min_makespan(grid)
    feasible = set(np.asarray(grid.goals)[~np.asarray(grid.unfeasible)].tolist())
    given: list[int] = []
    for robot, route in zip(grid.robots, routes.routes):
        reach = {tuple(p) for p in np.asarray(robot.reach).tolist()}
        for cell, goals in route.stops:
            assert goals, "a stop without goals"
            for g in goals:
                assert (cell, g) in reach
            given += goals
    assert sorted(given) == sorted(feasible)
    goal_cells = np.asarray(grid.goals)
    for r, goals in enumerate(routes.assignment.goals_of):
        mine = {g for _, gs in routes.routes[r].stops for g in gs}
        assert {int(goal_cells[g]) for g in goals} == mine
    assert routes.makespan == max(r.steps for r in routes.routes)
    again = route_min_makespan(grid)
    assert again.routes == routes.routes  # deterministic below the time cap


def test_a_robot_plan_is_never_worse_than_its_route() -> None:
    result = plan_scenario(SCENARIOS / "corridor-low.yaml", "makespan")
    routes = route_min_makespan(result.grid)
    assert result.valid
    domain = validation.parse_domain((ROOT / "data" / "domains" / "coverage.pddl").read_text())
    for r, robot in enumerate(result.robots):
        plan = result.agent_plans.get(robot.name, [])
        assert _steps_of(plan) <= routes.routes[r].steps
        if plan:
            schedule = actmap.parallel_plan.parallelise(
                actmap.parallel_plan.plan_effects(domain, plan))
            assert schedule.makespan == _steps_of(plan)
    # The report's makespan is the largest robot's steps.
    assert result.makespan == max(_steps_of(p) for p in result.agent_plans.values())


@pytest.mark.parametrize("kwargs", [
    {"strategy": "lb"}, {"strategy": "bc"}, {"strategy": "makespan"}, {"centralized": True},
    {"strategy": "lb", "improve": False},
])
def test_every_report_holds_the_bound_and_the_gap(kwargs: dict, tmp_path: Path) -> None:
    result = plan_scenario(SCENARIOS / "mutex-low.yaml", out_dir=tmp_path / "o", **kwargs)
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    bounds = report["bounds"]
    assert set(bounds) == {"makespan", "length", "method"}
    assert isinstance(bounds["makespan"], int) and isinstance(bounds["length"], int)
    assert isinstance(bounds["method"], str) and bounds["method"]
    assert 0 < bounds["makespan"] <= report["makespan"]
    assert report["goals"] <= bounds["length"] <= report["plan_length"]
    assert isinstance(report["gap"], float)
    assert report["gap"] == pytest.approx(report["makespan"] / bounds["makespan"])
    assert report["gap"] >= 1.0
    assert isinstance(report["times"]["bounds"], float)
    assert result.report["bounds"] == bounds and result.report["gap"] == report["gap"]


def test_an_invalid_run_reports_the_bound_and_no_gap(tmp_path: Path) -> None:
    result = plan_scenario(SCENARIOS / "corridor-low.yaml", "makespan",
                           config=actmap.MapmConfig(max_expansions=1))
    assert not result.valid
    assert result.report["gap"] is None
    assert result.report["bounds"]["makespan"] > 0


def test_command_line_and_bench_know_the_strategy(tmp_path: Path) -> None:
    proc = subprocess.run([sys.executable, "-m", "actmap", "run", str(SCENARIOS / "mutex-low.yaml"),
                           "--strategy", "makespan", "--out", "o", "--quiet"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    assert report["config"]["strategy"] == "makespan" and report["valid"]
    assert CONFIGS["makespan"] == ["--strategy", "makespan"]
    proc = subprocess.run([sys.executable, "-m", "actmap", "run", str(SCENARIOS / "mutex-low.yaml"),
                           "--strategy", "fastest"], capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 2 and "makespan" in proc.stderr


def test_extra_candidate_arguments_are_checked() -> None:
    grid = _geometry(load_scenario(SCENARIOS / "mutex-low.yaml"), _silent).grid
    robot = grid.robots[0]
    with pytest.raises(actmap.InputError, match="objective"):
        improve_plan(grid, robot, [], objective="soonest")
    goal = int(np.asarray(robot.reach)[0][1])
    pairs = {tuple(p) for p in np.asarray(robot.reach).tolist()}
    far = next(c for c in range(grid.cell_rows * grid.cell_cols) if (c, goal) not in pairs)
    with pytest.raises(actmap.InputError, match="candidate stop at cell"):
        improve_plan(grid, robot, [], stops=[(far, [goal])])
    with pytest.raises(actmap.InputError, match="candidate stop at cell"):
        improve_plan(grid, robot, [], stops=[(10**6, [goal])])


def test_routing_limits_and_native_errors_are_typed() -> None:
    grid = _geometry(load_scenario(SCENARIOS / "mutex-low.yaml"), _silent).grid
    with pytest.raises(actmap.InputError, match="limits"):
        route_min_makespan(grid, max_iterations=-1)
    with pytest.raises(actmap.InputError, match="limits"):
        route_min_makespan(grid, time_limit=float("nan"))
