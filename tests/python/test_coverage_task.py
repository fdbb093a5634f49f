"""A robot's grounded task built straight from the waypoint grid (actmap.coverage.robot_task)
is the task that parsing and grounding its PDDL text gives: same facts (names and order), same
operators (names, order, preconditions and effects), same initial state and goal; on several
maps, disk and line-of-sight robots, pruned and whole facts, unreachable and empty goals. Plans
of pruned tasks are plans of the whole ones, and a run's agents/<robot>.pddl is the robot's
task, of which its plan is a plan."""

from __future__ import annotations

import errno
from pathlib import Path

import actmap
import actmap.robot_plans
import numpy as np
import pytest
from actmap import planning
from actmap.coverage import problem_text, robot_facts, robot_task
from actmap.goal_agenda import GoalAgenda, solve_agendas
from conftest import DATA, building

DOMAIN = (DATA / "domains" / "coverage.pddl").read_text()


def _same(direct: planning.Task, parsed: planning.Task) -> None:
    assert direct.fact_names == parsed.fact_names
    assert direct.operator_names == parsed.operator_names
    assert direct.init == parsed.init
    assert direct.goal == parsed.goal and direct.negative_goal == parsed.negative_goal
    assert direct.warnings == parsed.warnings
    for op in range(direct.num_operators):
        assert direct.operator(op) == parsed.operator(op), direct.operator_name(op)


def _grids() -> list[actmap.WaypointGrid]:
    out = []
    occ = building(120, 160, 40, seed=5)
    robots = [
        actmap.RobotModel("Big", 4, (20, 20), 6),
        actmap.RobotModel("small", 1, (100, 140)),
        actmap.RobotModel("seer", 1, (60, 80), 12, line_of_sight=True),
    ]
    for spacing in (5, 9):
        out.append(actmap.waypoint_grid(occ, actmap.actuation_maps(occ, robots), spacing))
    wall = np.zeros((40, 40), dtype=bool)
    wall[0, :] = wall[-1, :] = wall[:, 0] = wall[:, -1] = True
    wall[:, 19:21] = True
    wall[18:22, 19:21] = False
    seeing = [
        actmap.RobotModel("l", 2, (10, 10), 8, line_of_sight=True),
        actmap.RobotModel("r", 2, (30, 30), 8, line_of_sight=True),
    ]
    out.append(actmap.waypoint_grid(wall, actmap.actuation_maps(wall, seeing, connectivity=4), 3))
    return out


@pytest.mark.parametrize("grid_index", range(3))
def test_direct_task_is_the_parsed_text(grid_index: int) -> None:
    grid = _grids()[grid_index]
    all_goals = np.asarray(grid.goals)
    compared = 0
    for r, cells in enumerate(grid.robots):
        feasible = all_goals[np.asarray(cells.feasible, dtype=bool)]
        for goals in (feasible, feasible[::4], feasible[:1], all_goals, all_goals[:0]):
            for margin in (None, 0, 3):
                facts = robot_facts(grid, r, goals, margin=margin)
                text = problem_text(grid, f"p-{cells.name}", [facts], goals)
                _same(robot_task(grid, facts, goals), planning.Task.from_pddl(DOMAIN, text))
                compared += 1
    assert compared == 3 * 5 * len(grid.robots)


def test_pruned_tasks_keep_the_plans_valid_in_the_full_task() -> None:
    grid = _grids()[0]
    domain = actmap.validation.parse_domain(DOMAIN)
    all_goals = np.asarray(grid.goals)
    for r, cells in enumerate(grid.robots):
        # A few goals at the top of the map: the cells far below them can matter to no plan.
        goals = all_goals[np.asarray(cells.feasible, dtype=bool)][:6]
        full = actmap.single_robot_problem(grid, r, goals)
        for margin in (0, 2):
            facts = robot_facts(grid, r, goals, margin=margin)
            assert len(facts.edges) < len(cells.edges)  # something was pruned
            result = planning.solve(robot_task(grid, facts, goals))
            assert result.status == "solved"
            plan = [str(a) for a in result.plan]
            assert actmap.validate(domain, full, plan).valid


def test_hostile_arguments_are_typed_errors() -> None:
    grid = _grids()[2]
    facts = robot_facts(grid, 0)
    with pytest.raises(actmap.RobotError, match="robot index 7"):
        robot_facts(grid, 7)
    with pytest.raises(actmap.GridError, match="cell id 99999"):
        robot_task(grid, facts, [99999])
    with pytest.raises(actmap.GridError, match="cell id -3"):
        robot_facts(grid, 0, [-3], margin=1)
    with pytest.raises(actmap.GridError, match="listed twice"):
        robot_task(grid, facts, [int(grid.goals[0])] * 2)
    with pytest.raises(actmap.InputError, match="margin"):
        robot_facts(grid, 0, [int(grid.goals[0])], margin=-1)
    with pytest.raises(ValueError, match="1-D"):
        actmap._core.coverage_task(grid, facts, np.zeros((2, 2), dtype=np.int32))
    with pytest.raises(actmap.InputError, match="robot index"):
        robot_facts(grid, "l")
    with pytest.raises(actmap.InputError, match="integers"):
        robot_task(grid, facts, [2.7])
    with pytest.raises(actmap.GridError, match="cell id -1"):
        robot_task(grid, facts, np.array([-1]))
    with pytest.raises(actmap.InputError, match="RobotFacts"):
        robot_task(grid, grid.robots[0], [])
    with pytest.raises(actmap.InputError, match="margin"):
        robot_facts(grid, 0, [], margin=1.5)
    with pytest.raises(actmap.InputError, match="WaypointGrid"):
        robot_facts("grid", 0)
    with pytest.raises(actmap.GridError, match="problem name"):
        problem_text(grid, "bad name", [facts], [])
    # A file the system refuses is its OSError, errno and file name set, as open() raises it.
    with pytest.raises(FileNotFoundError) as missing:
        actmap.coverage.write_problem("/nonexistent-dir/x.pddl", grid, "x", [facts], [])
    assert missing.value.filename == "/nonexistent-dir/x.pddl"
    with pytest.raises(OSError) as full:  # Linux: every write to /dev/full is ENOSPC
        actmap.coverage.write_problem("/dev/full", grid, "x", [facts], list(grid.goals))
    assert full.value.errno == errno.ENOSPC


def test_a_run_writes_each_robots_task_and_plans_it(tmp_path: Path) -> None:
    """agents/<robot>.pddl is the robot's task (its whole cell graph, its goals); its final plan
    is a plan of it, and so is the plan the search found on the pruned copies of its goal
    agenda's parts."""
    result = actmap.plan_scenario(
        DATA / "scenarios" / "depot-los.yaml", out_dir=tmp_path / "o", improve=False
    )
    assert result.valid
    grid = result.grid
    for name, (index, goals) in result.pddl.agents.items():
        text = (tmp_path / "o" / "agents" / f"{name}.pddl").read_text()
        assert text == result.agent_problems[name]
        assert text == actmap.single_robot_problem(grid, index, goals)
        if result.agent_plans.get(name):
            assert actmap.validate(DOMAIN, text, result.agent_plans[name]).valid
            pruned = robot_facts(grid, index, goals, margin=actmap.robot_plans.PRUNE_MARGIN)
            assert len(pruned.edges) < len(grid.robots[index].edges)
            agenda = GoalAgenda(grid, index, goals, margin=actmap.robot_plans.PRUNE_MARGIN)
            (searched,) = solve_agendas([agenda])
            assert searched.plan.lines() == result.agent_plans[name]
            if len(agenda.parts) == 1:
                one = planning.solve(robot_task(grid, pruned, goals))
                assert [str(a) for a in one.plan] == result.agent_plans[name]


def test_coverage_init_answers_as_the_parsed_init() -> None:
    """The validator's compact initial state (CoverageInit) holds exactly the atoms of the
    problem text: each of them, and none of many near misses."""
    from actmap.validation import parse_domain, parse_problem

    grid = _grids()[0]
    model = actmap.coverage.coverage_model(grid, name="c")
    parsed = parse_problem(actmap.coverage_problem(grid, name="c"), parse_domain(DOMAIN))
    assert len(model.init) == len(parsed.init) > 1000
    assert all(atom in model.init for atom in parsed.init)
    rng = np.random.default_rng(3)
    atoms = list(parsed.init)
    names = ["big", "small", "seer", "nobody"]
    misses = 0
    for k in rng.integers(0, len(atoms), 3000).tolist():
        atom = atoms[k]
        for near in (
            atom[:1] + atom[1:2] + atom[:1:-1],  # arguments reversed
            atom[:1] + (names[k % 4],) + atom[2:],  # another robot
            atom[:2] + ("wp_999_0",) + atom[3:],  # a cell outside the grid
            atom[:2] + ("w0",) + atom[3:],
            atom[:-1],
            atom + ("x",),
            ("reachable" if atom[0] == "connected" else "connected",) + atom[1:],
        ):
            assert (near in model.init) == (near in parsed.init), near
            misses += near not in parsed.init
    assert misses > 10000
