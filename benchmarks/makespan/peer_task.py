"""The task of actmap's min-makespan routing, as a vehicle-routing peer (OR-Tools) sees it.

Pure Python and numpy (scipy's Dijkstra): no solver here, so the tests check it without
OR-Tools (tests/python/test_makespan_peer.py, against a breadth-first search of their own).

The routing (``actmap.makespan.route_min_makespan``, ``makespan_routing.hpp``) chooses, per
robot, stops (cells of its cell graph) and the goals each stop actuates (its reach pairs), so
that the largest robot cost is least; a robot's cost is its travel from its start through its
stops (to its ``finish``, if any) + ``stop_cost`` per stop + ``goal_cost`` per goal it actuates.
Under the seconds objective travel is the Dijkstra distance over the robot's edges, each edge
``max(1, rint(metres / speed * 1000))`` ms between the two cells' centre pixels, stops cost the
robot's ``stop_time`` and goals its ``actuation_time`` (ms); under the steps objective every
edge and every stop costs 1 and goals nothing.

A routing solver visits fixed nodes, so the peer cannot choose stops as actmap does. Here
every feasible goal is one node, and each robot has a fixed **stand** per goal it can actuate:
the cell of its greedy set cover (over its reach pairs from cells connected to its start, most
uncovered goals first, ties to the lowest cell id) that first covers the goal. With point
robots (the MCPP grids: reach = the cell itself) the stand is the goal's cell and the reduction
is exact; with a wide reach (the UV lamp) it fixes the stops beforehand, which the peer's
search cannot undo. Visiting goal j after goal i costs the robot the distance between their
stands + its goal cost, + its stop cost unless the stand is the same (the stop goes on); so
every peer solution is a solution of actmap's task with the same cost (``route_cost`` prices
both sides' routes by this one function, and the benchmark checks that it gives actmap's own
route costs).

Nodes: goals 0..G-1, then robot r's start G + r and its end G + R + r (its finish cell, or
anywhere: arcs into it cost 0 without a finish). Robots with the same graph, edge costs, stop
and goal costs and stands share one matrix (the MCPP fleets: one for all).
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass
from typing import Any

import numpy as np
from actmap.makespan import RoutingTiming, cell_centres, finish_cells
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

__all__ = [
    "PeerTask",
    "RobotModelCosts",
    "build_peer_task",
    "greedy_stands",
    "node_matrix",
    "route_cost",
    "stops_of_nodes",
]

#: An arc the robot may not take (a goal it cannot actuate): large, yet summable in int64.
FORBIDDEN = 1 << 40
_MS_PER_S = 1000.0


@dataclass(frozen=True)
class RobotModelCosts:
    """One robot's costs in the routing's units (ms, or steps): its edges (pairs of cell ids)
    and their costs, its stop and goal costs, start and finish cells (-1: none)."""

    edges: np.ndarray  # (E, 2) int64
    edge_costs: np.ndarray  # (E,) int64, > 0
    stop_cost: int
    goal_cost: int
    start: int
    finish: int

    def graph(self, num_cells: int) -> csr_matrix:
        """The robot's undirected weighted cell graph (scipy sparse)."""
        a, b = self.edges[:, 0], self.edges[:, 1]
        weights = np.concatenate([self.edge_costs, self.edge_costs]).astype(np.float64)
        return csr_matrix(
            (weights, (np.concatenate([a, b]), np.concatenate([b, a]))),
            shape=(num_cells, num_cells),
        )


@dataclass(frozen=True)
class PeerTask:
    """The routing task over the feasible goals: ``goal_cells`` (G,), per robot its costs and
    ``stands[r, g]`` (the cell robot r actuates goal g from, -1: it cannot), ``unit`` ("ms" or
    "steps"), the grid's ``num_cells`` and the robot classes sharing a matrix."""

    goal_cells: np.ndarray
    robot_names: tuple[str, ...]
    robots: tuple[RobotModelCosts, ...]
    stands: np.ndarray  # (R, G) int64
    num_cells: int
    unit: str
    classes: tuple[tuple[int, ...], ...]  # robots sharing one cost matrix, by index

    @property
    def num_nodes(self) -> int:
        return len(self.goal_cells) + 2 * len(self.robots)

    def allowed(self, g: int) -> list[int]:
        """The robots that can actuate goal ``g`` (OR-Tools' allowed vehicles)."""
        return [int(r) for r in np.flatnonzero(self.stands[:, g] >= 0)]

    def matrix_entries(self) -> int:
        """Entries of the cost matrices the solver needs (nodes^2 x classes)."""
        return self.num_nodes**2 * len(self.classes)

    def to_seconds(self, cost: float) -> float:
        return cost / _MS_PER_S if self.unit == "ms" else float(cost)


def build_peer_task(grid: Any, timing: RoutingTiming | None) -> PeerTask:
    """The peer's task for ``grid`` (the run's WaypointGrid) under ``timing``
    (``actmap.makespan.routing_timing``; None: the steps objective)."""
    num_cells = int(grid.cell_rows * grid.cell_cols)
    unfeasible = np.asarray(grid.unfeasible, dtype=bool)
    goal_cells = np.asarray(grid.goals, dtype=np.int64)[~unfeasible]
    robots = list(grid.robots)
    finishes = [-1] * len(robots) if timing is None else list(finish_cells(grid, timing))
    centres = cell_centres(grid).astype(np.float64)
    models = []
    for r, robot in enumerate(robots):
        edges = np.asarray(robot.edges, dtype=np.int64).reshape(-1, 2)
        if timing is None:
            edge_costs = np.ones(len(edges), dtype=np.int64)
            stop_cost, goal_cost = 1, 0
        else:
            metres = np.hypot(*(centres[edges[:, 0]] - centres[edges[:, 1]]).T)
            seconds = metres * timing.resolution / timing.speeds[r]
            edge_costs = np.maximum(1, np.rint(seconds * _MS_PER_S)).astype(np.int64)
            stop_cost = int(round(timing.stop_time(r) * _MS_PER_S))
            goal_cost = int(round(timing.actuation_times[r] * _MS_PER_S))
        models.append(
            RobotModelCosts(
                edges, edge_costs, stop_cost, goal_cost, int(robot.start), int(finishes[r])
            )
        )
    stands = np.full((len(robots), len(goal_cells)), -1, dtype=np.int64)
    index = {int(c): g for g, c in enumerate(goal_cells.tolist())}
    for r, (robot, model) in enumerate(zip(robots, models)):
        connected = np.isfinite(
            dijkstra(model.graph(num_cells), indices=model.start, unweighted=True)
        )
        pairs = np.asarray(robot.reach, dtype=np.int64).reshape(-1, 2)
        pairs = pairs[connected[pairs[:, 0]]]
        stands[r] = greedy_stands(pairs, index, len(goal_cells))
    if (stands.max(axis=0, initial=-1) < 0).any():
        raise ValueError("build_peer_task: a feasible goal that no robot reaches")
    return PeerTask(
        goal_cells,
        tuple(str(r.name) for r in robots),
        tuple(models),
        stands,
        num_cells,
        "steps" if timing is None else "ms",
        _classes(models, stands),
    )


def greedy_stands(pairs: np.ndarray, index: dict[int, int], num_goals: int) -> np.ndarray:
    """Per goal index the stand cell (-1: none) of a greedy set cover of the goals by the
    ``pairs`` (standing cell, goal cell): the cell covering the most uncovered goals first
    (ties: the lowest cell id), each goal standing at the first chosen cell covering it."""
    covers: dict[int, list[int]] = {}
    for cell, goal in pairs.tolist():
        g = index.get(goal)
        if g is not None:
            covers.setdefault(cell, []).append(g)
    stands = np.full(num_goals, -1, dtype=np.int64)
    heap = [(-len(set(gs)), cell) for cell, gs in covers.items()]
    heapq.heapify(heap)
    while heap:
        neg, cell = heapq.heappop(heap)
        fresh = {g for g in covers[cell] if stands[g] < 0}
        if not fresh:
            continue
        if len(fresh) < -neg:  # lazy greedy: re-queue with its current count
            heapq.heappush(heap, (-len(fresh), cell))
            continue
        stands[sorted(fresh)] = cell
    return stands


def _classes(models: list[RobotModelCosts], stands: np.ndarray) -> tuple[tuple[int, ...], ...]:
    keys: dict[tuple[Any, ...], list[int]] = {}
    for r, m in enumerate(models):
        key = (
            m.edges.tobytes(),
            m.edge_costs.tobytes(),
            m.stop_cost,
            m.goal_cost,
            stands[r].tobytes(),
        )
        keys.setdefault(key, []).append(r)
    return tuple(tuple(rs) for rs in keys.values())


def _rows(task: PeerTask, r: int, sources: np.ndarray) -> np.ndarray:
    """Distances (the robot's units, inf: not connected) from each of ``sources`` to every cell."""
    graph = task.robots[r].graph(task.num_cells)
    return np.atleast_2d(dijkstra(graph, indices=np.asarray(sources, dtype=np.int64)))


def node_matrix(task: PeerTask, cls: int) -> np.ndarray:
    """The (nodes x nodes) int64 arc costs of robot class ``cls`` (see the module docstring):
    arc i -> j is the travel from i's cell to j's cell, + at a goal j its goal cost and, unless
    i is a goal standing at the same cell, its stop cost; into an end node, the travel to the
    finish (0 without one); FORBIDDEN into a goal the class cannot actuate."""
    members = task.classes[cls]
    r0 = members[0]
    model = task.robots[r0]
    stand = task.stands[r0]
    num_goals, num_robots = len(task.goal_cells), len(task.robots)
    n = task.num_nodes
    # Each node's cell: a goal's stand, a robot's start, an end's finish (-1: none, or a goal
    # this class cannot actuate; their rows are never used).
    cell = np.full(n, -1, dtype=np.int64)
    cell[:num_goals] = stand
    for r in range(num_robots):
        cell[num_goals + r] = task.robots[r].start
        cell[num_goals + num_robots + r] = task.robots[r].finish
    sources = np.unique(cell[cell >= 0])
    row_of = np.full(task.num_cells, -1, dtype=np.int64)
    row_of[sources] = np.arange(len(sources))
    dist = _rows(task, r0, sources)
    out = np.zeros((n, n), dtype=np.int64)
    valid = cell >= 0
    src = np.flatnonzero(valid)
    dst = np.flatnonzero(valid[:num_goals])
    d = dist[row_of[cell[src]]][:, cell[dst]]
    d = np.where(np.isfinite(d), d, FORBIDDEN).astype(np.int64)
    same = cell[src][:, None] == cell[dst][None, :]
    is_goal = src < num_goals
    service = model.goal_cost + np.where(same & is_goal[:, None], 0, model.stop_cost)
    out[np.ix_(src, dst)] = d + service
    out[:, :num_goals][:, ~valid[:num_goals]] = FORBIDDEN
    # Into the end nodes: the travel to each member's finish.
    for r in members:
        end = num_goals + num_robots + r
        if task.robots[r].finish >= 0:
            to_finish = dist[row_of[cell[src]], task.robots[r].finish]
            out[src, end] = np.where(np.isfinite(to_finish), to_finish, FORBIDDEN)
    np.fill_diagonal(out, 0)
    return out


def stops_of_nodes(task: PeerTask, r: int, nodes: list[int]) -> list[tuple[int, list[int]]]:
    """Robot ``r``'s visited goal nodes (in order) as stops: (stand cell, goal cells actuated
    there), consecutive goals at one stand sharing a stop."""
    stops: list[tuple[int, list[int]]] = []
    for g in nodes:
        cell = int(task.stands[r, g])
        if cell < 0:
            raise ValueError(f"robot {task.robot_names[r]} cannot actuate goal node {g}")
        if stops and stops[-1][0] == cell:
            stops[-1][1].append(int(task.goal_cells[g]))
        else:
            stops.append((cell, [int(task.goal_cells[g])]))
    return stops


def route_cost(task: PeerTask, r: int, stops: list[tuple[int, list[int]]]) -> int:
    """Robot ``r``'s cost (the routing's units) for its ``stops`` (cell, goal cells actuated
    there): travel from its start through the stops (and to its finish) + stop cost per stop
    + goal cost per goal. A route without stops still drives to its finish."""
    model = task.robots[r]
    cells = [model.start] + [c for c, _ in stops]
    if model.finish >= 0:
        cells.append(model.finish)
    if len(cells) == 1:
        return 0
    sources = np.unique(cells[:-1])
    dist = _rows(task, r, sources)
    row = {int(c): i for i, c in enumerate(sources.tolist())}
    travel = sum(dist[row[a], b] for a, b in zip(cells[:-1], cells[1:]))
    if not np.isfinite(travel):
        raise ValueError(f"robot {task.robot_names[r]}'s route leaves its graph")
    goals = sum(len(gs) for _, gs in stops)
    return int(travel) + model.stop_cost * len(stops) + model.goal_cost * goals
