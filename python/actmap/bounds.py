"""Proven lower bounds on the makespan and the length of every valid plan of a coverage task.

The task is the one ``actmap run`` writes (``problem.pddl``: every robot with its cell graph
``connected``, its ``reachable`` pairs and start; goal = every feasible goal actuated), built
from the same waypoint grid these bounds read, so they hold for that file.

**What a plan costs** (``actmap.parallel_plan``: each action at the earliest step after its
achievers and interferers). Take any valid plan and one robot r in it. Each ``navigate`` of r
needs ``(at r from)``, added by r's previous navigation (or the initial state), and deletes it,
so r's navigations occupy strictly increasing steps. An ``actuate`` of r at cell c needs
``(at r c)`` and comes after the navigation that added it; the next navigation deletes
``(at r c)`` and so comes after every such actuation. So if r makes N_r navigations and its
actuations fall into R_r runs (actuations between two consecutive navigations of r), its last
action is at step >= N_r + R_r - 1: **makespan >= N_r + R_r** for every robot, whatever the
other robots do (their actions can only add orderings). The plan's length is at least
sum_r N_r + |G|, since each of the |G| goals needs an actuation of its own.

**Relaxation.** Let S_r be the distinct cells where r actuates (so R_r >= |S_r|), d_r(c) the
breadth-first distance of c from r's start in its cell graph, and layer l of r the cells at
distance l. A walk changes d_r by at most 1 per navigation, so a walk that reaches a cell at
distance D visits some cell in every layer 1..D; it also visits every cell of S_r. Distinct
non-start cells visited need one navigation each on arrival, hence
``N_r >= sum_{l >= 1} max([r reaches layer l], |S_r ∩ layer l|)``. Every goal g is actuated, so
some robot r stands on a cell c of its graph (connected to its start) with ``(reachable r c g)``.

The linear program below holds all of this, with x[r, c] = [c in S_r], y[r, l] = [r reaches
layer l] and m[r, l] >= max(y[r, l], sum of x[r, c] over layer l):

    minimise T  s.t.  sum_{(r, c) reaching g} x[r, c] >= 1              for every goal g
                      y[r, d_r(c)] >= x[r, c],  y[r, l] >= y[r, l + 1]
                      m[r, l] >= y[r, l],  m[r, l] >= sum_{d_r(c) = l} x[r, c]
                      T >= sum_c x[r, c] + sum_l m[r, l]                for every robot r
                      0 <= x, y <= 1

The stops, layers and navigations of any valid plan give a feasible point with T <= its
makespan, so the optimum (rounded up, the makespan being an integer) is a lower bound. HiGHS
solves it (``scipy.optimize.linprog``, interior point with crossover). The **farthest-goal
bound** adds what the fractional optimum can spread thin: some robot must reach a cell that
reaches g and actuate there, so makespan >= max_g min_{r, c} (d_r(c) + 1) and length >= |G| +
max_g min_{r, c} d_r(c) (the length bound is this one alone: the LP with the objective sum m,
which would bound the navigations, doubles the solve time for a figure no target uses). The
reported makespan bound is the larger of the two; ``method`` names the one used. Whether the LP
is solved depends on its size only (at most ``MAX_LP_NONZEROS``), so the same task always gets
the same bound; a time limit is only a safety net, and a bound is never taken from an
unfinished solve.

``tests/python/test_bounds.py`` checks the bounds against exhaustive search over all plans of
tiny tasks (none beats them, and they are tight on some).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ._errors import InputError

__all__ = ["Bounds", "RobotGraph", "lower_bounds", "task_lower_bounds"]

# LPs with more non-zeros than this are skipped, the farthest-goal bound is reported alone:
# HiGHS needs ~2 s for ExtremH's 95,000 and did not finish the 4-robot warehouse's in 30 s.
MAX_LP_NONZEROS = 150_000


@dataclass(frozen=True)
class RobotGraph:
    """One robot's part of a coverage task: (a, b) connections (undirected), (standing, goal)
    reach pairs and the start cell, on cell ids shared by all robots."""

    edges: np.ndarray
    reach: np.ndarray
    start: int


@dataclass(frozen=True)
class Bounds:
    """Lower bounds on every valid plan's makespan and length, and how they were obtained."""

    makespan: int
    length: int
    method: str
    lp_makespan: float | None = None
    farthest_goal: int = 0
    seconds: float = 0.0

    def report(self) -> dict[str, int | str]:
        """The pinned ``bounds`` entry of report.json."""
        return {"makespan": int(self.makespan), "length": int(self.length),
                "method": self.method}


def _distances(num_cells: int, edges: np.ndarray, start: int) -> np.ndarray:
    """Breadth-first distances from ``start`` over the undirected ``edges`` (-1: not
    connected): a frontier at a time over a CSR adjacency, in numpy."""
    e = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    tails = np.concatenate([e[:, 0], e[:, 1]])
    heads = np.concatenate([e[:, 1], e[:, 0]])
    order = np.argsort(tails, kind="stable")
    heads = heads[order]
    indptr = np.zeros(num_cells + 1, dtype=np.int64)
    np.cumsum(np.bincount(tails, minlength=num_cells), out=indptr[1:])
    dist = np.full(num_cells, -1, dtype=np.int64)
    dist[start] = 0
    frontier = np.array([start], dtype=np.int64)
    level = 0
    while frontier.size:
        level += 1
        counts = indptr[frontier + 1] - indptr[frontier]
        firsts = np.repeat(indptr[frontier], counts)
        offsets = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
        nxt = np.unique(heads[firsts + offsets])
        nxt = nxt[dist[nxt] < 0]
        dist[nxt] = level
        frontier = nxt
    return dist


def task_lower_bounds(num_cells: int, robots: Sequence[RobotGraph], goals: Sequence[int], *,
                      time_limit: float = 30.0) -> Bounds:
    """Lower bounds for the coverage task of ``robots`` with goal = every cell of ``goals``
    actuated (the module docstring has the argument). Raises InputError when some goal is
    reached by no robot (the task has no plan)."""
    t0 = time.perf_counter()
    goal_cells = np.asarray(list(goals), dtype=np.int64).reshape(-1)
    n_goals = len(goal_cells)
    if n_goals == 0:
        return Bounds(0, 0, "no goals", seconds=time.perf_counter() - t0)
    if goal_cells.min() < 0 or goal_cells.max() >= num_cells:
        raise InputError(f"bounds: goal cells must lie in 0..{num_cells - 1}")
    goal_index = np.full(num_cells, -1, dtype=np.int64)
    goal_index[goal_cells] = np.arange(n_goals)

    # Per robot: the (cell, goal index) pairs of cells connected to its start, and distances.
    pairs, dists = [], []
    farthest = np.full(n_goals, np.iinfo(np.int64).max, dtype=np.int64)
    for robot in robots:
        dist = _distances(num_cells, robot.edges, robot.start)
        reach = np.asarray(robot.reach, dtype=np.int64).reshape(-1, 2)
        g = goal_index[reach[:, 1]]
        keep = (g >= 0) & (dist[reach[:, 0]] >= 0)
        cells, g = reach[keep, 0], g[keep]
        np.minimum.at(farthest, g, dist[cells] + 1)
        pairs.append((cells, g))
        dists.append(dist)
    if (farthest == np.iinfo(np.int64).max).any():
        missing = goal_cells[farthest == np.iinfo(np.int64).max][0]
        raise InputError(f"bounds: goal cell {int(missing)} is reached by no robot")
    far = int(farthest.max())
    makespan, length, methods = far, n_goals + far - 1, ["farthest-goal"]

    lp_t = _lp_bound(robots, pairs, dists, n_goals, time_limit)
    if lp_t is None:
        methods = ["makespan: farthest goal (LP too large or unfinished)"]
    else:
        lp_makespan = int(np.ceil(lp_t - 1e-6))
        methods = ["makespan: LP stop cover with layered walks" if lp_makespan > makespan
                   else "makespan: farthest goal"]
        makespan = max(makespan, lp_makespan)
    methods.append("length: goals + farthest goal")
    return Bounds(makespan, length, "; ".join(methods), lp_t, far, time.perf_counter() - t0)


def _lp_bound(robots: Sequence[RobotGraph], pairs: list, dists: list, n_goals: int,
              time_limit: float) -> float | None:
    """Optimum of the module docstring's LP, or None when too large or unsolved within
    ``time_limit`` seconds."""
    # HiGHS through scipy, whose copy prints nothing (highspy's Highs() writes its banner to
    # stdout, which would corrupt the command line's JSON summary). Imported here, in the bound's
    # own thread, where its import overlaps the run's other stages.
    from scipy.optimize import linprog
    from scipy.sparse import coo_matrix

    rows, cols, vals = [], [], []
    n_var = 0
    n_row = n_goals  # rows 0..G-1: covering (as -sum x <= -1)
    t_var_rows = []  # per robot: (row index of its time constraint)
    m_vars = []  # indices of all m variables (unbounded above)
    for (cells, goals), dist in zip(pairs, dists):
        if len(cells) == 0:
            continue
        stop_cells, inverse = np.unique(cells, return_inverse=True)
        x = n_var + np.arange(len(stop_cells))
        n_var += len(stop_cells)
        rows.append(goals)
        cols.append(x[inverse])
        vals.append(-np.ones(len(goals)))
        layer = dist[stop_cells]
        depth = int(layer.max())
        y = n_var + np.arange(depth)  # y[l - 1] for layers 1..depth
        m = n_var + depth + np.arange(depth)
        n_var += 2 * depth
        m_vars.append(m)
        far = layer >= 1
        # x - y[layer] <= 0
        k = int(far.sum())
        r = n_row + np.arange(k)
        n_row += k
        rows += [r, r]
        cols += [x[far], y[layer[far] - 1]]
        vals += [np.ones(k), -np.ones(k)]
        # y[l + 1] - y[l] <= 0
        if depth > 1:
            r = n_row + np.arange(depth - 1)
            n_row += depth - 1
            rows += [r, r]
            cols += [y[1:], y[:-1]]
            vals += [np.ones(depth - 1), -np.ones(depth - 1)]
        # y[l] - m[l] <= 0
        r = n_row + np.arange(depth)
        n_row += depth
        rows += [r, r]
        cols += [y, m]
        vals += [np.ones(depth), -np.ones(depth)]
        # sum_{layer l} x - m[l] <= 0
        if depth:
            r = n_row + np.arange(depth)
            n_row += depth
            rows += [r[layer[far] - 1], r]
            cols += [x[far], m]
            vals += [np.ones(k), -np.ones(depth)]
        # sum x + sum m - T <= 0; T's column is filled in below
        t_var_rows.append(n_row)
        rows += [np.full(len(x), n_row), np.full(depth, n_row)]
        cols += [x, m]
        vals += [np.ones(len(x)), np.ones(depth)]
        n_row += 1
    t_var = n_var
    n_var += 1
    rows.append(np.asarray(t_var_rows, dtype=np.int64))
    cols.append(np.full(len(t_var_rows), t_var))
    vals.append(-np.ones(len(t_var_rows)))
    nnz = sum(len(v) for v in vals)
    if nnz > MAX_LP_NONZEROS or not time_limit > 0:
        return None
    a_ub = coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n_row, n_var)).tocsr()
    b_ub = np.zeros(n_row)
    b_ub[:n_goals] = -1.0
    upper = np.ones(n_var)
    upper[t_var] = np.inf
    for m in m_vars:
        upper[m] = np.inf
    cost = np.zeros(n_var)
    cost[t_var] = 1.0
    # Interior point with crossover to an exact vertex (ExtremH: about 1 s, against 2.8 s for
    # dual simplex); never PDLP, whose first-order optimum is approximate and so proves nothing.
    res = linprog(cost, A_ub=a_ub, b_ub=b_ub, bounds=np.stack([np.zeros(n_var), upper], axis=1),
                  method="highs-ipm", options={"time_limit": float(time_limit), "presolve": True})
    return float(res.fun) if res.status == 0 else None


def lower_bounds(grid: object, *, time_limit: float = 30.0) -> Bounds:
    """Lower bounds for the task ``actmap run`` writes for ``grid`` (a WaypointGrid): every
    robot, goal = every feasible goal."""
    goals = np.asarray(grid.goals)[~np.asarray(grid.unfeasible, dtype=bool)]
    robots = [RobotGraph(r.edges, r.reach, int(r.start)) for r in grid.robots]
    return task_lower_bounds(grid.cell_rows * grid.cell_cols, robots, goals,
                             time_limit=time_limit)
