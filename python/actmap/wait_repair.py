"""Schedule repair: a robot that ends last because it waited for another one does that work
later instead.

The routing balances the robots' drive and dwell, but it does not see *when* each robot is
where: two robots may be given neighbouring stops for the same minutes, and the one planned
second in the schedule (``actmap.schedule``) then waits, often for the whole of the other's
dwell. When the robot that finishes last waited (a wait of at least ``min_share`` of the
makespan), the stops of that robot next to where its blocker stood are moved later in its
own route: before its first stop that the schedule starts after the blocker has gone, or at
the end. The robot's plan is rebuilt in that order (the same stops and goals; the paths
between stops that are still neighbours are kept, the others are shortest paths on its cell
graph), the team is scheduled again, and the move is kept only when the makespan falls.
Goals never change robots, so every robot's plan still achieves its own task; the merged plan
is validated again by the caller. At most ``rounds`` moves, each one schedule per candidate.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from . import planning, validation
from .capability_plans import relabel_like
from .coverage_plan import ACTUATE, NAVIGATE, CoveragePlan
from .execution import Execution, plan_execution
from .geometry import Geometry
from .plan_validation import Validation, validate_plans
from .robot_plans import RobotPlans
from .run_clock import StageTimer
from .run_config import MapmConfig, Progress
from .schedule import Segment

__all__ = ["RepairMove", "WaitRepair", "repair_schedule", "repair_waits", "repairs_waits"]

# A wait shorter than this share of the makespan is not worth a re-schedule.
MIN_SHARE = 0.03
ROUNDS = 3


@dataclass(frozen=True)
class RepairMove:
    """One kept move: ``robot``'s ``stops`` (that many, holding ``goals`` goals) moved later,
    after a wait of ``wait_s`` for ``blocker``; the makespan before and after (seconds)."""

    robot: str
    blocker: str
    wait_s: float
    stops: int
    goals: int
    makespan_s_before: float
    makespan_s_after: float

    def to_json(self) -> dict[str, Any]:
        return {
            "robot": self.robot,
            "blocker": self.blocker,
            "wait_s": self.wait_s,
            "stops": self.stops,
            "goals": self.goals,
            "makespan_s_before": self.makespan_s_before,
            "makespan_s_after": self.makespan_s_after,
        }


@dataclass(frozen=True)
class WaitRepair:
    """The robots' plans and their execution after the moves kept (``moves``; the inputs
    themselves when none was)."""

    agent_plans: dict[str, CoveragePlan]
    execution: Execution
    moves: list[RepairMove] = field(default_factory=list)
    schedules: int = 0  # schedules computed for candidates


@dataclass(frozen=True)
class _Stop:
    cell: int
    actions: tuple[tuple[int, int, int], ...]  # (kind, a, b), the stop's actuations
    goals: frozenset[int]


@dataclass(frozen=True)
class _Walk:
    """One robot's plan as leading navigation, then per stop its actuations and the
    navigation to the next stop (the last one's: to where the plan ends)."""

    start: int
    stops: list[_Stop]
    legs: list[list[tuple[int, int, int]]]  # legs[0]: before stop 0; legs[k + 1]: after stop k


def _walk(plan: CoveragePlan, start: int) -> _Walk:
    stops: list[_Stop] = []
    legs: list[list[tuple[int, int, int]]] = [[]]
    steps = list(zip(plan.kinds.tolist(), plan.a.tolist(), plan.b.tolist()))
    k = 0
    while k < len(steps):
        kind, a, b = steps[k]
        if kind == NAVIGATE:
            legs[-1].append((kind, a, b))
            k += 1
            continue
        run = []
        while k < len(steps) and steps[k][0] == ACTUATE and steps[k][1] == a:
            run.append(steps[k])
            k += 1
        stops.append(_Stop(a, tuple(run), frozenset(s[2] for s in run)))
        legs.append([])
    return _Walk(start, stops, legs)


class _Paths:
    """Shortest paths on one robot's cell graph, from a few sources (scipy's BFS in C)."""

    def __init__(self, num_cells: int, edges: np.ndarray) -> None:
        # scipy.sparse on first use only: importing it cost every run (repaired or not) 0.2 s.
        from scipy.sparse import csr_matrix

        e = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
        ones = np.ones(len(e), dtype=np.int8)
        self.graph = csr_matrix((ones, (e[:, 0], e[:, 1])), shape=(num_cells, num_cells))
        self.cache: dict[int, np.ndarray] = {}

    def path(self, a: int, b: int) -> list[tuple[int, int, int]]:
        if a == b:
            return []
        if a not in self.cache:
            from scipy.sparse.csgraph import shortest_path

            _, pred = shortest_path(
                self.graph, directed=False, unweighted=True, indices=a, return_predecessors=True
            )
            self.cache[a] = pred
        pred = self.cache[a]
        cells = [b]
        while cells[-1] != a:
            p = int(pred[cells[-1]])
            if p < 0:
                raise ValueError(f"cell {b} is not connected to cell {a}")
            cells.append(p)
        cells.reverse()
        return [(NAVIGATE, u, v) for u, v in zip(cells, cells[1:])]


def _rebuild(walk: _Walk, order: Sequence[int], paths: _Paths) -> list[tuple[int, int, int]]:
    """The plan visiting ``walk``'s stops in ``order``: a leg of the original plan where it
    joins the same two stops, else a shortest path; it ends where the original ended."""
    original_next = {k: k + 1 for k in range(len(walk.stops))}
    end = walk.legs[-1][-1][2] if walk.legs[-1] else None
    out: list[tuple[int, int, int]] = []
    at, prev = walk.start, -1
    for k in order:
        if (prev == -1 and k == 0) or (prev >= 0 and original_next[prev] == k):
            out.extend(walk.legs[k])
        else:
            out.extend(paths.path(at, walk.stops[k].cell))
        out.extend(walk.stops[k].actions)
        at, prev = walk.stops[k].cell, k
    if prev == len(walk.stops) - 1:
        out.extend(walk.legs[-1])
    elif end is not None:
        out.extend(paths.path(at, end))
    return out


def _position(segs: Sequence[Segment], t: float) -> tuple[float, float] | None:
    for s in segs:
        if s.t0 <= t <= s.t1:
            if s.kind != "navigate" or s.t1 <= s.t0 or len(s.path) < 2:
                return s.path[0]
            # Along the polyline, uniform in time (the robot drives at a constant speed).
            lengths = [math.dist(p, q) for p, q in zip(s.path, s.path[1:])]
            goal = (t - s.t0) / (s.t1 - s.t0) * sum(lengths)
            for (p, q), d in zip(zip(s.path, s.path[1:]), lengths):
                if goal <= d and d > 0:
                    f = goal / d
                    return (p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]))
                goal -= d
            return s.path[-1]
    return segs[-1].path[-1] if segs else None


def repair_waits(
    geo: Geometry,
    agent_plans: dict[str, CoveragePlan],
    execution: Execution,
    stop: planning.StopToken | None = None,
    *,
    rounds: int | None = None,
    min_share: float | None = None,
) -> WaitRepair:
    """The module docstring's repair of ``execution`` (an ok schedule of ``agent_plans``);
    ``rounds`` and ``min_share`` default to the module's ROUNDS and MIN_SHARE."""
    rounds = ROUNDS if rounds is None else rounds
    min_share = MIN_SHARE if min_share is None else min_share
    plans, best = dict(agent_plans), execution
    moves: list[RepairMove] = []
    tried = 0
    robots = {r.name: (k, r) for k, r in enumerate(geo.robots)}
    for _ in range(rounds):
        if stop is not None and stop.stopped:
            break
        move = _one_move(geo, plans, best, robots, min_share, stop)
        if move is None:
            break
        candidates, info = move
        improved = None
        for candidate in candidates:
            tried += 1
            trial = {**plans, info[0]: candidate}
            timed = plan_execution(geo, trial, stop)
            top = improved[1] if improved else best
            if timed.schedule.ok and timed.schedule.makespan_s < top.schedule.makespan_s - 1e-6:
                improved = (trial, timed)
        if improved is None:
            break
        before = best.schedule.makespan_s
        plans, best = improved
        robot, blocker, wait, stops, goals = info
        moves.append(
            RepairMove(robot, blocker, wait, stops, goals, before, best.schedule.makespan_s)
        )
    return WaitRepair(plans, best, moves, tried)


def _one_move(
    geo: Geometry,
    plans: dict[str, CoveragePlan],
    execution: Execution,
    robots: dict[str, tuple[int, Any]],
    min_share: float,
    stop: planning.StopToken | None,
) -> tuple[list[CoveragePlan], tuple[str, str, float, int, int]] | None:
    """Candidate plans of the last robot to finish with its stops next to its longest wait's
    blocker moved later, and (robot, blocker, wait, stops, goals); None: nothing to repair."""
    sched = execution.schedule
    makespan = sched.makespan_s
    ends = {name: segs[-1].t1 for name, segs in sched.robots.items() if segs}
    if not ends or makespan <= 0:
        return None
    name = max(ends, key=lambda n: ends[n])
    if name not in plans or name not in robots:
        return None
    segs = sched.robots[name]
    waits = [s for s in segs if s.kind == "wait" and s.t1 - s.t0 >= min_share * makespan]
    if not waits:
        return None
    wait = max(waits, key=lambda s: s.t1 - s.t0)
    after = [s for s in segs if s.kind == "actuate" and s.t0 >= wait.t1 - 1e-9]
    if not after:
        return None
    index, robot = robots[name]
    walk = _walk(plans[name], int(geo.grid.robots[index].start))
    # Each of the robot's plan stops, with when the schedule starts it and where it stands.
    stop_of_goal = {g: k for k, s in enumerate(walk.stops) for g in s.goals}
    when: dict[int, tuple[float, tuple[float, float]]] = {}
    for s in segs:
        if s.kind == "actuate" and s.goals and s.goals[0] in stop_of_goal:
            when.setdefault(stop_of_goal[s.goals[0]], (s.t0, s.path[0]))
    first = stop_of_goal.get(after[0].goals[0]) if after[0].goals else None
    if first is None:
        return None
    # The blocker: the other robot nearest to that stand as the wait ends.
    here = after[0].path[0]
    others = []
    for other, other_segs in sched.robots.items():
        if other != name and other in robots and other_segs:
            p = _position(other_segs, wait.t1 - 1e-6)
            if p is not None:
                others.append((math.dist(p, here), other, p))
    if not others:
        return None
    _, blocker, where = min(others)
    b = robots[blocker][1]
    reach = robot.radius_m + robot.clearance + b.radius_m + b.clearance
    reach += 2.0 * geo.occupancy.resolution * geo.grid.spacing  # a cell either side
    blocked = [
        k
        for k in range(first, len(walk.stops))
        if k in when and math.dist(when[k][1], where) <= reach
    ]
    if first not in blocked:
        blocked.insert(0, first)
    rest = [k for k in range(len(walk.stops)) if k not in blocked]
    # Insert before the first remaining stop that starts after the blocker has gone (the
    # wait's end), or at the end of the route.
    positions = {len(rest)}
    for pos, k in enumerate(rest):
        if k > first and k in when and when[k][0] >= wait.t1:
            positions.add(pos)
            break
    paths = _Paths(geo.grid.cell_rows * geo.grid.cell_cols, geo.grid.robots[index].edges)
    candidates = []
    for pos in sorted(positions):
        if stop is not None and stop.stopped:
            break
        order = rest[:pos] + blocked + rest[pos:]
        try:
            steps = _rebuild(walk, order, paths)
        except ValueError:
            continue
        kinds, a, b_ = (np.asarray(v, dtype=np.int32) for v in zip(*steps)) if steps else ((),) * 3
        rebuilt = CoveragePlan.of_robot(geo.grid, index, kinds, a, b_)
        candidates.append(relabel_like(rebuilt, plans[name]))
    goals = sum(len(walk.stops[k].goals) for k in blocked)
    return candidates, (name, blocker, wait.t1 - wait.t0, len(blocked), goals)


def repairs_waits(config: MapmConfig) -> bool:
    """Whether a run repairs its schedule's waits: the makespan strategy in seconds (LB and BC
    stay the paper's strategies; the steps objective is the paper's measure)."""
    return config.strategy == "makespan" and config.objective == "seconds"


def repair_schedule(
    geo: Geometry,
    plans: RobotPlans,
    verdict: Validation,
    execution: Execution,
    domain: validation.Domain | str,
    problem: validation.Problem,
    stop: planning.StopToken | None,
    progress: Progress,
    timer: StageTimer,
) -> tuple[RobotPlans, Validation, Execution]:
    """The run's stage: :func:`repair_waits` on a valid plan's schedule, the repaired merged
    plan validated again as every plan is (kept only when valid; ``schedule_repair`` lap)."""
    repair = repair_waits(geo, plans.agent_plans, execution, stop)
    timer.lap("schedule_repair")
    if not repair.moves:
        return plans, verdict, execution
    order = [r.name for r in geo.robots if r.name in repair.agent_plans]
    merged = CoveragePlan.concat(geo.grid, [repair.agent_plans[n] for n in order])
    repaired = RobotPlans(merged, repair.agent_plans, plans.searches, plans.failures)
    again = validate_plans(domain, problem, repaired, progress, timer)
    if not again.valid:  # never expected (same stops, graph paths): keep the validated plan
        progress("schedule", f"repaired plan not valid ({again.reason}); kept the first")
        return plans, verdict, execution
    for move in repair.moves:
        progress(
            "schedule",
            f"{move.robot} waited {move.wait_s:.0f} s for {move.blocker}: {move.stops} stops "
            f"moved later, makespan {move.makespan_s_before:.0f} -> {move.makespan_s_after:.0f} s",
        )
    moves = tuple(m.to_json() for m in repair.moves)
    return repaired, again, replace(repair.execution, repairs=moves)
