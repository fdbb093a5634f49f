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


def tiny_grid(seed: int, reach: tuple[int, int] = (2, 4)):
    """A random map with point robots that reach 2-3 px around them (``reach``: the range of
    radii, end excluded), spacing 3 px: one robot on 6 x 9 px (2 x 3 cells) or two on 3 x 9 px
    (1 x 3 cells), at most 3 goals, so that every plan up to the needed number of actions can
    be listed."""
    occupied, robots = _tiny_inputs(seed, reach)
    return actmap.waypoint_grid(occupied, actmap.actuation_maps(occupied, robots), 3)


def best_plans(grid, max_length: int) -> tuple[int, int, int]:
    """Exhaustive search over every plan of the grid's full task with at most ``max_length``
    actions (actuating an already actuated goal is left out: it adds no ordering, since no
    action reads or deletes ``actuated``). Each plan reaching the goal is validated and
    parallelised by the project's own modules. Returns (smallest makespan, smallest length,
    number of plans)."""
    text, model = coverage_task(grid)
    del text
    names = [r.pddl_name for r in grid.robots]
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
    goals = {int(g) for g, bad in zip(np.asarray(grid.goals).tolist(), grid.unfeasible) if not bad}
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
                search(
                    at[:r] + [there] + at[r + 1 :],
                    done,
                    plan + [f"(navigate {names[r]} {wp(here)} {wp(there)})"],
                )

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
    # Each argument on its own, not only the largest (the reported one) of them.
    assert makespan >= bounds.load_makespan and makespan >= bounds.farthest_goal
    assert bounds.lp_makespan is None or makespan >= bounds.lp_makespan - 1e-6
    assert length >= bounds.load_length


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
    # four navigations (makespan 9); the LP proves it and so does the load bound (8 goals priced
    # 2, the two start goals 1, over 2 robots), the farthest goal alone only 5. The length: 10
    # goals + 8 priced navigations (the best plan's), where the farthest goal gives 4.
    b = task_lower_bounds(10, path_task(10, [0, 9]), range(10))
    assert (b.makespan, b.length) == (9, 18)
    assert b.farthest_goal == 5 and b.load_makespan == 9 and b.lp_makespan == pytest.approx(9)
    assert (
        b.method == "makespan: load (priced stops over the robots); "
        "length: goals + priced navigations"
    )
    assert b.report() == {"makespan": 9, "length": 18, "method": b.method}


def test_load_bound_alone_when_the_lp_gets_no_time() -> None:
    # One robot at the end of a path of 12: the farthest goal is 11 steps away (makespan >= 12),
    # the load bound sees the 12 stops and 11 navigations every plan needs (23, the optimum).
    b = task_lower_bounds(12, path_task(12, [0]), range(12), time_limit=0.0)
    assert (b.makespan, b.length) == (23, 12 + 11)
    assert b.farthest_goal == 12 and b.lp_makespan is None
    assert b.method.startswith("makespan: load (priced stops over the robots) (LP too large")


def test_farthest_goal_wins_where_one_stop_reaches_everything() -> None:
    # A path of 8 whose far end reaches all goals: one stop after 7 navigations (makespan 8);
    # the load bound sees one stop (2) only.
    edges = np.array([[v, v + 1] for v in range(7)], dtype=np.int32)
    reach = np.array([[7, g] for g in range(8)], dtype=np.int32)
    b = task_lower_bounds(8, [RobotGraph(edges, reach, 0)], range(8), time_limit=0.0)
    assert (b.makespan, b.load_makespan, b.farthest_goal) == (8, 2, 8)
    assert b.method.startswith("makespan: farthest goal")


def test_no_goals_no_bound() -> None:
    assert task_lower_bounds(3, path_task(3, [0]), []).report()["makespan"] == 0


def test_the_bound_in_seconds() -> None:
    from actmap.makespan import RoutingTiming

    # A 1 x 12-cell corridor (spacing 3 px at 0.1 m/px), one point robot at col 1 reaching 1 px:
    # the farthest goal's centre (col 34) is 33 px away, 32 px beyond the reach: 3.2 m at
    # 0.5 m/s = 6.4 s, + 2 s to actuate; the load: 12 goals x 2 s = 24 s for the one robot;
    # the stops: centres 3 px apart, so each stand reaches one goal and the robot drives at
    # least 3 - 2 x 1 px (0.2 s) before each of the 11 goals after its first: 26.2 s.
    occupied = np.zeros((3, 36), dtype=bool)
    robot = actmap.RobotModel("r0", 0, (1, 1), 1)
    grid = actmap.waypoint_grid(occupied, actmap.actuation_maps(occupied, [robot]), 3)
    timing = RoutingTiming((0.5,), (2.0,), 0.1, ((1, 1),), (1,))
    b = lower_bounds(grid, timing=timing)
    assert (b.dwell_s, b.stops_s) == (pytest.approx(24.0), pytest.approx(26.2))
    assert b.makespan_s == pytest.approx(26.2)
    assert b.report()["makespan_s"] == pytest.approx(26.2)
    # Slower actuation elsewhere does not matter, a slow drive does: 6.4 s x 10 + 2 s.
    slow = RoutingTiming((0.05,), (2.0,), 0.1, ((1, 1),), (1,))
    assert lower_bounds(grid, timing=slow).makespan_s == pytest.approx(3.2 / 0.05 + 2.0)
    # Without timing there is no bound in seconds and the report keeps its pinned keys.
    assert "makespan_s" not in lower_bounds(grid).report()
    with pytest.raises(InputError, match="a start and an actuation radius per robot"):
        lower_bounds(grid, timing=RoutingTiming((0.5,), (2.0,), 0.1))


def best_seconds(grid, occupied, robots, timing) -> float:
    """The least makespan in seconds of any schedule of the grid's goals, by exhaustive search,
    under a model at most as slow as the real schedule's: robot r drives straight lines (no
    path is shorter) at its speed between any pixels of its navigable component, stands at a
    pixel within its actuation radius of every goal it actuates there (stop time + actuation
    time per goal), and ends on its finish if it has one; no waits. Every assignment of the
    goals to robots and every order of each robot's goals; per order, the best stands by
    dynamic programming (consecutive goals may share a stand)."""
    import itertools
    import math

    maps = actmap.actuation_maps(occupied, robots)
    goals = [int(g) for g, bad in zip(np.asarray(grid.goals).tolist(), grid.unfeasible) if not bad]
    centres = {g: tuple(grid.centre_pixel(g)) for g in goals}
    stands, reaches = [], []
    for r, robot in enumerate(robots):
        pixels = [tuple(p) for p in np.argwhere(np.asarray(maps[r].navigable)).tolist()]
        radius = robot.effective_actuation_radius
        stands.append(pixels)
        reaches.append(
            {g: [p for p in pixels if math.dist(p, centres[g]) <= radius] for g in goals}
        )

    def robot_time(r: int, order: tuple[int, ...]) -> float:
        speed = timing.speeds[r] / timing.resolution  # px/s
        act, stop = timing.actuation_times[r], timing.stop_time(r)
        finish = timing.finish_pixel(r)
        start = tuple(robots[r].start)
        if not order:
            return 0.0 if finish is None else math.dist(start, finish) / speed
        # best[p]: least time to have actuated order[:i + 1], standing on p
        best = {p: math.dist(start, p) / speed + stop + act for p in reaches[r][order[0]]}
        for g in order[1:]:
            nxt = {}
            for q in reaches[r][g]:
                stay = best.get(q, math.inf) + act
                move = min(t + math.dist(p, q) / speed for p, t in best.items()) + stop + act
                nxt[q] = min(stay, move)
            best = nxt
        if finish is not None:
            return min(t + math.dist(p, finish) / speed for p, t in best.items())
        return min(best.values())

    result = math.inf
    for owners in itertools.product(range(len(robots)), repeat=len(goals)):
        if any(not reaches[r][g] for g, r in zip(goals, owners)):
            continue
        worst = 0.0
        for r in range(len(robots)):
            mine = [g for g, o in zip(goals, owners) if o == r]
            worst = max(worst, min(robot_time(r, p) for p in itertools.permutations(mine)))
        result = min(result, worst)
    return result


def tiny_timed(seed: int, reach: tuple[int, int] = (2, 4)):
    """tiny_grid's maps with a random timing: speeds, actuation times (0 included), stop
    times and, for some robots, a finish on a navigable pixel."""
    from actmap.makespan import RoutingTiming

    grid = tiny_grid(seed, reach)
    rng = np.random.default_rng(100 + seed)
    occupied, robots = _tiny_inputs(seed, reach)
    maps = actmap.actuation_maps(occupied, robots)
    finishes = []
    for r in range(len(robots)):
        pixels = np.argwhere(np.asarray(maps[r].navigable))
        finishes.append(
            tuple(int(v) for v in pixels[rng.integers(len(pixels))]) if rng.random() < 0.5 else None
        )
    timing = RoutingTiming(
        tuple(float(v) for v in rng.uniform(0.05, 1.0, len(robots))),
        tuple(float(v) * (rng.random() < 0.8) for v in rng.uniform(0.5, 5.0, len(robots))),
        0.1,
        tuple(tuple(r.start) for r in robots),
        tuple(r.effective_actuation_radius for r in robots),
        tuple(float(v) for v in rng.uniform(0.0, 3.0, len(robots))),
        tuple(finishes),
    )
    return grid, occupied, robots, timing


def _tiny_inputs(seed: int, reach: tuple[int, int] = (2, 4)):
    """The occupancy and robots of tiny_grid(seed, reach)."""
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
            robots.append(
                actmap.RobotModel(f"r{k}", 0, (int(row), int(col)), int(rng.integers(*reach)))
            )
        maps = actmap.actuation_maps(occupied, robots)
        grid = actmap.waypoint_grid(occupied, maps, 3)
        feasible = int((~np.asarray(grid.unfeasible)).sum())
        if 1 <= feasible <= 3:
            return occupied, robots


@pytest.mark.parametrize("seed", range(12))
def test_no_schedule_of_a_tiny_task_beats_the_bound_in_seconds(seed: int) -> None:
    grid, occupied, robots, timing = tiny_timed(seed)
    bound = lower_bounds(grid, timing=timing).makespan_s
    best = best_seconds(grid, occupied, robots, timing)
    assert np.isfinite(best)
    assert bound is not None and bound <= best + 1e-9


@pytest.mark.parametrize("seed", range(12))
def test_no_schedule_beats_the_stops_bound_where_each_stop_actuates_one_goal(seed: int) -> None:
    # Radii 0-1 px on a 3 px grid: no stand reaches two goals' centres, so the stops bound
    # (a stop and a drive of at least 3 - 2 R px per goal after the first) takes part.
    grid, occupied, robots, timing = tiny_timed(seed, reach=(0, 2))
    bound = lower_bounds(grid, timing=timing)
    best = best_seconds(grid, occupied, robots, timing)
    assert np.isfinite(best)
    assert bound.makespan_s is not None and bound.makespan_s <= best + 1e-9
    assert bound.stops_s is not None and bound.stops_s >= bound.dwell_s - 1e-9


def test_the_stops_bound_counts_a_move_per_cell_of_a_moves_only_grid() -> None:
    from actmap.makespan import RoutingTiming

    # Point robots on a free 12 x 12-cell floor (1 px cells at 1 m/px, 1 m/s), no dwell at
    # all: every goal but the first of each robot is one metre from any other, so the two
    # robots drive at least ceil((144 - 2) / 2) = 71 s. The dwell LP says 0, the farthest goal
    # only the diagonal's length.
    occupied = np.zeros((12, 12), dtype=bool)
    robots = [actmap.RobotModel("a", 0, (0, 0), 0), actmap.RobotModel("b", 0, (11, 11), 0)]
    grid = actmap.waypoint_grid(occupied, actmap.actuation_maps(occupied, robots), 1)
    timing = RoutingTiming(
        (1.0, 1.0), (0.0, 0.0), 1.0, ((0, 0), (11, 11)), (0, 0), (0.0, 0.0), (None, None)
    )
    bound = lower_bounds(grid, timing=timing)
    assert bound.dwell_s == pytest.approx(0.0, abs=1e-6)
    assert bound.stops_s == pytest.approx(71.0, abs=1e-5)
    assert bound.makespan_s == pytest.approx(71.0, abs=1e-5)
    # Goals sharing a centre (or radii reaching two goals) give no hop: the bound falls back.
    wide = RoutingTiming(
        (1.0, 1.0), (0.0, 0.0), 1.0, ((0, 0), (11, 11)), (1, 1), (0.0, 0.0), (None, None)
    )
    assert lower_bounds(grid, timing=wide).stops_s == pytest.approx(0.0, abs=1e-6)


def test_the_seconds_bound_is_close_on_some_tiny_tasks() -> None:
    # Random timings mix drive and dwell, which the bound's arguments take apart (each is
    # tight alone): within 10 % of the best schedule on some tasks, not on all.
    close = 0
    for seed in range(12):
        grid, occupied, robots, timing = tiny_timed(seed)
        bound = lower_bounds(grid, timing=timing).makespan_s
        close += bound >= 0.9 * best_seconds(grid, occupied, robots, timing)
    assert close >= 4


def test_the_dwell_bound_splits_goals_by_seconds_per_goal() -> None:
    from actmap.bounds import _dwell_bound

    # Robot 0 reaches all 10 goals at 5 s each, robot 1 only the last 4 at 1 s each: the best
    # split gives robot 1 its 4 (4 s) and robot 0 the other 6 (30 s): T = 30. The team's
    # cheapest dwell summed over the robots says only (6 x 5 + 4 x 1) / 2 = 17.
    reached = np.zeros((2, 10), dtype=bool)
    reached[0] = True
    reached[1, 6:] = True
    assert _dwell_bound(reached, np.array([5.0, 1.0])) == pytest.approx(30.0)
    # Robot 1 reaching everything: 5 T / 5 + T / 1 = 10 goals -> T = 50 / 6.
    reached[1] = True
    assert _dwell_bound(reached, np.array([5.0, 1.0])) == pytest.approx(50 / 6)
    # A robot that dwells for free takes everything it reaches.
    assert _dwell_bound(reached, np.array([5.0, 0.0])) == pytest.approx(0.0, abs=1e-5)


def test_the_native_distances_match_a_plain_breadth_first_search() -> None:
    from collections import deque

    from actmap.bounds import _distances

    for seed in range(6):
        grid = tiny_grid(seed)
        robots = [RobotGraph(r.edges, r.reach, int(r.start)) for r in grid.robots]
        n = grid.cell_rows * grid.cell_cols
        got = _distances(n, robots)
        for k, robot in enumerate(robots):
            dist = [-1] * n
            dist[robot.start] = 0
            queue = deque([robot.start])
            while queue:
                v = queue.popleft()
                for a, b in np.asarray(robot.edges).tolist():
                    for x, y in ((a, b), (b, a)):
                        if x == v and dist[y] < 0:
                            dist[y] = dist[v] + 1
                            queue.append(y)
            assert got[k].tolist() == dist
    with pytest.raises(InputError, match="outside"):
        _distances(3, [RobotGraph(np.array([[0, 7]], dtype=np.int32), np.zeros((0, 2)), 0)])


def test_goals_no_robot_reaches_are_refused() -> None:
    edges = np.array([[0, 1]], dtype=np.int32)
    reach = np.array([[0, 0], [2, 2]], dtype=np.int32)  # cell 2 is not connected to the start
    with pytest.raises(InputError, match="goal cell 2"):
        task_lower_bounds(3, [RobotGraph(edges, reach, 0)], [0, 2])
    with pytest.raises(InputError, match="0..2"):
        task_lower_bounds(3, [RobotGraph(edges, reach, 0)], [5])


def test_hostile_reach_and_goals_get_typed_errors() -> None:
    edges = np.array([[0, 1]], dtype=np.int32)
    # An id that int32 would wrap into range is refused before any conversion.
    wrapped = np.array([[0, 2**32]], dtype=np.int64)
    with pytest.raises(InputError, match="outside 0..2"):
        task_lower_bounds(3, [RobotGraph(edges, wrapped, 0)], [0])
    with pytest.raises(InputError, match="outside 0..2"):
        task_lower_bounds(3, [RobotGraph(edges, np.array([[0, 3]], dtype=np.int32), 0)], [0])
    with pytest.raises(InputError, match="twice"):
        task_lower_bounds(3, [RobotGraph(edges, np.array([[0, 0]], dtype=np.int32), 0)], [0, 0])


def test_prices_do_not_depend_on_the_order_of_the_pairs() -> None:
    """The waypoint grid gives a robot's pairs cell by cell; any order (and repeats) must give
    the same bounds, LP included."""
    rng = np.random.default_rng(5)
    n = 12
    edges = np.array([[v, v + 1] for v in range(n - 1)], dtype=np.int32)
    reach = np.array(
        [[c, g] for c in range(n) for g in range(max(0, c - 2), min(n, c + 3))], dtype=np.int32
    )
    grouped = task_lower_bounds(
        n, [RobotGraph(edges, reach, 0), RobotGraph(edges, reach, 7)], range(n)
    )
    shuffled = np.concatenate([reach, reach[:9]])[rng.permutation(len(reach) + 9)]
    mixed = task_lower_bounds(
        n, [RobotGraph(edges, shuffled, 0), RobotGraph(edges, reach, 7)], range(n)
    )
    assert (mixed.makespan, mixed.length, mixed.method, mixed.lp_makespan) == (
        grouped.makespan,
        grouped.length,
        grouped.method,
        grouped.lp_makespan,
    )
    assert (mixed.load_makespan, mixed.load_length) == (grouped.load_makespan, grouped.load_length)
