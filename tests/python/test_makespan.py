"""The ``makespan`` strategy end to end: valid plans (judged by the independent validator on the
written files), makespans no worse than LB-EC's and BC-EC's on the paper's problems and a real
map, routes consistent with the grid, the routing's tours kept by the stop re-ordering, and the
pinned report keys ``bounds`` and ``gap`` in every report."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import actmap
import numpy as np
import pytest
from actmap import validation
from actmap.bench import CONFIGS
from actmap.geometry import build_geometry
from actmap.makespan import route_min_makespan
from actmap.mapm import plan_scenario
from actmap.run_config import silent
from actmap.scenario import load_scenario
from actmap.tour import improve_plan

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"
PAPER = [
    "corridor-high",
    "corridor-low",
    "extremities-high",
    "extremities-low",
    "mutex-high",
    "mutex-low",
]


def _valid_on_disk(folder: Path) -> validation.ValidationResult:
    return validation.validate(folder / "domain.pddl", folder / "problem.pddl", folder / "plan.txt")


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
    # In the paper's steps (the objective its benchmarks use).
    result = plan_scenario(
        SCENARIOS / f"{name}.yaml", "makespan", out_dir=tmp_path / "m", objective="steps"
    )
    assert result.valid, result.report["reason"]
    verdict = _valid_on_disk(tmp_path / "m")
    assert verdict.valid, verdict.reason
    lb = plan_scenario(SCENARIOS / f"{name}.yaml", "lb", objective="steps")
    bc = plan_scenario(SCENARIOS / f"{name}.yaml", "bc", objective="steps")
    assert result.makespan <= min(lb.makespan, bc.makespan)
    bounds = result.report["bounds"]
    runs = [bounds, lb.report["bounds"], bc.report["bounds"]]
    if len({b["method"] for b in runs}) == 1:
        assert runs[0] == runs[1] == runs[2]  # of the task, deterministic
    else:
        # A loaded machine: some run's LP did not end within its grace (actmap.run_bounds), so
        # it kept the cheap bounds; the length bound is cheap in every run.
        assert len({b["length"] for b in runs}) == 1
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
    grid = build_geometry(load_scenario(SCENARIOS / "mutex-low.yaml"), silent).grid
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
    result = plan_scenario(SCENARIOS / "corridor-low.yaml", "makespan", objective="steps")
    routes = route_min_makespan(result.grid)
    assert result.valid
    domain = validation.parse_domain((ROOT / "data" / "domains" / "coverage.pddl").read_text())
    for r, robot in enumerate(result.robots):
        plan = result.agent_plans.get(robot.name, [])
        assert _steps_of(plan) <= routes.routes[r].steps
        if plan:
            schedule = actmap.parallel_plan.parallelise(
                actmap.parallel_plan.plan_effects(domain, plan)
            )
            assert schedule.makespan == _steps_of(plan)
    # The report's makespan is the largest robot's steps.
    assert result.makespan == max(_steps_of(p) for p in result.agent_plans.values())


@pytest.mark.parametrize(
    "kwargs",
    [
        {"strategy": "lb"},
        {"strategy": "bc"},
        {"strategy": "makespan"},
        {"strategy": "makespan", "objective": "steps"},
        {"centralized": True},
        {"strategy": "lb", "improve": False, "objective": "steps"},
    ],
)
def test_every_report_holds_the_bound_and_the_gap(kwargs: dict, tmp_path: Path) -> None:
    result = plan_scenario(SCENARIOS / "mutex-low.yaml", out_dir=tmp_path / "o", **kwargs)
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    bounds = report["bounds"]
    seconds = kwargs.get("objective", "seconds") == "seconds"
    # The pinned keys, and the bound in seconds under the seconds objective (the default).
    assert set(bounds) == {"makespan", "length", "method"} | ({"makespan_s"} if seconds else set())
    if seconds:
        assert report["schedule_ok"]
        assert 0 < bounds["makespan_s"] <= report["makespan_s"]
        assert report["gap_s"] == pytest.approx(report["makespan_s"] / bounds["makespan_s"])
    else:
        assert report["gap_s"] is None
    if report["routing"] is not None:
        assert report["routing"]["objective"] == kwargs.get("objective", "seconds")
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
    result = plan_scenario(
        SCENARIOS / "corridor-low.yaml", "makespan", config=actmap.MapmConfig(max_expansions=1)
    )
    assert not result.valid
    assert result.report["gap"] is None and result.report["gap_s"] is None
    assert result.report["bounds"]["makespan"] > 0


def test_command_line_and_bench_know_the_strategy(tmp_path: Path) -> None:
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "actmap",
            "run",
            str(SCENARIOS / "mutex-low.yaml"),
            "--strategy",
            "makespan",
            "--out",
            "o",
            "--quiet",
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stderr
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    assert report["config"]["strategy"] == "makespan" and report["valid"]
    assert CONFIGS["makespan"] == ["--strategy", "makespan", "--objective", "steps"]
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "actmap",
            "run",
            str(SCENARIOS / "mutex-low.yaml"),
            "--strategy",
            "fastest",
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert proc.returncode == 2 and "makespan" in proc.stderr


def test_extra_candidate_arguments_are_checked() -> None:
    grid = build_geometry(load_scenario(SCENARIOS / "mutex-low.yaml"), silent).grid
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
    grid = build_geometry(load_scenario(SCENARIOS / "mutex-low.yaml"), silent).grid
    with pytest.raises(actmap.InputError, match="limits"):
        route_min_makespan(grid, max_iterations=-1)
    with pytest.raises(actmap.InputError, match="limits"):
        route_min_makespan(grid, time_limit=float("nan"))


# -- the seconds objective (speed and actuation_time in the scenario) -------------------------


def _line_grid(robots: list[tuple[int, int]]):
    """A 1 x 12-cell corridor (spacing 3, 3 x 36 px, free), point robots reaching 1 px around
    them at ``robots`` = (start col, -) pixel positions: every cell is a goal."""
    occupied = np.zeros((3, 36), dtype=bool)
    models = [actmap.RobotModel(f"r{k}", 0, (1, col), 1) for k, (col, _) in enumerate(robots)]
    return actmap.waypoint_grid(occupied, actmap.actuation_maps(occupied, models), 3)


def test_seconds_are_the_default_objective_with_default_timings() -> None:
    from actmap.makespan import routing_timing

    for name in ("corridor-low", "depot", "depot-speeds"):
        scenario = load_scenario(SCENARIOS / f"{name}.yaml")
        geo = build_geometry(scenario, silent)
        assert routing_timing(geo.robots, geo.occupancy.resolution, "steps") is None
        timing = routing_timing(geo.robots, geo.occupancy.resolution, grid=geo.grid)
        assert timing is not None
        assert timing.speeds == tuple(r.speed for r in geo.robots)
        assert timing.stop_times == (0.0,) * len(geo.robots)
        assert timing.finishes == (-1,) * len(geo.robots)
        if name != "depot-speeds":  # the defaults: 0.5 m/s, 1 s per goal
            assert set(timing.speeds) == {0.5} and set(timing.actuation_times) == {1.0}
    with pytest.raises(actmap.InputError, match="unknown objective 'hours'"):
        routing_timing(geo.robots, 0.05, "hours")
    with pytest.raises(actmap.InputError, match="unknown objective"):
        plan_scenario(SCENARIOS / "mutex-low.yaml", "makespan", objective="hours")


def test_seconds_give_the_slow_actuator_fewer_goals() -> None:
    from actmap.makespan import RoutingTiming

    # Two robots at the two ends of the corridor, the same speed; r0 actuates in 10 s, r1 in
    # 1 s. Steps split the goals about evenly; seconds give r1 far more of them.
    grid = _line_grid([(1, 0), (34, 0)])
    timing = RoutingTiming((1.0, 1.0), (10.0, 1.0), 0.1, ((1, 1), (1, 34)), (1, 1))
    steps = route_min_makespan(grid)
    seconds = route_min_makespan(grid, timing=timing)
    assert steps.objective == "steps" and steps.makespan_s is None
    assert seconds.objective == "seconds"
    count = [sum(len(g) for _, g in r.stops) for r in seconds.routes]
    assert sum(count) == 12
    assert count[1] >= 2 * count[0]
    steps_count = [sum(len(g) for _, g in r.stops) for r in steps.routes]
    assert abs(steps_count[0] - steps_count[1]) <= 2

    def seconds_of(route, robot):  # drive between cell centres (3 px = 0.3 m) + actuations
        cells = [int(grid.robots[robot].start)] + [c for c, _ in route.stops]
        metres = sum(abs(a - b) for a, b in zip(cells, cells[1:])) * 0.3
        return metres / 1.0 + timing.actuation_times[robot] * sum(len(g) for _, g in route.stops)

    model = [seconds_of(r, k) for k, r in enumerate(seconds.routes)]
    assert [r.seconds for r in seconds.routes] == pytest.approx(model)
    assert seconds.makespan_s == pytest.approx(max(model))
    # The seconds routes are better in seconds than the steps routes, measured the same way.
    assert max(model) < max(seconds_of(r, k) for k, r in enumerate(steps.routes))
    report = seconds.report()
    assert report["objective"] == "seconds" and report["makespan_s"] == seconds.makespan_s
    assert report["makespan"] == seconds.makespan  # steps of the same routes


def test_cell_centres_agree_with_the_grid() -> None:
    from actmap.makespan import cell_centres

    for name in ("depot", "mutex-low"):
        grid = build_geometry(load_scenario(SCENARIOS / f"{name}.yaml"), silent).grid
        centres = cell_centres(grid)
        assert [tuple(p) for p in centres.tolist()] == [
            tuple(grid.centre_pixel(c)) for c in range(grid.cell_rows * grid.cell_cols)
        ]


def test_cost_models_are_checked() -> None:
    from actmap import _core

    grid = _line_grid([(1, 0)])
    robot = grid.robots[0]
    args = (
        grid.cell_rows * grid.cell_cols,
        [robot.edges],
        [robot.reach],
        [int(robot.start)],
        np.asarray(grid.goals, dtype=np.int32),
    )
    edges = len(np.asarray(robot.edges))
    with pytest.raises(ValueError, match="edge costs for"):
        _core.route_min_makespan(
            *args, edge_costs=[np.ones(edges + 1, dtype=np.int32)], stop_costs=[0], goal_costs=[1]
        )
    with pytest.raises(ValueError, match="not positive"):
        _core.route_min_makespan(
            *args, edge_costs=[np.zeros(edges, dtype=np.int32)], stop_costs=[0], goal_costs=[1]
        )
    with pytest.raises(ValueError, match="one entry per robot"):
        _core.route_min_makespan(*args, edge_costs=[np.ones(edges, dtype=np.int32)])
    with pytest.raises(ValueError, match=">= 0"):
        _core.route_min_makespan(
            *args, edge_costs=[np.ones(edges, dtype=np.int32)], stop_costs=[-1], goal_costs=[1]
        )
    from actmap.makespan import RoutingTiming

    with pytest.raises(actmap.InputError, match="positive finite"):
        route_min_makespan(grid, timing=RoutingTiming((0.0,), (1.0,), 0.1))
    with pytest.raises(actmap.InputError, match="timing for 2 robots"):
        route_min_makespan(grid, timing=RoutingTiming((1.0, 1.0), (1.0, 1.0), 0.1))


@pytest.mark.slow
def test_depot_speeds_minimises_seconds_end_to_end(tmp_path: Path) -> None:
    scenario = load_scenario(SCENARIOS / "depot-speeds.yaml")
    result = plan_scenario(scenario, "makespan", out_dir=tmp_path / "s")
    assert result.valid, result.report["reason"]
    assert _valid_on_disk(tmp_path / "s").valid
    report = json.loads((tmp_path / "s" / "report.json").read_text())
    assert report["routing"]["objective"] == "seconds"
    assert report["schedule_ok"]
    # The bound in seconds is an extra key; the pinned ones stay ints in steps.
    bounds = report["bounds"]
    assert isinstance(bounds["makespan"], int) and isinstance(bounds["makespan_s"], float)
    assert 0 < bounds["makespan_s"] <= report["makespan_s"]
    # The same fleet routed by steps (the speeds kept for the schedule).
    by_steps = plan_scenario(scenario, "makespan", objective="steps")
    assert by_steps.report["routing"]["objective"] == "steps"
    assert "makespan_s" not in by_steps.report["bounds"]
    assert report["makespan_s"] < by_steps.report["makespan_s"]


def _route_seconds(grid, route, robot: int, timing) -> float:
    """The seconds model of makespan.py written out for the 1-row corridor of _line_grid
    (cell centres 3 px = 0.3 m apart): drive at the robot's speed between consecutive cells,
    per stop its stop time + actuation time x goals, then the drive on to its finish."""
    cells = [int(grid.robots[robot].start)] + [c for c, _ in route.stops]
    finish = timing.finishes[robot] if timing.finishes else -1
    if finish >= 0:
        cells.append(finish)
    drive = sum(abs(a - b) for a, b in zip(cells, cells[1:])) * 0.3 / timing.speeds[robot]
    dwell = sum(
        timing.stop_time(robot) + timing.actuation_times[robot] * len(g) for _, g in route.stops
    )
    return drive + dwell


def test_stop_times_and_finishes_are_part_of_the_routes_seconds() -> None:
    from actmap.makespan import RoutingTiming, finish_cells

    grid = _line_grid([(1, 0), (34, 0)])
    # r0 returns to its start (pixel (1, 1): cell 0), r1 ends at cell 6; r1 dwells for free.
    timing = RoutingTiming(
        (1.0, 0.5), (2.0, 0.0), 0.1, ((1, 1), (1, 34)), (1, 1), (3.0, 0.5), ((1, 1), (2, 19))
    )
    assert finish_cells(grid, timing) == (0, 6)
    routes = route_min_makespan(grid, timing=timing)
    assert sum(len(g) for r in routes.routes for _, g in r.stops) == 12
    timing = dataclasses.replace(timing, finishes=(0, 6))
    model = [_route_seconds(grid, r, k, timing) for k, r in enumerate(routes.routes)]
    assert [r.seconds for r in routes.routes] == pytest.approx(model)
    assert routes.makespan_s == pytest.approx(max(model))
    # Free dwell is allowed; a negative or NaN stop time is not.
    for bad in (-1.0, float("nan")):
        with pytest.raises(actmap.InputError, match="stop times must be finite numbers >= 0"):
            route_min_makespan(grid, timing=dataclasses.replace(timing, stop_times=(bad, 0.0)))
    with pytest.raises(actmap.InputError, match="off the map"):
        finish_cells(grid, dataclasses.replace(timing, finishes=(), finish_pixels=((9, 9), None)))


def test_a_slow_robot_reaching_everything_keeps_only_what_balances() -> None:
    from actmap.makespan import RoutingTiming

    # Both at the corridor's left end. r0 reaches all 12 goals from where it stands but takes
    # 5 s per goal; r1 reaches 1 px, drives 0.3 s per cell and takes 1 s per goal. Alone, r1
    # needs 3.3 s + 12 s; the best split leaves the 2 farthest goals to r0 (10 s) and r1 ends
    # at 2.7 s + 10 s. Charging r0 for every goal its stop reaches would price its stop at 60 s
    # (and giving it every goal it reaches, as before issue 20, makes the makespan 60 s).
    occupied = np.zeros((3, 36), dtype=bool)
    models = [actmap.RobotModel("uv", 0, (1, 1), 40), actmap.RobotModel("mop", 0, (1, 1), 1)]
    grid = actmap.waypoint_grid(occupied, actmap.actuation_maps(occupied, models), 3)
    timing = RoutingTiming((1.0, 1.0), (5.0, 1.0), 0.1, ((1, 1), (1, 1)), (40, 1))
    routes = route_min_makespan(grid, timing=timing)
    count = [sum(len(g) for _, g in r.stops) for r in routes.routes]
    assert sum(count) == 12 and count[0] == 2
    assert routes.makespan_s == pytest.approx(12.7)
    model = [_route_seconds(grid, r, k, timing) for k, r in enumerate(routes.routes)]
    assert [r.seconds for r in routes.routes] == pytest.approx(model)


def test_a_stop_token_ends_the_routing() -> None:
    from actmap import planning

    grid = build_geometry(load_scenario(SCENARIOS / "corridor-low.yaml"), silent).grid
    token = planning.StopToken()
    token.stop()
    with pytest.raises(actmap.PlanningError):
        route_min_makespan(grid, stop=token, time_limit=30.0)
