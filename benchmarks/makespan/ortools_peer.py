"""OR-Tools as a peer of actmap's min-makespan routing (issue 23): the same task, the same
costs (``peer_task``), solved by OR-Tools' vehicle routing under the same time limit.

The model (pywrapcp): one node per feasible goal, robot r's start and end nodes, per robot
class its arc-cost matrix (``peer_task.node_matrix``) as the vehicle's arc costs and as the
transits of one dimension ``time`` (cumul at a route's end = the robot's cost in the routing's
units, starts fixed at 0). Min-max: the dimension's global span cost (coefficient
``SPAN_COEFFICIENT``) dominates the objective, so the solver minimises the largest robot cost
first and the summed cost second, as actmap does (makespan, then navigations). Every goal node
is mandatory and limited to the robots that can actuate it (``SetAllowedVehiclesForIndex``).
Search: PARALLEL_CHEAPEST_INSERTION as the first solution (inserts into all routes at once,
which suits a balanced makespan), then GUIDED_LOCAL_SEARCH until the time limit. OR-Tools'
routing search runs on one thread (it has no thread option; CP-SAT's workers are another
solver), as actmap's routing does.

OR-Tools comes from the ``peers`` extra (``pip install -e '.[peers]'``), never a runtime or
test dependency: ``available()`` says whether it is installed.
"""

from __future__ import annotations

import importlib.util
import time
from dataclasses import dataclass, field
from typing import Any

from peer_task import PeerTask, node_matrix, route_cost, stops_of_nodes

__all__ = ["INSTALL_HINT", "MATRIX_LIMIT", "PeerRun", "available", "solve"]

INSTALL_HINT = (
    "ortools is not installed: pip install 'ortools>=9.10' (or the benchmark extra: "
    "pip install -e '.[peers]')"
)
#: Cost-matrix entries (nodes^2 x robot classes) the peer takes: 4e7 int64 is 320 MB in
#: OR-Tools, plus the Python lists it is handed in (one class at a time).
MATRIX_LIMIT = 40_000_000
#: The min-max weight of the time dimension's span against the summed arc costs.
SPAN_COEFFICIENT = 100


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

    def summary(self) -> dict[str, Any]:
        out = {k: v for k, v in self.__dict__.items() if k != "stops"}
        out["stops_per_robot"] = {k: len(v) for k, v in self.stops.items()}
        return out


def solve(task: PeerTask, time_limit: float) -> PeerRun:
    """OR-Tools' min-max routing of ``task`` under ``time_limit`` wall seconds of search."""
    import ortools
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    entries = task.matrix_entries()
    if entries > MATRIX_LIMIT:
        return PeerRun(
            f"skipped: {len(task.goal_cells)} goals x {len(task.classes)} robot classes = "
            f"{entries:.2e} matrix entries > limit {MATRIX_LIMIT:.0e}",
            time_limit,
            version=ortools.__version__,
        )
    t0 = time.perf_counter()
    num_goals, num_robots = len(task.goal_cells), len(task.robots)
    starts = [num_goals + r for r in range(num_robots)]
    ends = [num_goals + num_robots + r for r in range(num_robots)]
    manager = pywrapcp.RoutingIndexManager(task.num_nodes, num_robots, starts, ends)
    routing = pywrapcp.RoutingModel(manager)
    callbacks = [0] * num_robots
    for cls, members in enumerate(task.classes):
        matrix = node_matrix(task, cls)
        index = routing.RegisterTransitMatrix(matrix.tolist())
        del matrix
        for r in members:
            callbacks[r] = index
            routing.SetArcCostEvaluatorOfVehicle(index, r)
    horizon = 1 << 50
    routing.AddDimensionWithVehicleTransits(callbacks, 0, horizon, True, "time")
    dimension = routing.GetDimensionOrDie("time")
    dimension.SetGlobalSpanCostCoefficient(SPAN_COEFFICIENT)
    for g in range(num_goals):
        allowed = task.allowed(g)
        if len(allowed) < num_robots:
            routing.SetAllowedVehiclesForIndex(allowed, manager.NodeToIndex(g))
    params = pywrapcp.DefaultRoutingSearchParameters()
    strategy = routing_enums_pb2.FirstSolutionStrategy.PARALLEL_CHEAPEST_INSERTION
    params.first_solution_strategy = strategy
    params.local_search_metaheuristic = (
        routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    )
    params.time_limit.FromMilliseconds(max(1, int(round(time_limit * 1000))))
    build_s = time.perf_counter() - t0
    t1 = time.perf_counter()
    solution = routing.SolveWithParameters(params)
    solve_s = time.perf_counter() - t1
    run = PeerRun(
        "solved" if solution else "no solution within the time limit",
        time_limit,
        build_s=build_s,
        solve_s=solve_s,
        version=ortools.__version__,
    )
    if not solution:
        return run
    worst = 0
    for r in range(num_robots):
        nodes = []
        index = routing.Start(r)
        while not routing.IsEnd(index):
            index = solution.Value(routing.NextVar(index))
            node = manager.IndexToNode(index)
            if node < num_goals:
                nodes.append(node)
        stops = stops_of_nodes(task, r, nodes)
        cost = route_cost(task, r, stops)
        cumul = solution.Value(dimension.CumulVar(routing.End(r)))
        if cost != cumul:  # the matrix and the independent pricing must agree
            raise AssertionError(f"robot {r}: route cost {cost} != OR-Tools' {cumul}")
        name = task.robot_names[r]
        run.stops[name] = stops
        run.robot_costs[name] = task.to_seconds(cost)
        worst = max(worst, cost)
    check_cover(task, run)
    run.makespan = task.to_seconds(worst)
    return run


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
