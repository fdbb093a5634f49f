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
reported makespan bound is the largest of these and the load bound below; ``method`` names the
one used. Whether the LP is solved depends on its size only (at most ``MAX_LP_NONZEROS``), so
the same task always gets the same bound; a time limit is only a safety net, and a bound is
never taken from an unfinished solve.

**Load bound** (cheap at any fleet size, where the LP is too large). From above, every robot r
has T >= N_r + R_r >= sum_{c in S_r} w_r(c), with w_r(c) = 1 for its start cell and 2 for any
other (a stop, plus the navigation that arrives there). Summed over the k robots,
k T >= sum of w_r(c) over the used (robot, cell) stops, which cover every goal. Give each goal
g the price p(g) = min over the stops (r, c) reaching g of w_r(c) / n_r(c), n_r(c) the number of
goals c reaches for r: every stop's goals are then priced at most w_r(c) in total (a feasible
dual of the weighted set cover), so the used stops weigh at least sum_g p(g), and
**T >= ceil(sum_g p(g) / k)**. The same with w_r(c) = [c is not r's start] bounds the
navigations: **length >= |G| + ceil(sum_g q(g))**, q(g) = min of [c != start] / n_r(c).

**In seconds** (``makespan_s``, when the run minimises seconds: ``actmap.makespan``), for the
timed schedule (``actmap.schedule``): a robot drives pixel paths at its speed v_r (a path is at
least as long as the straight line), and at each stop stands for its stop time s_r plus its
actuation time a_r per goal actuated there, on a pixel within its actuation radius R_r of each
such goal's centre and inside its cell graph's cells (the waypoint grid's reach rule). Waits
only add. Four arguments, the largest is reported:

- *dwell* (an LP over goal classes): a stop of r actuates at most m_r goals, the most goals one
  cell of r reaches, so a robot actuating x_r goals makes at least x_r / m_r stops and stands
  at least w_r x_r seconds, w_r = a_r + s_r / m_r. Every goal is actuated by a robot that
  reaches it; group the goals by the set S of robots reaching them (n_S goals each): with
  x[S, r] the goals of class S that r actuates, ``makespan_s >= min T s.t. sum_{r in S} x[S, r]
  = n_S, sum_S w_r x[S, r] <= T``, a tiny LP (classes x robots variables; HiGHS);
- *stops*: where a robot's actuation radius R_r is less than half of D_r, the least distance
  from a goal it reaches to the nearest other goal's centre, no pixel lies within R_r of two
  goals' centres, so every goal r actuates is a stop of its own (s_r + a_r), and between two
  of its goals it drives at least D_r - 2 R_r px (its stands lie within R_r of centres at
  least D_r apart): x_r goals take at least x_r (a_r + s_r + e_r) - e_r seconds, e_r =
  (D_r - 2 R_r) x resolution / v_r. The dwell LP with these rates (the dwell rate for the
  other robots) and a credit of e_r on each robot's row. On a moves-only grid (MCPP: radius
  0, one goal per cell, no dwell) with identical robots it is (cells - robots) / robots moves;
- *farthest goal*: the robot that actuates g drives from its start to a pixel p within R_r of
  centre(g), stands there at least a_r + s_r, and then on to its finish f_r if it has one:
  at least (max(0, |start - centre(g)| - R_r) + max(0, |centre(g) - f_r| - R_r)) x resolution /
  v_r + a_r + s_r (the triangle inequality through p); the least over the robots reaching g,
  the largest over the goals;
- *finish*: a robot with a finish drives at least |start - f_r| x resolution / v_r.

``tests/python/test_bounds.py`` checks the bounds against exhaustive search over all plans of
tiny tasks (none beats them, and they are tight on some).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._errors import InputError

__all__ = ["Bounds", "RobotGraph", "lower_bounds", "task_lower_bounds"]

_NO_COVER = np.iinfo(np.int64).max

# LPs with more non-zeros than this are skipped, the farthest-goal bound is reported alone:
# HiGHS's time grows fast past it (benchmarks/makespan/README.md has the bound's timings).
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
    load_makespan: int = 0  # the load bound on the makespan (module docstring)
    load_length: int = 0  # the load bound on the length
    makespan_s: float | None = None  # in seconds, when the run minimises seconds
    dwell_s: float | None = None  # the dwell LP's part of makespan_s (module docstring)
    stop_pairs: int = 0  # distinct (robot, stop) pairs: the LP's size (its covering rows)
    stops_s: float | None = None  # the stops LP's part (dwell and the drives between goals)

    def report(self) -> dict[str, int | str | float]:
        """The pinned ``bounds`` entry of report.json (``makespan_s`` only when computed)."""
        out: dict[str, int | str | float] = {
            "makespan": int(self.makespan),
            "length": int(self.length),
            "method": self.method,
        }
        if self.makespan_s is not None:
            out["makespan_s"] = float(self.makespan_s)
        return out

    def gap_s(self, makespan_s: float | None) -> float | None:
        """report.json's ``gap_s``: a schedule's ``makespan_s`` over the bound in seconds; None
        without a schedule or without that bound (the steps objective)."""
        if makespan_s is None or self.makespan_s is None:
            return None
        return float(makespan_s) / self.makespan_s if self.makespan_s > 0 else 1.0


def _distances(num_cells: int, robots: Sequence[RobotGraph]) -> np.ndarray:
    """Breadth-first distances from each robot's start over its undirected edges (-1: not
    connected), (robots, cells): one native call with the GIL released, since the bound runs in
    a thread beside the run (a numpy frontier loop took thousands of GIL hand-overs, 17 s of
    wall time on the 40-robot warehouse)."""
    from . import _core

    try:
        return np.asarray(
            _core.start_distances(
                int(num_cells),
                [np.asarray(r.edges, dtype=np.int32).reshape(-1, 2) for r in robots],
                [int(r.start) for r in robots],
            )
        )
    except ValueError as err:  # std::invalid_argument: ids outside the graph
        raise InputError(f"bounds: {err}") from None


def _reach_pairs(reach: Any, num_cells: int) -> np.ndarray:
    """A robot's (standing, goal) pairs as a C-contiguous int32 (N, 2) array: the waypoint grid's
    own array as it is (no copy); any other dtype checked against the cell ids first, so that
    no value wraps into range."""
    pairs = np.asarray(reach)
    if pairs.dtype != np.int32:
        pairs = np.asarray(pairs, dtype=np.int64)
        if pairs.size and (pairs.min() < 0 or pairs.max() >= num_cells):
            raise InputError(f"bounds: a robot's reach names cells outside 0..{num_cells - 1}")
    return np.ascontiguousarray(pairs.reshape(-1, 2), dtype=np.int32)


def _lp_pairs(
    num_cells: int, goal_cells: np.ndarray, reaches: list[np.ndarray], all_dist: np.ndarray
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per robot its distinct (cell, goal index) stops of cells connected to its start, sorted
    by cell then goal: the LP's covering rows. Only built for an LP within MAX_LP_NONZEROS."""
    n_goals = len(goal_cells)
    goal_index = np.full(num_cells, -1, dtype=np.int64)
    goal_index[goal_cells] = np.arange(n_goals)
    owner = np.repeat(np.arange(len(reaches), dtype=np.int64), [len(r) for r in reaches])
    reach = np.concatenate(reaches).astype(np.int64) if reaches else np.zeros((0, 2), np.int64)
    g = goal_index[reach[:, 1]]
    keep = (g >= 0) & (all_dist[owner, reach[:, 0]] >= 0)
    # Sorted, then deduplicated by hand: numpy 2.x's np.unique without return_inverse takes a
    # hash path that is orders of magnitude slower than a sort on large fleets' keys.
    unique = np.sort((owner[keep] * num_cells + reach[keep, 0]) * n_goals + g[keep])
    unique = unique[np.concatenate(([True], unique[1:] != unique[:-1]))] if len(unique) else unique
    stop_key, g = unique // n_goals, unique % n_goals  # stop_key = robot * num_cells + cell
    owner, cells = stop_key // num_cells, stop_key % num_cells
    split = np.searchsorted(owner, np.arange(len(reaches) + 1))
    return [
        (cells[split[k] : split[k + 1]], g[split[k] : split[k + 1]]) for k in range(len(reaches))
    ]


def task_lower_bounds(
    num_cells: int,
    robots: Sequence[RobotGraph],
    goals: Sequence[int],
    *,
    time_limit: float = 30.0,
    seconds: _SecondsModel | None = None,
    solve_lp: bool = True,
    on_cheap: Callable[[Bounds], None] | None = None,
) -> Bounds:
    """Lower bounds for the coverage task of ``robots`` with goal = every cell of ``goals``
    actuated (the module docstring has the argument). Raises InputError when some goal is
    reached by no robot (the task has no plan). ``seconds`` adds the bound in seconds;
    ``solve_lp=False`` gives the cheap bounds alone; ``on_cheap`` is handed them before the LP
    is solved (a run that may not wait for its LP reports those)."""
    t0 = time.perf_counter()
    goal_cells = np.asarray(list(goals), dtype=np.int64).reshape(-1)
    n_goals = len(goal_cells)
    if n_goals == 0:
        return Bounds(0, 0, "no goals", seconds=time.perf_counter() - t0)
    if goal_cells.min() < 0 or goal_cells.max() >= num_cells:
        raise InputError(f"bounds: goal cells must lie in 0..{num_cells - 1}")
    # Per goal, the cheapest stop of any robot (farthest-goal and load bounds): one native pass
    # over each robot's pairs, viewed in place and with the GIL released (the bound runs in a
    # thread beside the run); numpy over all pairs at once took about 110 bytes per pair.
    all_dist = _distances(num_cells, robots)
    reaches = [_reach_pairs(r.reach, num_cells) for r in robots]
    from . import _core

    try:
        cover = _core.cover_prices(
            int(num_cells),
            goal_cells.astype(np.int32),
            reaches,
            [int(r.start) for r in robots],
            all_dist,
        )
    except ValueError as err:  # std::invalid_argument: ids outside the graph, a goal twice
        raise InputError(str(err)) from None
    farthest = cover["farthest"]
    if (farthest < 0).any():
        missing = goal_cells[farthest < 0][0]
        raise InputError(f"bounds: goal cell {int(missing)} is reached by no robot")
    price, nav_price, reached_by = cover["price"], cover["nav_price"], cover["reached_by"]
    far = int(farthest.max())
    # The prices are sums of fractions: a rounding error must not lift the bound by one.
    load = int(np.ceil(price.sum() / max(1, len(robots)) - 1e-6))
    load_length = n_goals + int(np.ceil(nav_price.sum() - 1e-6))
    length = max(n_goals + far - 1, load_length)
    candidates = [(far, "farthest goal"), (load, "load (priced stops over the robots)")]

    makespan_s = dwell_s = stops_s = None
    if seconds is not None:
        per_stop = _goals_per_stop(num_cells, goal_cells, reaches, all_dist)
        makespan_s, dwell_s, stops_s = seconds.bound(goal_cells, reached_by, per_stop)

    def result(lp_t: float | None, note: str) -> Bounds:
        best = candidates
        if lp_t is not None:
            best = [*candidates, (int(np.ceil(lp_t - 1e-6)), "LP stop cover with layered walks")]
        # The largest wins; on ties the first listed (the cheapest argument).
        makespan, how = max(best, key=lambda c: c[0])
        methods = [
            f"makespan: {how}{note}",
            "length: "
            + ("goals + farthest goal" if length > load_length else "goals + priced navigations"),
        ]
        return Bounds(
            makespan,
            length,
            "; ".join(methods),
            lp_t,
            far,
            time.perf_counter() - t0,
            load,
            load_length,
            makespan_s,
            dwell_s,
            int(cover["pairs"]),
            stops_s,
        )

    if on_cheap is not None:
        on_cheap(result(None, " (LP left out: the run ended before it)"))
    if not solve_lp:
        return result(None, " (LP left out: the run ended before it)")
    # Each distinct stop is one non-zero of the LP's covering rows: past the size limit the
    # per-robot arrays are not even built.
    lp_t = None
    if cover["pairs"] <= MAX_LP_NONZEROS:
        lp_t = _lp_bound(
            robots,
            _lp_pairs(num_cells, goal_cells, reaches, all_dist),
            list(all_dist.astype(np.int64)),
            n_goals,
            time_limit,
        )
    return result(lp_t, "" if lp_t is not None else " (LP too large or unfinished)")


def _goals_per_stop(
    num_cells: int, goal_cells: np.ndarray, reaches: list[np.ndarray], all_dist: np.ndarray
) -> np.ndarray:
    """m_r per robot: the most goals of ``goal_cells`` one cell connected to its start reaches
    (pairs counted with repeats: a repeat only raises m_r, which weakens the bound, never
    invalidates it)."""
    is_goal = np.zeros(num_cells, dtype=bool)
    is_goal[goal_cells] = True
    out = np.zeros(len(reaches), dtype=np.int64)
    for r, pairs in enumerate(reaches):
        cells = pairs[is_goal[pairs[:, 1]], 0]
        cells = cells[all_dist[r, cells] >= 0]
        out[r] = np.bincount(cells, minlength=1).max() if len(cells) else 0
    return out


# The dwell LP's size past which only its closed-form relaxation (the team's least dwell per
# goal summed, over the robots) is used: classes x robots variables.
MAX_DWELL_LP_VARIABLES = 200_000


@dataclass(frozen=True)
class _SecondsModel:
    """What the bound in seconds reads (module docstring): per robot its start pixel, actuation
    radius (px), speed (m/s), actuation time (s), stop time (s) and finish pixel (row, col;
    NaN without one), the resolution and every cell's centre."""

    starts: np.ndarray  # (robots, 2) row, col
    radii: np.ndarray  # (robots,) px
    speeds: np.ndarray  # (robots,) m/s
    actuation_times: np.ndarray  # (robots,) s
    resolution: float
    centres: np.ndarray  # (cells, 2) row, col
    stop_times: np.ndarray  # (robots,) s
    finishes: np.ndarray  # (robots, 2) row, col; NaN: none

    def bound(
        self, goal_cells: np.ndarray, reached_by: np.ndarray, per_stop: np.ndarray
    ) -> tuple[float, float, float]:
        """(the bound in seconds, its dwell part, its stops part)."""
        reached = reached_by.astype(bool)
        centre = self.centres[goal_cells].astype(np.float64)  # (goals, 2)
        starts = self.starts.astype(np.float64)
        radii = self.radii[:, None]
        to_goal = np.hypot(*(centre[None, :, :] - starts[:, None, :]).transpose(2, 0, 1))
        has_finish = ~np.isnan(self.finishes[:, 0])
        finishes = np.where(has_finish[:, None], self.finishes, 0.0)
        from_goal = np.hypot(*(centre[None, :, :] - finishes[:, None, :]).transpose(2, 0, 1))
        from_goal = np.where(has_finish[:, None], np.maximum(0.0, from_goal - radii), 0.0)
        px = np.maximum(0.0, to_goal - radii) + from_goal  # (robots, goals)
        dwell_one = self.actuation_times + self.stop_times
        farthest = px * self.resolution / self.speeds[:, None] + dwell_one[:, None]
        farthest = np.where(reached, farthest, np.inf).min(axis=0).max()
        home = np.hypot(*(finishes - starts).T) * self.resolution / self.speeds
        finish = float(np.where(has_finish, home, 0.0).max())
        rate = self.actuation_times + self.stop_times / np.maximum(per_stop, 1)
        dwell = _dwell_bound(reached, rate)
        stops = dwell
        hop = self.hops(centre, reached)
        if (hop > 0).any():
            # One goal per stop (the hop is positive only then) and a drive of at least the
            # hop before every goal but the robot's first.
            alone = self.actuation_times + self.stop_times + hop
            stops = _dwell_bound(reached, np.where(hop > 0, alone, rate), hop)
        return float(max(farthest, finish, dwell, stops)), dwell, stops

    def hops(self, centre: np.ndarray, reached: np.ndarray) -> np.ndarray:
        """e_r per robot (module docstring, *stops*): the least drive in seconds between two
        goals r actuates one after the other, max(0, D_r - 2 R_r) x resolution / v_r, D_r the
        least distance (px) from a goal r reaches to its nearest other goal's centre."""
        from scipy.spatial import cKDTree

        if len(centre) < 2:
            return np.zeros(len(self.radii))
        nearest, _ = cKDTree(centre).query(centre, k=2)
        gap = nearest[:, 1]  # (goals,) to the nearest other goal's centre; 0 for a shared one
        least = np.where(reached, gap[None, :], np.inf).min(axis=1)
        least = np.where(np.isfinite(least), least, 0.0)
        return np.maximum(0.0, least - 2.0 * self.radii) * self.resolution / self.speeds


def _dwell_bound(reached: np.ndarray, rate: np.ndarray, credit: np.ndarray | None = None) -> float:
    """min T s.t. the goals, each actuated by one robot reaching it, cost each robot r at most
    T + ``credit[r]`` at ``rate[r]`` seconds per goal (module docstring): the LP over the goal
    classes, or past MAX_DWELL_LP_VARIABLES its relaxation (sum_g min_r rate - sum credit) /
    robots."""
    robots, goals = reached.shape
    if goals == 0:
        return 0.0
    credit = np.zeros(robots) if credit is None else np.asarray(credit, dtype=np.float64)
    cheapest = float(
        max(0.0, np.where(reached, rate[:, None], np.inf).min(axis=0).sum() - credit.sum()) / robots
    )
    packed = np.packbits(reached.T, axis=1)  # (goals, ceil(robots / 8)) class keys
    keys, first, counts = np.unique(packed, axis=0, return_index=True, return_counts=True)
    member = reached[:, first].T  # (classes, robots)
    classes = len(keys)
    pairs = np.argwhere(member)  # (variables, 2): class, robot
    if len(pairs) > MAX_DWELL_LP_VARIABLES:
        return cheapest
    from scipy.optimize import linprog
    from scipy.sparse import coo_matrix

    n_var = len(pairs) + 1  # x[S, r] for each pair, then T
    var = np.arange(len(pairs))
    a_eq = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], var)), shape=(classes, n_var)).tocsr()
    a_ub = coo_matrix(
        (
            np.concatenate([rate[pairs[:, 1]], -np.ones(robots)]),
            (
                np.concatenate([pairs[:, 1], np.arange(robots)]),
                np.concatenate([var, np.full(robots, n_var - 1)]),
            ),
        ),
        shape=(robots, n_var),
    ).tocsr()
    cost = np.zeros(n_var)
    cost[-1] = 1.0
    res = linprog(
        cost,
        A_ub=a_ub,
        b_ub=credit,
        A_eq=a_eq,
        b_eq=counts.astype(np.float64),
        bounds=(0, None),
        method="highs-ds",
    )
    if res.status != 0:
        return cheapest
    # A vertex of the LP is exact up to the solver's tolerance: step back by it, so that a
    # rounding error never lifts the bound above a schedule that meets it exactly.
    return max(cheapest, float(res.fun) * (1.0 - 1e-9) - 1e-6)


def _lp_bound(
    robots: Sequence[RobotGraph], pairs: list, dists: list, n_goals: int, time_limit: float
) -> float | None:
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
    a_ub = coo_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n_row, n_var)
    ).tocsr()
    b_ub = np.zeros(n_row)
    b_ub[:n_goals] = -1.0
    upper = np.ones(n_var)
    upper[t_var] = np.inf
    for m in m_vars:
        upper[m] = np.inf
    cost = np.zeros(n_var)
    cost[t_var] = 1.0
    # Interior point with crossover to an exact vertex (faster than dual simplex on these
    # covers); never PDLP, whose first-order optimum is approximate and so proves nothing.
    res = linprog(
        cost,
        A_ub=a_ub,
        b_ub=b_ub,
        bounds=np.stack([np.zeros(n_var), upper], axis=1),
        method="highs-ipm",
        options={"time_limit": float(time_limit), "presolve": True},
    )
    return float(res.fun) if res.status == 0 else None


def lower_bounds(
    grid: Any,
    *,
    time_limit: float = 30.0,
    timing: Any = None,
    solve_lp: bool = True,
    on_cheap: Callable[[Bounds], None] | None = None,
    units: Any = None,
) -> Bounds:
    """Lower bounds for the task ``actmap run`` writes for ``grid`` (a WaypointGrid): every
    robot, goal = every feasible goal; with ``timing`` (``actmap.makespan.RoutingTiming``, with
    starts and actuation radii) also ``makespan_s``, a bound on the timed schedule's
    makespan. With ``units`` (``actmap.capabilities.Units``: the typed task of a scenario with
    capabilities) the goals are the feasible (goal, capability) units, each the virtual goal
    cell its capable robots reach (a stop's actuations are then its units': one actuation
    each, at the stand's centre), so the argument above holds for the typed task as it is."""
    num_cells = grid.cell_rows * grid.cell_cols
    goals = np.asarray(grid.goals)[~np.asarray(grid.unfeasible, dtype=bool)]
    robots = [RobotGraph(r.edges, r.reach, int(r.start)) for r in grid.robots]
    if units is not None:
        goals = units.virtual[~units.unfeasible]
        robots = [
            RobotGraph(r.edges, reach, int(r.start)) for r, reach in zip(grid.robots, units.reach)
        ]
    seconds = None
    if timing is not None:
        if not len(timing.starts) == len(timing.actuation_radii) == len(robots):
            raise InputError("bounds: the timing needs a start and an actuation radius per robot")
        from .makespan import cell_centres

        centres = cell_centres(grid)
        if units is not None:  # a unit's virtual cell is its goal's
            goal_cells = np.asarray(grid.goals, dtype=np.int64)
            centres = np.concatenate([centres, centres[goal_cells[units.goal]]])
        finishes = np.full((len(robots), 2), np.nan)
        for r in range(len(robots)):
            pixel = timing.finish_pixel(r)
            if pixel is not None:
                finishes[r] = pixel
        seconds = _SecondsModel(
            np.asarray(timing.starts, dtype=np.float64).reshape(-1, 2),
            np.asarray(timing.actuation_radii, dtype=np.float64),
            np.asarray(timing.speeds, dtype=np.float64),
            np.asarray(timing.actuation_times, dtype=np.float64),
            float(timing.resolution),
            centres,
            np.asarray([timing.stop_time(r) for r in range(len(robots))], dtype=np.float64),
            finishes,
        )
    if units is not None:
        num_cells += len(units)
    return task_lower_bounds(
        num_cells,
        robots,
        goals,
        time_limit=time_limit,
        seconds=seconds,
        solve_lp=solve_lp,
        on_cheap=on_cheap,
    )
