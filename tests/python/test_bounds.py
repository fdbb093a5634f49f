"""The lower bounds of ``actmap.bounds``: valid (no plan beats them, by exhaustive search over
the plans of tiny tasks, judged by the validator and parallelised by ``parallel_plan``), tight
on some, and typed errors on tasks without plans."""

from __future__ import annotations

import actmap
import numpy as np
import pytest
from actmap import validation
from actmap._errors import InputError
from actmap.bounds import RobotGraph, lower_bounds, task_lower_bounds
from actmap.coverage import coverage_task
from actmap.mapm import DOMAIN_PATH
from actmap.parallel_plan import parallelise, plan_effects

DOMAIN = validation.parse_domain(DOMAIN_PATH.read_text())


def tiny_grid(seed: int):
    """A random map with point robots that reach 2-3 px around them, spacing 3 px: one robot on
    6 x 9 px (2 x 3 cells) or two on 3 x 9 px (1 x 3 cells), at most 3 goals, so that every
    plan up to the needed number of actions can be listed."""
    rng = np.random.default_rng(seed)
    shape = (6, 9) if seed % 2 == 0 else (3, 9)
    while True:
        occupied = rng.random(shape) < 0.25
        free = np.argwhere(~occupied)
        if len(free) < 2:
            continue
        robots = []
        for k in range(1 + seed % 2):
            row, col = free[rng.integers(len(free))]
            robots.append(actmap.RobotModel(f"r{k}", 0, (int(row), int(col)),
                                            int(rng.integers(2, 4))))
        maps = actmap.actuation_maps(occupied, robots)
        grid = actmap.waypoint_grid(occupied, maps, 3)
        feasible = int((~np.asarray(grid.unfeasible)).sum())
        if 1 <= feasible <= 3:
            return grid


def best_plans(grid, max_length: int) -> tuple[int, int, int]:
    """Exhaustive search over every plan of the grid's full task with at most ``max_length``
    actions (actuating an already actuated goal is left out: it adds no ordering, since no
    action reads or deletes ``actuated``). Each plan reaching the goal is validated and
    parallelised by the project's own modules. Returns (smallest makespan, smallest length,
    number of plans)."""
    text, model = coverage_task(grid)
    del text
    names = [r.name.lower() for r in grid.robots]
    wp = grid.waypoint_name
    moves = []
    for robot in grid.robots:
        adjacency: dict[int, list[int]] = {}
        for a, b in np.asarray(robot.edges).tolist():
            adjacency.setdefault(a, []).append(b)
            adjacency.setdefault(b, []).append(a)
        reach: dict[int, list[int]] = {}
        for c, g in np.asarray(robot.reach).tolist():
            reach.setdefault(c, []).append(g)
        moves.append((adjacency, reach))
    goals = {int(g) for g, bad in zip(np.asarray(grid.goals).tolist(), grid.unfeasible)
             if not bad}
    best = [10**9, 10**9, 0]

    def finish(plan: list[str]) -> None:
        verdict = validation.validate(DOMAIN, model, plan)
        assert verdict.valid, verdict.reason
        makespan = parallelise(plan_effects(DOMAIN, plan)).makespan
        best[0] = min(best[0], makespan)
        best[1] = min(best[1], len(plan))
        best[2] += 1

    def search(at: list[int], done: frozenset, plan: list[str]) -> None:
        if goals <= done:
            finish(plan)
            return  # more actions never lower the makespan or the length
        if len(plan) == max_length:
            return
        for r, (adjacency, reach) in enumerate(moves):
            here = at[r]
            for g in reach.get(here, []):
                if g in goals and g not in done:
                    search(at, done | {g}, plan + [f"(actuate {names[r]} {wp(here)} {wp(g)})"])
            for there in adjacency.get(here, []):
                search(at[:r] + [there] + at[r + 1:], done,
                       plan + [f"(navigate {names[r]} {wp(here)} {wp(there)})"])

    search([int(r.start) for r in grid.robots], frozenset(), [])
    return best[0], best[1], best[2]


@pytest.mark.parametrize("seed", range(12))
def test_no_plan_of_a_tiny_task_beats_the_bounds(seed: int) -> None:
    grid = tiny_grid(seed)
    bounds = lower_bounds(grid)
    # Plans up to this length hold every plan shorter than the length bound, and every plan
    # whose makespan is below the makespan bound (each robot makes fewer than that many
    # navigations, and each goal needs one actuation).
    robots = len(grid.robots)
    goals = int((~np.asarray(grid.unfeasible)).sum())
    depth = max(bounds.length, robots * max(bounds.makespan - 1, 0) + goals) + 1
    makespan, length, count = best_plans(grid, depth)
    assert count > 0, "the exhaustive search found no plan at all"
    assert makespan >= bounds.makespan
    assert length >= bounds.length


def test_the_bounds_are_tight_on_some_tiny_tasks() -> None:
    tight_makespan = tight_length = 0
    for seed in range(12):
        grid = tiny_grid(seed)
        bounds = lower_bounds(grid)
        makespan, length, _ = best_plans(grid, bounds.length + 3)
        tight_makespan += makespan == bounds.makespan
        tight_length += length == bounds.length
    assert tight_makespan >= 3
    assert tight_length >= 3


def path_task(n: int, starts: list[int]) -> list[RobotGraph]:
    edges = np.array([[v, v + 1] for v in range(n - 1)], dtype=np.int32).reshape(-1, 2)
    reach = np.array([[v, v] for v in range(n)], dtype=np.int32)
    return [RobotGraph(edges, reach, s) for s in starts]


def test_bounds_of_a_path_with_robots_at_both_ends() -> None:
    # Ten goals, one per cell, robots at both ends: the best plan gives each robot five stops and
    # four navigations (makespan 9); the LP proves it, the farthest goal alone only 5. The length
    # bound is 10 goals + 4 navigations to the farthest goal (the best plan has 8).
    b = task_lower_bounds(10, path_task(10, [0, 9]), range(10))
    assert (b.makespan, b.length) == (9, 14)
    assert b.farthest_goal == 5 and "makespan: LP" in b.method
    assert b.report() == {"makespan": 9, "length": 14, "method": b.method}


def test_farthest_goal_bound_alone_when_the_lp_gets_no_time() -> None:
    # One robot at the end of a path of 12: the farthest goal is 11 steps away (makespan >= 12).
    b = task_lower_bounds(12, path_task(12, [0]), range(12), time_limit=0.0)
    assert (b.makespan, b.length) == (12, 12 + 11)
    assert b.method.startswith("makespan: farthest goal (LP too large or unfinished)")


def test_no_goals_no_bound() -> None:
    assert task_lower_bounds(3, path_task(3, [0]), []).report()["makespan"] == 0


def test_goals_no_robot_reaches_are_refused() -> None:
    edges = np.array([[0, 1]], dtype=np.int32)
    reach = np.array([[0, 0], [2, 2]], dtype=np.int32)  # cell 2 is not connected to the start
    with pytest.raises(InputError, match="goal cell 2"):
        task_lower_bounds(3, [RobotGraph(edges, reach, 0)], [0, 2])
    with pytest.raises(InputError, match="0..2"):
        task_lower_bounds(3, [RobotGraph(edges, reach, 0)], [5])
