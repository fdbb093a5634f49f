"""PDDL coverage problems generated from a :class:`WaypointGrid`.

The domain is ``data/domains/coverage.pddl``: ``(at ?r ?w)``, ``(connected ?r ?from ?to)``,
``(reachable ?r ?from ?to)``, ``(actuated ?w)``; actions ``navigate`` and ``actuate``. A robot's
facts are exactly its cell graph on the grid: ``(at r start)``, ``(connected r a b)`` in both
directions for every edge, ``(reachable r from goal)`` for every reach pair. Because EC and the
grid come from the same rules, a goal is reachable in these facts iff its estimated cost is
>= 0 (see :mod:`actmap.waypoints`).

Output is deterministic: waypoints are named ``wp_<cell row>_<cell col>`` and listed by cell
id, robots in the given order, facts sorted; the same inputs give byte-identical text.
"""

from __future__ import annotations

import operator
import re
from collections.abc import Iterable, Sequence

import numpy as np

from ._errors import GridError, InputError, RobotError
from .validation.model import Literal, Problem
from .waypoints import RobotCells, WaypointGrid

__all__ = ["coverage_problem", "coverage_task", "single_robot_problem"]

_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_\-]*\Z")
_WAYPOINT = re.compile(r"wp_[0-9]+_[0-9]+\Z")
_PER_LINE = 12


def _shown(name: str) -> str:
    """A name as echoed in a message, cut to 60 characters."""
    return name if len(name) <= 60 else name[:60] + "..."


def _check_grid(grid: object) -> None:
    if not isinstance(grid, WaypointGrid):
        raise InputError(f"grid must be an actmap WaypointGrid (actmap.waypoint_grid), got "
                         f"{type(grid).__name__}")


def _check_robot_names(robots: Sequence[RobotCells]) -> None:
    seen: set[str] = set()
    for r in robots:
        if not _NAME.match(r.name):
            raise RobotError(
                f"robot '{_shown(r.name)}' (the robot's name in the scenario): not a PDDL name "
                "(a letter, then letters, digits, '_' or '-')"
            )
        if _WAYPOINT.match(r.name):
            raise RobotError(f"robot '{r.name}': clashes with the waypoint naming scheme")
        if r.name.lower() in seen:
            raise RobotError(f"robot '{r.name}': duplicate robot name (PDDL is case-insensitive)")
        seen.add(r.name.lower())


def _names(grid: WaypointGrid) -> list[str]:
    return [f"wp_{i}_{j}" for i in range(grid.cell_rows) for j in range(grid.cell_cols)]


def _robot_facts(r: RobotCells, names: list[str], atoms: list[tuple[str, ...]],
                 used: np.ndarray) -> None:
    n = r.name
    atoms.append(("at", n, names[r.start]))
    used[r.start] = True
    edges = r.edges
    if len(edges):
        used[edges.ravel()] = True
        for a, b in edges.tolist():
            na, nb = names[a], names[b]
            atoms.append(("connected", n, na, nb))
            atoms.append(("connected", n, nb, na))
    reach = r.reach
    if len(reach):
        used[reach.ravel()] = True
        atoms.extend([("reachable", n, names[a], names[b]) for a, b in reach.tolist()])


class _Facts:
    """The facts of one coverage problem, computed once: rendered as PDDL text and as the
    validator's model from the same tuples, so the two cannot drift apart."""

    def __init__(self, name: str, robots: Sequence[RobotCells], goals: np.ndarray,
                 grid: WaypointGrid) -> None:
        if not isinstance(name, str) or not _NAME.match(name):
            shown = _shown(name) if isinstance(name, str) else type(name).__name__
            raise GridError(f"problem name '{shown}' (argument name=, the scenario's 'name'): "
                            "not a PDDL name (a letter, then letters, digits, '_' or '-')")
        names = _names(grid)
        used = np.zeros(grid.cell_rows * grid.cell_cols, dtype=bool)
        self.init: list[tuple[str, ...]] = []
        for r in robots:
            _robot_facts(r, names, self.init, used)
        used[goals] = True
        self.name = name
        self.robots = [r.name for r in robots]
        self.waypoints = [names[i] for i in np.flatnonzero(used).tolist()]
        self.goals = [names[g] for g in goals.tolist()]

    def text(self) -> str:
        w = self.waypoints
        object_lines = [
            "    " + " ".join(w[i : i + _PER_LINE]) for i in range(0, len(w), _PER_LINE)
        ]
        parts = [
            f"(define (problem {self.name})",
            "  (:domain coverage)",
            "  (:objects",
            "    " + " ".join(self.robots) + " - robot",
            *object_lines,
            "    - waypoint)",
            "  (:init",
            *["    (" + " ".join(atom) + ")" for atom in self.init],
            "  )",
            "  (:goal (and",
            *[f"    (actuated {g})" for g in self.goals],
            "  ))",
            ")",
            "",
        ]
        return "\n".join(parts)

    def model(self) -> Problem:
        # PDDL names are case-insensitive and the validator's reader lower-cases them.
        objects = {r.lower(): ("robot",) for r in self.robots}
        objects.update((w, ("waypoint",)) for w in self.waypoints)
        # Every atom names its robot second; waypoint names are lower case already.
        lower = {r: r.lower() for r in self.robots}
        if all(k == v for k, v in lower.items()):
            init = frozenset(self.init)
        else:
            init = frozenset((a[0], lower[a[1]], *a[2:]) for a in self.init)
        goal = tuple(Literal(("actuated", g)) for g in self.goals)
        return Problem(self.name.lower(), "coverage", objects, init, goal)


def _problem(name: str, robots: Sequence[RobotCells], goals: np.ndarray,
             grid: WaypointGrid) -> str:
    return _Facts(name, robots, goals, grid).text()


def _full_facts(grid: WaypointGrid, name: str) -> _Facts:
    _check_grid(grid)
    robots = list(grid.robots)
    _check_robot_names(robots)
    goals = np.asarray(grid.goals)[~np.asarray(grid.unfeasible)]
    return _Facts(name, robots, goals, grid)


def _goal_ids(goals: object) -> list[int]:
    """Goal cell ids: integers (2.7 is not silently 2) that fit int64."""
    if isinstance(goals, (str, bytes)) or not isinstance(goals, Iterable):
        raise InputError(f"goals must be a sequence of goal cell ids, got {type(goals).__name__}")
    values = goals.tolist() if isinstance(goals, np.ndarray) else list(goals)
    out = []
    for g in values:
        if isinstance(g, (bool, float)):
            raise InputError(f"goals: cell ids must be integers, got {type(g).__name__} {g!r}")
        try:
            i = operator.index(g)
        except TypeError:
            raise InputError(f"goals: cell ids must be integers, got {type(g).__name__}") from None
        if not 0 <= i < 2**31:
            raise GridError(f"goals: cell id {i} is not a goal waypoint of the grid")
        out.append(i)
    return out


def coverage_task(grid: WaypointGrid, *, name: str = "coverage") -> tuple[str, Problem]:
    """The full problem of :func:`coverage_problem` both as PDDL text and as the validator's
    :class:`~actmap.validation.Problem` model, built from the same facts (no text round trip)."""
    facts = _full_facts(grid, name)
    return facts.text(), facts.model()


def coverage_problem(grid: WaypointGrid, *, name: str = "coverage") -> str:
    """The full multi-robot coverage problem: all robots' facts, goal = every goal waypoint
    feasible for at least one robot (the ``unfeasible`` ones are left out, so the task is
    solvable). Objects: the robots, and the waypoints the facts or goals mention."""
    return _full_facts(grid, name).text()


def single_robot_problem(
    grid: WaypointGrid,
    robot: str | int,
    goals: Iterable[int] | None = None,
    *,
    name: str | None = None,
    require_feasible: bool = True,
) -> str:
    """The single-agent problem of one robot (given by name or index) for a subset of goals
    (goal cell ids; default: every goal feasible for it). Only that robot's facts appear.

    With ``require_feasible=False`` goals the robot cannot achieve are allowed (the task is then
    unsolvable): the paper's configuration without EC hands every goal to every robot and lets
    the planner's relaxed exploration find which it can reach.

    Raises:
        RobotError: unknown robot, or (unless ``require_feasible`` is False) a goal not feasible
            for this robot.
        GridError: a goal id that is not a goal waypoint of the grid.
    """
    _check_grid(grid)
    if name is not None and not isinstance(name, str):
        raise InputError(f"name must be a str or None, got {type(name).__name__}")
    if not isinstance(require_feasible, bool):
        raise InputError(f"require_feasible must be True or False, got "
                         f"{type(require_feasible).__name__}")
    robots = list(grid.robots)
    if isinstance(robot, str):
        matches = [r for r in robots if r.name == robot]
        if not matches:
            raise RobotError(f"robot '{_shown(robot)}': not in this waypoint grid")
        cells = matches[0]
    else:
        if isinstance(robot, (bool, float)):
            raise InputError(f"robot must be a robot name or index, got {type(robot).__name__}")
        try:
            index = operator.index(robot)
        except TypeError:
            raise InputError(f"robot must be a robot name or index, got "
                             f"{type(robot).__name__}") from None
        if not 0 <= index < len(robots):
            raise RobotError(f"robot index {index} outside 0..{len(robots) - 1}")
        cells = robots[index]
    _check_robot_names([cells])
    all_goals = np.asarray(grid.goals)
    feasible = np.asarray(cells.feasible)
    if goals is None:
        chosen = all_goals[feasible]
    else:
        chosen = np.unique(np.asarray(_goal_ids(goals), dtype=np.int64))
        index = np.searchsorted(all_goals, chosen)
        index = np.minimum(index, max(len(all_goals) - 1, 0))
        if len(chosen) and (len(all_goals) == 0 or np.any(all_goals[index] != chosen)):
            bad = chosen if len(all_goals) == 0 else chosen[all_goals[index] != chosen]
            raise GridError(f"cell ids {bad.tolist()[:10]} are not goal waypoints of the grid")
        if require_feasible and len(chosen) and not np.all(feasible[index]):
            bad = chosen[~feasible[index]]
            shown = ", ".join(grid.waypoint_name(int(c)) for c in bad.tolist()[:10])
            raise RobotError(
                f"robot '{cells.name}': goals not feasible for it: {shown}"
                + (" ..." if len(bad) > 10 else "")
            )
        chosen = chosen.astype(np.int32)
    return _problem(name or f"coverage-{cells.name}", [cells], chosen, grid)
