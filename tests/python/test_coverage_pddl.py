"""PDDL generation: the generated facts agree with EC (checked by parsing the text and a plain
BFS written here), determinism, the single-robot rules, errors and speed."""

from __future__ import annotations

import re
from collections import defaultdict, deque
from pathlib import Path

import actmap
import actmap.mapm
import numpy as np
import pytest
from conftest import DATA, PAPER, building

FACT = re.compile(r"^\s*\((at|connected|reachable) (\S+) (\S+)(?: (\S+))?\)$", re.MULTILINE)
GOAL = re.compile(r"\(actuated (\S+)\)")


def parse(text: str) -> dict:
    """Facts of a generated problem, read from the text only."""
    init = text[text.index("(:init") : text.index("(:goal")]
    at: dict[str, str] = {}
    connected: dict[str, dict[str, set[str]]] = defaultdict(lambda: defaultdict(set))
    reachable: dict[str, dict[str, set[str]]] = defaultdict(lambda: defaultdict(set))
    for kind, robot, a, b in FACT.findall(init):
        if kind == "at":
            at[robot] = a
        elif kind == "connected":
            connected[robot][a].add(b)
        else:
            reachable[robot][b].add(a)
    objects = text[text.index("(:objects") : text.index("(:init")]
    robots = objects.split("\n")[1].split(" - robot")[0].split()
    waypoints = set(objects.split(" - robot")[1].replace("- waypoint)", "").split())
    goals = GOAL.findall(text[text.index("(:goal") :])
    return {
        "at": at,
        "connected": connected,
        "reachable": reachable,
        "robots": robots,
        "waypoints": waypoints,
        "goals": goals,
    }


def achievable(facts: dict, robot: str) -> set[str]:
    """Goals the robot can actuate: BFS over `connected` from `at`, then `reachable`."""
    seen = {facts["at"][robot]}
    queue = deque(seen)
    while queue:
        u = queue.popleft()
        for v in facts["connected"][robot][u]:
            if v not in seen:
                seen.add(v)
                queue.append(v)
    return {g for g, sources in facts["reachable"][robot].items() if sources & seen}


@pytest.fixture(scope="module")
def corridor() -> actmap.WaypointGrid:
    m = actmap.load_map(DATA / "maps" / "longCorridor.png", resolution=0.1)
    radii, starts = PAPER["longCorridor"]
    robots = [
        actmap.RobotModel(f"robot{i}", r, m.world_to_pixel(*xy))
        for i, (r, xy) in enumerate(zip(radii, starts))
    ]
    return actmap.waypoint_grid(m, actmap.actuation_maps(m, robots), 10)


def test_full_problem_agrees_with_estimated_costs(corridor: actmap.WaypointGrid) -> None:
    text = actmap.coverage_problem(corridor)
    facts = parse(text)
    assert facts["robots"] == [r.name for r in corridor.robots]
    names = [corridor.waypoint_name(int(g)) for g in corridor.goals]
    for r in corridor.robots:
        reach = achievable(facts, r.name)
        for name, ec in zip(names, r.estimated_cost.tolist()):
            assert (ec >= 0) == (name in reach), (r.name, name, ec)
    # Goal = all goals feasible for some robot, in cell id order.
    expected = [n for n, u in zip(names, corridor.unfeasible.tolist()) if not u]
    assert facts["goals"] == expected
    # Every mentioned waypoint is declared, every declared one is mentioned.
    mentioned = set(facts["goals"]) | set(facts["at"].values())
    for robot in facts["robots"]:
        mentioned |= set(facts["connected"][robot])
        for g, sources in facts["reachable"][robot].items():
            mentioned |= sources | {g}
    assert mentioned == facts["waypoints"]
    # connected is symmetric
    for robot in facts["robots"]:
        for a, targets in facts["connected"][robot].items():
            for b in targets:
                assert a in facts["connected"][robot][b]


def test_random_maps_agree() -> None:
    rng = np.random.default_rng(1)
    for trial in range(12):
        occ = rng.random((40, 50)) < 0.12
        occ[18:22, :] = False
        robots = [
            actmap.RobotModel("a", 0, (20, 5 + trial), 2),
            actmap.RobotModel("b", 1, (20, 30), 3),
        ]
        maps = actmap.actuation_maps(occ, robots, connectivity=4 if trial % 2 else 8)
        grid = actmap.waypoint_grid(occ, maps, 1 + trial % 5)
        facts = parse(actmap.coverage_problem(grid))
        for r in grid.robots:
            reach = achievable(facts, r.name)
            for g, ec in zip(grid.goals.tolist(), r.estimated_cost.tolist()):
                assert (ec >= 0) == (grid.waypoint_name(g) in reach)


def _thin_walls(rng: np.random.Generator, rows: int, cols: int) -> np.ndarray:
    """A map of 1 px walls (rows, columns, diagonals) with gaps, and a free middle band."""
    occ = np.zeros((rows, cols), dtype=bool)
    for _ in range(6):
        r, c, n = int(rng.integers(0, rows)), int(rng.integers(0, cols)), int(rng.integers(5, 30))
        dr, dc = [(0, 1), (1, 0), (1, 1), (1, -1)][int(rng.integers(0, 4))]
        for i in range(n):
            if 0 <= r + i * dr < rows and 0 <= c + i * dc < cols:
                occ[r + i * dr, c + i * dc] = True
    occ[rows // 2 - 1 : rows // 2 + 2, :] = False
    return occ


def test_line_of_sight_three_ways() -> None:
    # Under line of sight, for every robot and goal: EC feasible <=> the goal is reachable in
    # the generated PDDL text (BFS over its facts, written here) <=> the planner's relaxed
    # exploration of the robot's task reaches it <=> task_cost >= 0; and walls do make a
    # difference (some goal of the disk is lost), so the check is not vacuous.
    domain = actmap.mapm.DOMAIN_PATH.read_text()
    rng = np.random.default_rng(10)
    lost = 0
    scenes = []
    for trial in range(8):
        occ = _thin_walls(rng, 36, 48)
        mid = 36 // 2
        scenes.append(
            (
                occ,
                [("a", 1, (mid, 4 + trial), 7), ("b", 0, (mid, 40), 4)],
                1 + trial % 4,
                4 if trial % 2 else 8,
            )
        )
    wall = np.zeros((60, 60), dtype=bool)
    wall[0, :] = wall[-1, :] = wall[:, 0] = wall[:, -1] = True
    wall[:, 29:31] = True
    scenes.append((wall, [("left", 3, (30, 10), 10), ("right", 3, (30, 50), 10)], 5, 8))
    for occ, specs, spacing, connectivity in scenes:
        grids = {}
        for los in (False, True):
            robots = [actmap.RobotModel(n, r, xy, a, line_of_sight=los) for n, r, xy, a in specs]
            maps = actmap.actuation_maps(occ, robots, connectivity=connectivity)
            grids[los] = actmap.waypoint_grid(occ, maps, spacing)
        grid = grids[True]
        facts = parse(actmap.coverage_problem(grid))
        names = [grid.waypoint_name(int(g)) for g in grid.goals]
        for index, r in enumerate(grid.robots):
            reach = achievable(facts, r.name)
            text = actmap.single_robot_problem(grid, index, grid.goals, require_feasible=False)
            relaxed = actmap.planning.relaxed_plan_costs(
                actmap.planning.Task.from_pddl(domain, text), [f"(actuated {n})" for n in names]
            )
            ec = r.estimated_cost.tolist()
            for k, name in enumerate(names):
                assert (
                    (ec[k] >= 0) == (name in reach) == (relaxed[k] >= 0) == (r.task_cost[k] >= 0)
                ), (r.name, name)
            lost += int(np.count_nonzero(grids[False].robots[index].feasible & ~r.feasible))
        # The wall room: nothing behind the wall is feasible for either robot.
        if occ is wall:
            cols = grid.goal_pixels[:, 1]
            assert not grid.robots[0].feasible[cols > 30].any()
            assert not grid.robots[1].feasible[cols < 29].any()
    assert lost > 0


def test_byte_identical(corridor: actmap.WaypointGrid) -> None:
    first = actmap.coverage_problem(corridor)
    assert first == actmap.coverage_problem(corridor)
    # A grid rebuilt from scratch gives the same bytes.
    m = actmap.load_map(DATA / "maps" / "longCorridor.png", resolution=0.1)
    radii, starts = PAPER["longCorridor"]
    robots = [
        actmap.RobotModel(f"robot{i}", r, m.world_to_pixel(*xy))
        for i, (r, xy) in enumerate(zip(radii, starts))
    ]
    again = actmap.waypoint_grid(m, actmap.actuation_maps(m, robots), 10)
    assert actmap.coverage_problem(again).encode() == first.encode()
    one = actmap.single_robot_problem(corridor, "robot1")
    assert one == actmap.single_robot_problem(again, 1)


def test_single_robot_problem(corridor: actmap.WaypointGrid) -> None:
    robot = corridor.robots[2]
    feasible = corridor.goals[robot.feasible]
    subset = feasible[::7].tolist()
    text = actmap.single_robot_problem(corridor, robot.name, reversed(subset))
    facts = parse(text)
    assert facts["robots"] == [robot.name]
    assert set(facts["at"]) == {robot.name}
    assert set(facts["connected"]) <= {robot.name}
    assert facts["goals"] == [corridor.waypoint_name(g) for g in sorted(subset)]
    assert set(facts["goals"]) <= achievable(facts, robot.name)
    assert "(problem coverage-robot2)" in text
    # Objects: the robot's cells, the waypoints its reach mentions, the goals.
    expected = {corridor.waypoint_name(c) for c in robot.edges.ravel().tolist()}
    expected |= {corridor.waypoint_name(c) for c in robot.reach.ravel().tolist()}
    expected |= {corridor.waypoint_name(robot.start)}
    assert facts["waypoints"] == expected
    default = parse(actmap.single_robot_problem(corridor, 2))
    assert len(default["goals"]) == int(robot.feasible.sum())


def test_single_robot_errors(corridor: actmap.WaypointGrid) -> None:
    biggest = corridor.robots[3]
    infeasible = corridor.goals[~biggest.feasible]
    assert len(infeasible) > 0
    with pytest.raises(actmap.RobotError, match="robot 'robot3'.*not feasible.*wp_"):
        actmap.single_robot_problem(corridor, "robot3", [int(infeasible[0])])
    with pytest.raises(actmap.RobotError, match="robot 'nobody'"):
        actmap.single_robot_problem(corridor, "nobody")
    with pytest.raises(actmap.RobotError, match="index 9"):
        actmap.single_robot_problem(corridor, 9)
    non_goal = sorted(set(range(corridor.cell_rows * corridor.cell_cols)) - set(corridor.goals))
    if non_goal:
        with pytest.raises(actmap.GridError, match="not goal waypoints"):
            actmap.single_robot_problem(corridor, 0, [non_goal[0]])
    with pytest.raises(actmap.GridError, match="not goal waypoints"):
        actmap.single_robot_problem(corridor, 0, [10**6])


def test_robot_names_must_be_pddl_names() -> None:
    """The name rule is checked where robots enter the native core (actuation maps, and the
    waypoint grid when it renames them), so no grid, and no problem, ever holds a bad name."""
    occ = np.zeros((9, 9), dtype=bool)
    good = actmap.actuation_map(occ, 1, (4, 4), name="ok")
    for bad in ["has space", "9lives", "wp_1_2", "WP_1_2", "x" * 129, "été"]:
        with pytest.raises(actmap.RobotError, match="robot '"):
            actmap.actuation_map(occ, 1, (4, 4), name=bad)
        with pytest.raises(actmap.RobotError, match="robot '"):
            actmap.actuation_maps(occ, [actmap.RobotModel(bad, 1, (4, 4))])
        with pytest.raises(actmap.RobotError, match="robot '"):
            actmap.waypoint_grid(occ, [good], 3, names=[bad])
    # One case rule: names that differ only in case are one PDDL object, so one robot.
    with pytest.raises(actmap.RobotError, match="robot 'Ok'.*duplicate"):
        actmap.actuation_maps(
            occ, [actmap.RobotModel("ok", 1, (4, 4)), actmap.RobotModel("Ok", 1, (4, 4))]
        )
    with pytest.raises(actmap.RobotError, match="duplicate"):
        actmap.waypoint_grid(occ, [good, good], 3, names=["Ab", "aB"])


def test_generation_scales_to_a_warehouse_map() -> None:
    """Generation on a 1000 x 1700 px map with over 6,000 goals (its speed is measured in
    benchmarks, not asserted here)."""
    occ = building(1000, 1700, 100, seed=3)
    starts = [(50, 50), (150, 250), (450, 850), (950, 1650)]
    robots = [actmap.RobotModel(f"r{i}", 4 + 3 * i, s) for i, s in enumerate(starts)]
    maps = actmap.actuation_maps(occ, robots)
    grid = actmap.waypoint_grid(occ, maps, 15)
    assert len(grid.goals) >= 6000
    text = actmap.coverage_problem(grid)
    assert text.count("(actuated ") == int((~np.asarray(grid.unfeasible)).sum()) >= 5000


def test_model_is_the_text_parsed(corridor: actmap.WaypointGrid) -> None:
    """coverage_task's model (used to validate without a text round trip) holds exactly what its
    text says, read by the validator's own PDDL reader."""
    from actmap.coverage import coverage_task
    from actmap.validation import parse_domain, parse_problem

    text, model = coverage_task(corridor, name="Corridor-Test")
    assert text == actmap.coverage_problem(corridor, name="Corridor-Test")
    domain = Path(__file__).resolve().parents[2] / "data" / "domains" / "coverage.pddl"
    parsed = parse_problem(text, parse_domain(domain))
    assert parsed.init == model.init and len(model.init) > 1000
    assert parsed.goal == model.goal
    assert parsed.objects == model.objects
    assert parsed.name == model.name


def test_a_stopped_writer_ends_between_blocks(
    corridor: actmap.WaypointGrid, tmp_path: Path
) -> None:
    """A run's PDDL writer takes its stop token: raised (from another thread, on Ctrl-C), the
    writing ends at the next block with PlanningError; not raised, the file is the text."""
    from actmap.coverage import robot_facts, write_problem

    facts = [robot_facts(corridor, k) for k in range(len(corridor.robots))]
    goals = np.asarray(corridor.goals)[~np.asarray(corridor.unfeasible, dtype=bool)]
    stop = actmap.planning.StopToken()
    write_problem(tmp_path / "whole.pddl", corridor, "corridor", facts, goals, stop=stop)
    assert (tmp_path / "whole.pddl").read_text() == actmap.coverage_problem(
        corridor, name="corridor"
    )
    stop.stop()
    with pytest.raises(actmap.PlanningError, match="stopped"):
        write_problem(tmp_path / "stopped.pddl", corridor, "corridor", facts, goals, stop=stop)
