"""PDDL coverage problems generated from a :class:`WaypointGrid`, and their grounded tasks.

The domain is ``data/domains/coverage.pddl``: ``(at ?r ?w)``, ``(connected ?r ?from ?to)``,
``(reachable ?r ?from ?to)``, ``(actuated ?w)``; actions ``navigate`` and ``actuate``. A robot's
facts are exactly its cell graph on the grid: ``(at r start)``, ``(connected r a b)`` in both
directions for every edge, ``(reachable r from goal)`` for every reach pair. Because EC and the
grid come from the same rules, a goal is reachable in these facts iff its estimated cost is
>= 0 (see :mod:`actmap.waypoints`).

A scenario whose goals need capabilities uses the typed domain of :mod:`actmap.capability_pddl`
instead, built from the same facts.

Output is deterministic: waypoints are named ``wp_<cell row>_<cell col>`` and listed by cell
id, robots in the given order, facts sorted; the same inputs give byte-identical text.

The facts exist once, as the grid's integer arrays (``RobotFacts``, native): the text is
rendered from them by the native writer (to a string, or straight to a file in blocks), a
robot's grounded task is built from them without any text (:func:`robot_task`, equal to
parsing and grounding the text; a :class:`CoverageTask`, which reads a plan of its operator
ids as cell ids), and the validator's model of the full problem answers membership from them
(:class:`CoverageInit`) instead of holding millions of tuples.
"""

from __future__ import annotations

import operator
import os
import re
from collections.abc import Iterable, Iterator, Sequence
from typing import Any

import numpy as np

from . import _core
from ._core import RobotFacts
from ._errors import GridError, InputError, RobotError
from .coverage_plan import CoveragePlan
from .names import name_problem, pddl_name
from .planning import SearchResult, Task
from .validation.model import Atom, AtomSet, Literal, Problem
from .waypoints import RobotCells, WaypointGrid, waypoint_names

__all__ = [
    "CoverageInit",
    "CoverageTask",
    "RobotFacts",
    "coverage_model",
    "coverage_problem",
    "coverage_task",
    "problem_text",
    "robot_facts",
    "robot_task",
    "single_robot_problem",
    "write_problem",
]

_WAYPOINT = re.compile(r"wp_[0-9]+_[0-9]+\Z")


def _shown(name: str) -> str:
    """A name as echoed in a message, cut to 60 characters."""
    return name if len(name) <= 60 else name[:60] + "..."


def _check_grid(grid: object) -> None:
    if not isinstance(grid, WaypointGrid):
        raise InputError(
            f"grid must be an actmap WaypointGrid (actmap.waypoint_grid), got {type(grid).__name__}"
        )


# Robot names need no check here: a grid's robots passed the name rule when the grid was built
# (C++ check_robot_names, actuation/robot_model.hpp). A problem name follows the same rule.
def _check_name(name: object) -> str:
    if name_problem(name) is not None:
        shown = _shown(name) if isinstance(name, str) else type(name).__name__
        raise GridError(
            f"problem name '{shown}' (argument name=, the scenario's 'name'): "
            "not a PDDL name (a letter, then letters, digits, '_' or '-'; at most "
            "128 characters)"
        )
    return name  # type: ignore[return-value]


def _cells(values: Any) -> np.ndarray:
    """Cell ids as a contiguous int32 array: an integer array as it is, anything else checked
    id by id (2.7 is not silently 2; a string is not a sequence of ids)."""
    if isinstance(values, np.ndarray) and values.dtype.kind in "iu":
        if values.size and (values.min() < 0 or values.max() >= 2**31):
            bad = values[(values < 0) | (values >= 2**31)].reshape(-1)[0]
            raise GridError(f"goals: cell id {int(bad)} is not a cell of the grid")
        return np.ascontiguousarray(values.astype(np.int32, copy=False).reshape(-1))
    return np.asarray(_goal_ids(values), dtype=np.int32)


def _robot_index(grid: WaypointGrid, robot: object) -> int:
    if isinstance(robot, (bool, float)):
        raise InputError(f"robot must be a robot index, got {type(robot).__name__} {robot!r}")
    try:
        index = operator.index(robot)  # type: ignore[arg-type]
    except TypeError:
        raise InputError(f"robot must be a robot index, got {type(robot).__name__}") from None
    if not 0 <= index < len(grid.robots):
        raise RobotError(f"robot index {index} outside 0..{len(grid.robots) - 1}")
    return index


def _facts_list(facts: object) -> list[RobotFacts]:
    if isinstance(facts, (str, bytes)) or not isinstance(facts, Iterable):
        raise InputError(f"facts must be a sequence of RobotFacts, got {type(facts).__name__}")
    out = list(facts)
    for f in out:
        if not isinstance(f, RobotFacts):
            raise InputError(
                f"facts: expected RobotFacts (actmap.coverage.robot_facts), got {type(f).__name__}"
            )
    return out


def _feasible_goals(grid: WaypointGrid) -> np.ndarray:
    return _cells(np.asarray(grid.goals)[~np.asarray(grid.unfeasible, dtype=bool)])


class CoverageInit(AtomSet):
    """The initial state of a coverage problem, answered from the robots' integer arrays.

    ``("at", r, w)`` holds iff w is r's start cell, ``("connected", r, a, b)`` iff (a, b) or
    (b, a) is one of r's edges, ``("reachable", r, a, g)`` iff (a, g) is one of r's reach pairs:
    the atoms the problem text lists, in the same order when iterated (robots lower-cased, as
    the PDDL reader gives them). Membership is a binary search in sorted keys, so the set costs
    a few bytes per fact instead of a tuple of strings each. Every waypoint it names is an
    object of the model that :func:`coverage_model` builds from the same arrays, so
    :meth:`check` looks at one atom of each predicate per robot (types and arities).
    """

    def __init__(self, grid: WaypointGrid, robots: Sequence[Any]) -> None:
        self._grid = grid
        n = int(grid.cell_rows) * int(grid.cell_cols)
        self._all_names: list[str] | None = None
        self._index = {r.pddl_name: k for k, r in enumerate(robots)}
        self._names = [r.pddl_name for r in robots]
        self._starts = [int(r.start) for r in robots]
        self._edges = [np.asarray(r.edges, dtype=np.int64).reshape(-1, 2) for r in robots]
        self._reach = [np.asarray(r.reach, dtype=np.int64).reshape(-1, 2) for r in robots]
        # An edge is stored once, as (smaller, larger) cell: (connected r a b) holds iff
        # (min, max) is an edge. The grid lists both kinds of pairs ascending, so the keys come
        # sorted and sorting is only a fallback.
        self._edge_keys = [
            _sorted_keys(np.minimum(e[:, 0], e[:, 1]) * n + np.maximum(e[:, 0], e[:, 1]))
            for e in self._edges
        ]
        self._reach_keys = [_sorted_keys(p[:, 0] * n + p[:, 1]) for p in self._reach]
        self._n = n
        self._cell_of: dict[str, int] = {}

    def _cell(self, name: object) -> int:
        """The cell id of ``wp_<row>_<col>`` (the grid's ``cell_of_name``, the naming rule's one
        parser), or -1 for anything else. Atoms come lower-cased from the validator; a name
        in another case is not one of the problem's waypoint objects."""
        cell = self._cell_of.get(name)  # type: ignore[arg-type]
        if cell is None:
            cell = -1
            if isinstance(name, str):
                try:
                    cell = int(self._grid.cell_of_name(name))
                except GridError:
                    pass
            if len(self._cell_of) < 1_000_000:
                self._cell_of[name] = cell  # type: ignore[index]
        return cell

    def _name(self, cell: int) -> str:
        if self._all_names is None:  # every cell named once, by the grid's rule
            self._all_names = waypoint_names(self._grid, np.arange(self._n))
        return self._all_names[cell]

    @staticmethod
    def _has(keys: np.ndarray, key: int) -> bool:
        i = int(np.searchsorted(keys, key))
        return i < len(keys) and int(keys[i]) == key

    def __contains__(self, atom: object) -> bool:
        if not isinstance(atom, tuple) or len(atom) < 3:
            return False
        k = self._index.get(atom[1])
        if k is None:
            return False
        pred = atom[0]
        if pred == "at":
            return len(atom) == 3 and self._cell(atom[2]) == self._starts[k] >= 0
        if len(atom) != 4 or pred not in ("connected", "reachable"):
            return False
        a, b = self._cell(atom[2]), self._cell(atom[3])
        if a < 0 or b < 0:
            return False
        if pred == "connected":
            return self._has(self._edge_keys[k], min(a, b) * self._n + max(a, b))
        return self._has(self._reach_keys[k], a * self._n + b)

    def __iter__(self) -> Iterator[Atom]:
        w = self._name
        for r, start, edges, reach in zip(self._names, self._starts, self._edges, self._reach):
            yield ("at", r, w(start))
            for a, b in edges.tolist():
                yield ("connected", r, w(a), w(b))
                yield ("connected", r, w(b), w(a))
            for a, g in reach.tolist():
                yield ("reachable", r, w(a), w(g))

    def __len__(self) -> int:
        return sum(1 + 2 * len(k) + len(p) for k, p in zip(self._edge_keys, self._reach_keys))

    def check(self, check_atom: Any) -> str | None:
        w = self._name
        for r, start, edges, reach in zip(self._names, self._starts, self._edges, self._reach):
            atoms: list[Atom] = [("at", r, w(start))]
            if len(edges):
                atoms.append(("connected", r, w(int(edges[0, 0])), w(int(edges[0, 1]))))
            if len(reach):
                atoms.append(("reachable", r, w(int(reach[0, 0])), w(int(reach[0, 1]))))
            for atom in atoms:
                message = check_atom(atom)
                if message:
                    return f"atom {atom!r}: {message}"
        return None


def _sorted_keys(keys: np.ndarray) -> np.ndarray:
    """``keys`` ascending without repeats (one linear check when they already are)."""
    if len(keys) < 2 or bool(np.all(keys[1:] > keys[:-1])):
        return keys
    return np.unique(keys)


def _model(
    grid: WaypointGrid, name: str, robots: Sequence[RobotCells], goals: np.ndarray
) -> Problem:
    used = np.zeros(grid.cell_rows * grid.cell_cols, dtype=bool)
    for r in robots:
        used[r.start] = True
        used[np.asarray(r.edges).reshape(-1)] = True
        used[np.asarray(r.reach).reshape(-1)] = True
    used[goals] = True
    # PDDL names are case-insensitive and the validator's reader lower-cases them.
    objects: dict[str, tuple[str, ...]] = {r.pddl_name: ("robot",) for r in robots}
    objects.update((grid.waypoint_name(int(c)), ("waypoint",)) for c in np.flatnonzero(used))
    goal = tuple(Literal(("actuated", grid.waypoint_name(int(g)))) for g in goals.tolist())
    return Problem(pddl_name(name), "coverage", objects, CoverageInit(grid, robots), goal)


def _full(grid: WaypointGrid, name: str) -> tuple[list[RobotCells], np.ndarray]:
    _check_grid(grid)
    _check_name(name)
    return list(grid.robots), _feasible_goals(grid)


def _all_facts(grid: WaypointGrid) -> list[RobotFacts]:
    return [_core.robot_facts(grid, k) for k in range(len(grid.robots))]


def coverage_model(grid: WaypointGrid, *, name: str = "coverage") -> Problem:
    """The validator's :class:`~actmap.validation.Problem` of :func:`coverage_problem`, built
    from the grid's arrays (a :class:`CoverageInit` initial state; no text, no tuples)."""
    robots, goals = _full(grid, name)
    return _model(grid, name, robots, goals)


def problem_text(grid: WaypointGrid, name: str, facts: Sequence[RobotFacts], goals: Any) -> str:
    """The PDDL problem ``name`` with these robots' facts and goal cells (native writer)."""
    _check_grid(grid)
    return _core.coverage_problem_text(grid, _check_name(name), _facts_list(facts), _cells(goals))


def write_problem(
    path: str | os.PathLike[str],
    grid: WaypointGrid,
    name: str,
    facts: Sequence[RobotFacts],
    goals: Any,
    *,
    stop: Any = None,
) -> None:
    """Writes :func:`problem_text` to ``path`` in blocks, without the text in memory. ``stop``
    (an ``actmap.planning.StopToken``) ends the writing from another thread between two blocks:
    PlanningError, and the file holds only a prefix of the text. A file the system refuses
    (no such folder, disk full, a file-size limit) is the errno's OSError, as open() raises
    it."""
    _check_grid(grid)
    if isinstance(path, bytes) or not isinstance(path, (str, os.PathLike)):
        raise InputError(f"path must be a file path, got {type(path).__name__}")
    _core.write_coverage_problem(
        os.fspath(path), grid, _check_name(name), _facts_list(facts), _cells(goals), stop
    )


def robot_facts(
    grid: WaypointGrid, robot: int, goals: Any = None, *, margin: int | None = None
) -> RobotFacts:
    """Robot ``robot``'s facts: all of them (``margin`` None), or only those that can matter to
    a plan for ``goals``: the cells reaching them, the breadth-first-tree paths from the start
    to those, and the cells within ``margin`` steps (see ``coverage_task.hpp`` for why every
    plan of the pruned task is one of the full task, and why it stays solvable)."""
    _check_grid(grid)
    index = _robot_index(grid, robot)
    if margin is None:
        return _core.robot_facts(grid, index)
    if isinstance(margin, bool) or not isinstance(margin, int) or margin < 0:
        raise InputError(f"margin must be an integer >= 0 or None, got {margin!r:.60}")
    return _core.robot_facts(grid, index, _cells(goals), margin)


class CoverageTask(Task):
    """A single-robot coverage task built from the grid (:func:`robot_task`): a
    :class:`~actmap.planning.Task` that also knows what each operator does on the grid, so that
    a plan of its operator ids is read as cell ids (:meth:`plan_of`), not from names."""

    __slots__ = ("grid", "robot", "_kinds", "_a", "_b")

    def __init__(
        self,
        core_task: _core.StripsTask,
        grid: WaypointGrid,
        robot: int,
        kinds: np.ndarray,
        a: np.ndarray,
        b: np.ndarray,
    ) -> None:
        super().__init__(core_task)
        self.grid = grid
        self.robot = robot  # the robot's index in grid.robots
        self._kinds, self._a, self._b = kinds, a, b

    def plan_of(self, result: SearchResult) -> CoveragePlan:
        """The plan of a search of this task (its operator ids) as a :class:`CoveragePlan`."""
        ops = np.asarray(result.operators, dtype=np.int64)
        return CoveragePlan.of_robot(
            self.grid, self.robot, self._kinds[ops], self._a[ops], self._b[ops]
        )


def robot_task(grid: WaypointGrid, facts: RobotFacts, goals: Any) -> CoverageTask:
    """The grounded single-robot task of ``facts`` with goals ``goals`` (cell ids, no
    repeats), built natively without text (GIL released): the task that parsing and grounding
    :func:`problem_text` with the coverage domain gives, fact for fact and operator for
    operator."""
    _check_grid(grid)
    facts = _facts_list([facts])[0]
    index = [k for k, r in enumerate(grid.robots) if r.name == facts.name]
    if not index:
        raise RobotError(f"robot '{_shown(facts.name)}': its facts are not of a robot of this grid")
    core_task, kinds, a, b = _core.coverage_task(grid, facts, _cells(goals))
    return CoverageTask(core_task, grid, index[0], kinds, a, b)


def coverage_task(grid: WaypointGrid, *, name: str = "coverage") -> tuple[str, Problem]:
    """The full problem of :func:`coverage_problem` both as PDDL text and as the validator's
    :class:`~actmap.validation.Problem` model, built from the same facts (no text round trip)."""
    robots, goals = _full(grid, name)
    return (
        _core.coverage_problem_text(grid, name, _all_facts(grid), goals),
        _model(grid, name, robots, goals),
    )


def coverage_problem(grid: WaypointGrid, *, name: str = "coverage") -> str:
    """The full multi-robot coverage problem: all robots' facts, goal = every goal waypoint
    feasible for at least one robot (the ``unfeasible`` ones are left out, so the task is
    solvable). Objects: the robots, and the waypoints the facts or goals mention."""
    _, goals = _full(grid, name)
    return _core.coverage_problem_text(grid, name, _all_facts(grid), goals)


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
        raise InputError(
            f"require_feasible must be True or False, got {type(require_feasible).__name__}"
        )
    robots = list(grid.robots)
    if isinstance(robot, str):
        matches = [k for k, r in enumerate(robots) if r.name == robot]
        if not matches:
            raise RobotError(f"robot '{_shown(robot)}': not in this waypoint grid")
        index = matches[0]
        cells = robots[index]
    else:
        if isinstance(robot, (bool, float)):
            raise InputError(f"robot must be a robot name or index, got {type(robot).__name__}")
        try:
            index = operator.index(robot)
        except TypeError:
            raise InputError(
                f"robot must be a robot name or index, got {type(robot).__name__}"
            ) from None
        if not 0 <= index < len(robots):
            raise RobotError(f"robot index {index} outside 0..{len(robots) - 1}")
        cells = robots[index]
    all_goals = np.asarray(grid.goals)
    feasible = np.asarray(cells.feasible)
    if goals is None:
        chosen = all_goals[feasible]
    else:
        chosen = np.unique(np.asarray(_goal_ids(goals), dtype=np.int64))
        at = np.searchsorted(all_goals, chosen)
        at = np.minimum(at, max(len(all_goals) - 1, 0))
        if len(chosen) and (len(all_goals) == 0 or np.any(all_goals[at] != chosen)):
            bad = chosen if len(all_goals) == 0 else chosen[all_goals[at] != chosen]
            raise GridError(f"cell ids {bad.tolist()[:10]} are not goal waypoints of the grid")
        if require_feasible and len(chosen) and not np.all(feasible[at]):
            bad = chosen[~feasible[at]]
            shown = ", ".join(grid.waypoint_name(int(c)) for c in bad.tolist()[:10])
            raise RobotError(
                f"robot '{cells.name}': goals not feasible for it: {shown}"
                + (" ..." if len(bad) > 10 else "")
            )
        chosen = chosen.astype(np.int32)
    return problem_text(
        grid, name or f"coverage-{cells.name}", [_core.robot_facts(grid, index)], chosen
    )
