"""OR-Tools as a peer of actmap's min-makespan routing (issue 23): the same task, the same
costs (``peer_task``), solved by OR-Tools' vehicle routing under the same time limit.

The model (pywrapcp): one node per feasible goal, robot r's start and end nodes, per robot
class its arc-cost matrix (``peer_task.node_matrix``) as the vehicle's arc costs and as the
transits of one dimension ``time`` (cumul at a route's end = the robot's cost in the routing's
units, starts fixed at 0). Min-max: the dimension's global span cost (coefficient
``SPAN_COEFFICIENT``) dominates the objective, so the solver minimises the largest robot cost
first and the summed cost second, as actmap does (makespan, then navigations). Every goal node
is mandatory and limited to the robots that can actuate it (its ``VehicleVar`` domain).
Search: PARALLEL_CHEAPEST_INSERTION as the first solution (inserts into all routes at once,
which suits a balanced makespan), then GUIDED_LOCAL_SEARCH until the time limit. OR-Tools'
routing search runs on one thread (it has no thread option; CP-SAT's workers are another
solver), as actmap's routing does.

OR-Tools comes from the ``peers`` extra (``pip install 'actmap[peers]'``), never a runtime or
test dependency: ``available()`` says whether it is installed.
"""

from __future__ import annotations

import importlib.util
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from peer_task import PeerTask, node_matrix, route_cost, stops_of_nodes

__all__ = ["INSTALL_HINT", "MATRIX_LIMIT", "PeerRun", "available", "solve"]

INSTALL_HINT = (
    "ortools is not installed: pip install 'ortools>=9.10' (the benchmarks' extra: "
    "pip install 'actmap[peers]')"
)
#: Cost-matrix entries (nodes^2 x robot classes) the peer takes: 4e7 int64 is 320 MB in
#: OR-Tools, plus the Python lists it is handed in (one class at a time).
MATRIX_LIMIT = 40_000_000
#: The min-max weight of the time dimension's span against the summed arc costs.
SPAN_COEFFICIENT = 100
#: The cap search (``solve``): a probe's time as a multiple of the uncapped first solution's,
#: and the share of the limit kept for GLS under the best cap.
PROBE_FACTOR = 4.0
FINAL_SHARE = 0.4
HORIZON = 1 << 50


def available() -> bool:
    return importlib.util.find_spec("ortools") is not None


@dataclass
class PeerRun:
    """One OR-Tools solve: ``status`` ("solved", "no solution within the time limit", or
    "skipped: ..."), the largest robot cost (seconds, or steps), per robot its cost and stops,
    and the wall times: ``build_s`` (cost matrices and model), ``solve_s`` (the search)."""

    status: str
    time_limit: float
    makespan: float | None = None
    robot_costs: dict[str, float] = field(default_factory=dict)
    stops: dict[str, list[tuple[int, list[int]]]] = field(default_factory=dict)
    build_s: float = 0.0
    solve_s: float = 0.0
    version: str = ""
    method: str = ""
    probes: int = 0

    def summary(self) -> dict[str, Any]:
        out = {k: v for k, v in self.__dict__.items() if k != "stops"}
        out["stops_per_robot"] = {k: len(v) for k, v in self.stops.items()}
        return out


def solve(task: PeerTask, time_limit: float, cap_search: bool = True) -> PeerRun:
    """OR-Tools' min-max routing of ``task`` within ``time_limit`` wall seconds of search.

    Plain (``cap_search=False``): one model, span cost, first solution then GLS to the limit.
    With ``cap_search`` (the default) the span cost is helped by a cap on every route's time
    (the dimension's capacity), lowered by bisection: a first solution without a cap gives the
    upper bound, each probe asks for a first solution under a lower cap (a probe that finds
    none within ``PROBE_FACTOR`` x the uncapped first solution's time counts as too low), from
    the trivial bound (the farthest goal's round trip) up. Those first solutions are made
    without the span cost (its filter makes OR-Tools' insertion heuristics several times
    slower, and beyond ~1,000 nodes they did not finish within 20 s); the cap does the
    balancing. The last ``FINAL_SHARE`` of the time (or what is left) runs GLS with the span
    cost under the best cap found. On grids the span alone is a plateau for OR-Tools' moves
    (moving one cell out of the longest tour rarely shortens it), which the cap removes."""
    import ortools

    entries = task.matrix_entries()
    if entries > MATRIX_LIMIT:
        return PeerRun(
            f"skipped: {len(task.goal_cells)} goals x {len(task.classes)} robot classes = "
            f"{entries:.2e} matrix entries > limit {MATRIX_LIMIT:.0e}",
            time_limit,
            version=ortools.__version__,
        )
    t0 = time.perf_counter()
    lists, lower = [], 0
    num_goals, num_robots = len(task.goal_cells), len(task.robots)
    for cls, members in enumerate(task.classes):
        matrix = node_matrix(task, cls)
        for r in members:  # the farthest goal's round trip: no route under it serves that goal
            trip = (
                matrix[num_goals + r, :num_goals] + matrix[:num_goals, num_goals + num_robots + r]
            )
            lower = trip if isinstance(lower, int) else np.minimum(lower, trip)
        lists.append(matrix.tolist())
        del matrix
    floor = int(np.max(lower)) if num_goals else 0
    build_s = time.perf_counter() - t0
    deadline = time.perf_counter() + time_limit
    t1 = time.perf_counter()
    best = _search(task, lists, None, time_limit, first_only=cap_search, span=not cap_search)
    probes = 1
    if cap_search and best is not None:
        first_s = time.perf_counter() - t1
        lo, hi = floor - 1, max(best[1].values())
        final_from = deadline - FINAL_SHARE * time_limit
        while hi - lo > max(1, hi // 200) and time.perf_counter() < final_from:
            mid = (lo + hi) // 2
            probe_s = min(PROBE_FACTOR * first_s + 0.2, final_from - time.perf_counter())
            found = _search(task, lists, mid, max(0.05, probe_s), first_only=True, span=False)
            probes += 1
            if found is None:
                lo = mid
            else:
                best, hi = found, max(found[1].values())
        left = deadline - time.perf_counter()
        if left > 0.05:
            final = _search(task, lists, hi, left, first_only=False, span=True)
            probes += 1
            if final is not None and max(final[1].values()) <= hi:
                best = final
    solve_s = time.perf_counter() - t1
    run = PeerRun(
        "solved" if best else "no solution within the time limit",
        time_limit,
        build_s=build_s,
        solve_s=solve_s,
        version=ortools.__version__,
        method="span + cap bisection" if cap_search else "span",
        probes=probes,
    )
    if best is None:
        return run
    routes, cumuls = best
    for r, name in enumerate(task.robot_names):
        stops = stops_of_nodes(task, r, routes[r])
        cost = route_cost(task, r, stops)
        if cost != cumuls[r]:  # the matrix and the independent pricing must agree
            raise AssertionError(f"robot {r}: route cost {cost} != OR-Tools' {cumuls[r]}")
        run.stops[name] = stops
        run.robot_costs[name] = task.to_seconds(cost)
    check_cover(task, run)
    run.makespan = task.to_seconds(max(cumuls.values()))
    return run


def _search(
    task: PeerTask,
    lists: list[Any],
    cap: int | None,
    seconds: float,
    *,
    first_only: bool,
    span: bool,
) -> tuple[dict[int, list[int]], dict[int, int]] | None:
    """One OR-Tools model (route times capped at ``cap``, None: no cap) and its search: the
    first solution only, or then GLS to ``seconds``. Returns per robot its goal nodes and its
    route's time (the dimension's cumul at its end), or None without a solution."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    num_goals, num_robots = len(task.goal_cells), len(task.robots)
    starts = [num_goals + r for r in range(num_robots)]
    ends = [num_goals + num_robots + r for r in range(num_robots)]
    manager = pywrapcp.RoutingIndexManager(task.num_nodes, num_robots, starts, ends)
    routing = pywrapcp.RoutingModel(manager)
    callbacks = [0] * num_robots
    for cls, members in enumerate(task.classes):
        index = routing.RegisterTransitMatrix(lists[cls])
        for r in members:
            callbacks[r] = index
            routing.SetArcCostEvaluatorOfVehicle(index, r)
    routing.AddDimensionWithVehicleTransits(
        callbacks, 0, HORIZON if cap is None else int(cap), True, "time"
    )
    dimension = routing.GetDimensionOrDie("time")
    if span:
        dimension.SetGlobalSpanCostCoefficient(SPAN_COEFFICIENT)
    for g in range(num_goals):
        allowed = task.allowed(g)
        if len(allowed) < num_robots:
            # The vehicle variable's domain (SetAllowedVehiclesForIndex says the same, but its
            # binding in OR-Tools 9.15 takes no Python sequence for its absl::Span argument).
            routing.VehicleVar(manager.NodeToIndex(g)).SetValues(allowed)
    params = pywrapcp.DefaultRoutingSearchParameters()
    strategy = routing_enums_pb2.FirstSolutionStrategy.PARALLEL_CHEAPEST_INSERTION
    params.first_solution_strategy = strategy
    if first_only:
        params.solution_limit = 1
    else:
        params.local_search_metaheuristic = (
            routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
        )
    params.time_limit.FromMilliseconds(max(1, int(round(seconds * 1000))))
    solution = routing.SolveWithParameters(params)
    if not solution:
        return None
    routes: dict[int, list[int]] = {}
    cumuls: dict[int, int] = {}
    for r in range(num_robots):
        nodes = []
        index = routing.Start(r)
        while not routing.IsEnd(index):
            index = solution.Value(routing.NextVar(index))
            node = manager.IndexToNode(index)
            if node < num_goals:
                nodes.append(node)
        routes[r] = nodes
        cumuls[r] = solution.Value(dimension.CumulVar(routing.End(r)))
    return routes, cumuls


def check_cover(task: PeerTask, run: PeerRun) -> None:
    """Every feasible goal actuated exactly once, by a robot that can actuate it."""
    seen: dict[int, str] = {}
    allowed = {
        (r, int(c)): int(task.stands[r, g])
        for r in range(len(task.robots))
        for g, c in enumerate(task.goal_cells.tolist())
    }
    for r, name in enumerate(task.robot_names):
        for cell, goals in run.stops.get(name, []):
            for goal in goals:
                if goal in seen:
                    raise AssertionError(f"goal {goal} actuated by {seen[goal]} and {name}")
                if allowed.get((r, goal), -1) != cell:
                    raise AssertionError(f"{name} cannot actuate goal {goal} from cell {cell}")
                seen[goal] = name
    if len(seen) != len(task.goal_cells):
        raise AssertionError(f"{len(task.goal_cells) - len(seen)} goals not actuated")
