"""The native domain-independent planner (lama-first, unit cost) behind a typed Python API.

``Task.from_pddl(domain, problem)`` parses and grounds PDDL (paths or text);
``Task.from_strips(...)`` builds a grounded task directly (e.g. a coverage task from a grid).
``solve`` runs lazy greedy best-first search with FF and landmark count under limits and
returns a :class:`SearchResult`; ``solve_many`` solves several tasks in parallel threads.
``relaxed_plan_costs`` and ``relaxed_costs`` give per-fact relaxed costs from the initial state.
All long calls release the GIL; a search stops on its own limits (Ctrl-C cannot reach it).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal, Union

import numpy as np
import numpy.typing as npt

from .. import _core
from .._errors import InputError, PddlError

__all__ = [
    "Action",
    "SearchResult",
    "SearchStats",
    "Task",
    "relaxed_costs",
    "relaxed_plan_costs",
    "solve",
    "solve_many",
]

PddlInput = Union[str, "os.PathLike[str]"]
Status = Literal["solved", "unsolvable", "limit_reached"]


def _read_pddl(value: PddlInput, what: str) -> tuple[str, str]:
    """Returns (text, name for messages): a path of an existing file is read, text kept."""
    if isinstance(value, os.PathLike):
        path = Path(value)
        if not path.is_file():
            raise PddlError(f"{path}: no such PDDL file")
        return path.read_text(), str(path)
    if not isinstance(value, str):
        raise TypeError(f"{what}: expected a path or PDDL text, got {type(value).__name__}")
    if "(" not in value:
        path = Path(value)
        if path.is_file():
            return path.read_text(), str(path)
        raise PddlError(f"{value}: no such PDDL file (and not PDDL text: no '(')")
    if "\n" not in value and _is_file(value):
        return Path(value).read_text(), value
    return value, f"<{what}>"


def _is_file(value: str) -> bool:
    try:
        return Path(value).is_file()
    except (OSError, ValueError):  # e.g. a one-line PDDL text longer than a file name may be
        return False


@dataclass(frozen=True)
class Action:
    """A ground action of a plan: ``str()`` gives ``(navigate r1 wp_0_0 wp_0_1)``."""

    name: str
    args: tuple[str, ...]

    @classmethod
    def parse(cls, text: str) -> Action:
        """Parses ``(name arg...)`` or ``name arg...``."""
        tokens = text.strip().removeprefix("(").removesuffix(")").split()
        if not tokens:
            raise ValueError(f"empty action name {text!r}")
        return cls(tokens[0], tuple(tokens[1:]))

    def __str__(self) -> str:
        return "(" + " ".join((self.name, *self.args)) + ")"


@dataclass(frozen=True)
class SearchStats:
    """Counters and times (seconds) of one run."""

    expansions: int
    evaluations: int
    generated: int
    search_time: float
    grounding_time: float
    parse_time: float
    peak_memory_kb: int
    plan_length: int
    limit: str
    warnings: tuple[str, ...]


@dataclass(frozen=True)
class SearchResult:
    """Outcome of a search: status, plan (ground actions) and statistics."""

    status: Status
    plan: list[Action]
    stats: SearchStats


class Task:
    """A grounded planning task (immutable): integer facts and unit-cost operators."""

    __slots__ = ("_core_task",)

    def __init__(self, core_task: _core.StripsTask) -> None:
        self._core_task = core_task

    @classmethod
    def from_pddl(cls, domain: PddlInput, problem: PddlInput) -> Task:
        """Parses and grounds a domain and a problem, each a file path or PDDL text.

        Raises :class:`actmap.PddlError` (a ValueError) with ``file:line:col: message``.
        """
        dtext, dname = _read_pddl(domain, "domain")
        ptext, pname = _read_pddl(problem, "problem")
        return cls(_core.read_task(dtext, dname, ptext, pname))

    @classmethod
    def from_strips(
        cls,
        facts: Sequence[str],
        init: Iterable[int],
        goal: Iterable[int],
        operators: Iterable[Sequence[object]],
        negative_goal: Iterable[int] = (),
    ) -> Task:
        """Builds a task from fact names, initial/goal fact ids and operators
        ``(name, preconditions, add effects, delete effects[, negative preconditions])``
        (fact ids; unit cost). Raises ValueError on bad ids or duplicate fact names."""
        ops: list[tuple[str, list[int], list[int], list[int]]] = []
        negative: list[list[int]] = []
        for spec in operators:
            if len(spec) not in (4, 5):
                raise InputError(f"operator {spec!r}: expected (name, pre, add, del[, neg])")
            name, pre, add, dele = spec[0], spec[1], spec[2], spec[3]
            ops.append((str(name), _ints(pre), _ints(add), _ints(dele)))
            negative.append(_ints(spec[4]) if len(spec) == 5 else [])
        return cls(
            _core.build_task(
                list(facts), list(init), list(goal), ops, negative, list(negative_goal)
            )
        )

    @property
    def num_facts(self) -> int:
        """Number of facts."""
        return int(self._core_task.num_facts)

    @property
    def num_operators(self) -> int:
        """Number of operators."""
        return int(self._core_task.num_operators)

    @property
    def goal(self) -> list[int]:
        """Goal fact ids."""
        return list(self._core_task.goal)

    @property
    def negative_goal(self) -> list[int]:
        """Fact ids that must be false in a goal state."""
        return list(self._core_task.negative_goal)

    @property
    def goal_names(self) -> list[str]:
        """Goal fact names."""
        return [self.fact_name(f) for f in self.goal]

    @property
    def init(self) -> list[int]:
        """Fact ids true in the initial state."""
        return list(self._core_task.init)

    @property
    def fact_names(self) -> list[str]:
        """All fact names, by id."""
        return list(self._core_task.fact_names)

    @property
    def operator_names(self) -> list[str]:
        """All operator names, by id."""
        return list(self._core_task.operator_names)

    @property
    def warnings(self) -> list[str]:
        """Input read but not used (e.g. action costs ignored)."""
        return list(self._core_task.warnings)

    def fact_name(self, fact: int) -> str:
        """Name of a fact id."""
        self._check(fact, self.num_facts, "fact")
        return str(self._core_task.fact_name(fact))

    def operator_name(self, op: int) -> str:
        """Name of an operator id."""
        self._check(op, self.num_operators, "operator")
        return str(self._core_task.operator_name(op))

    def fact_index(self, name: str) -> int:
        """Id of a fact by name (``(at r1 wp)`` or ``at r1 wp``); raises ValueError if unknown."""
        index = int(self._core_task.fact_index(name))
        if index < 0 and not name.startswith("("):
            index = int(self._core_task.fact_index(f"({name})"))
        if index < 0:
            raise InputError(f"unknown fact {name!r}")
        return index

    def operator(self, op: int) -> tuple[list[int], list[int], list[int]]:
        """(preconditions, add effects, delete effects) of an operator."""
        self._check(op, self.num_operators, "operator")
        t = self._core_task
        return list(t.preconditions(op)), list(t.add_effects(op)), list(t.delete_effects(op))

    @staticmethod
    def _check(i: int, n: int, what: str) -> None:
        if not 0 <= i < n:
            raise IndexError(f"{what} id {i} out of range [0, {n})")

    def __repr__(self) -> str:
        return f"Task(num_facts={self.num_facts}, num_operators={self.num_operators})"


def _ints(values: object) -> list[int]:
    if not isinstance(values, Iterable):
        raise InputError(f"expected a list of fact ids, got {values!r}")
    return [int(v) for v in values]


def _limits(
    time_limit: float | None, max_expansions: int | None, memory_limit_mb: int | None
) -> tuple[float, int, int]:
    for name, value in (
        ("time_limit", time_limit),
        ("max_expansions", max_expansions),
        ("memory_limit_mb", memory_limit_mb),
    ):
        if value is not None and value <= 0:
            raise InputError(f"{name} must be positive, got {value}")
    return float(time_limit or 0.0), int(max_expansions or 0), int(memory_limit_mb or 0)


def _result(task: Task, raw: _core.SearchResult) -> SearchResult:
    s = raw.stats
    stats = SearchStats(
        expansions=s.expansions,
        evaluations=s.evaluations,
        generated=s.generated,
        search_time=s.search_time,
        grounding_time=s.grounding_time,
        parse_time=s.parse_time,
        peak_memory_kb=s.peak_memory_kb,
        plan_length=s.plan_length,
        limit=s.limit,
        warnings=tuple(s.warnings),
    )
    names = task._core_task.operator_names
    plan = [Action.parse(names[op]) for op in raw.plan]
    return SearchResult(status=raw.status, plan=plan, stats=stats)


def solve(
    task: Task,
    *,
    time_limit: float | None = None,
    max_expansions: int | None = None,
    memory_limit_mb: int | None = None,
    preferred_operators: bool = True,
    landmarks: Literal["full", "goals", "none"] = "full",
) -> SearchResult:
    """Solves ``task`` (lazy GBFS, FF + landmark count, preferred operators, unit cost).

    Limits: wall seconds of search, expanded states, MiB of search data. ``landmarks``: the
    landmark-count heuristic's landmarks ("full": backchained fact and disjunctive landmarks,
    "goals": goal facts only, "none": FF alone). Returns a :class:`SearchResult` whose status
    is "solved", "unsolvable" or "limit_reached".
    """
    t, e, m = _limits(time_limit, max_expansions, memory_limit_mb)
    raw = _core.solve(task._core_task, t, e, m, preferred_operators, landmarks)
    return _result(task, raw)


def solve_many(
    tasks: Sequence[Task],
    *,
    time_limit: float | None = None,
    max_expansions: int | None = None,
    memory_limit_mb: int | None = None,
    preferred_operators: bool = True,
    landmarks: Literal["full", "goals", "none"] = "full",
) -> list[SearchResult]:
    """Solves every task in parallel native threads (limits apply to each); results in order."""
    t, e, m = _limits(time_limit, max_expansions, memory_limit_mb)
    tasks = list(tasks)
    raws = _core.solve_many(
        [task._core_task for task in tasks], t, e, m, preferred_operators, landmarks
    )
    return [_result(task, raw) for task, raw in zip(tasks, raws)]


def _fact_ids(task: Task, facts: Sequence[str] | None) -> list[int]:
    if facts is None:
        return task.goal
    return [task.fact_index(name) for name in facts]


def relaxed_plan_costs(task: Task, facts: Sequence[str] | None = None) -> npt.NDArray[np.int32]:
    """FF relaxed-plan length from the initial state to each single fact (-1: unreachable),
    aligned with ``facts`` (fact names; default: the task's goal facts)."""
    return np.asarray(_core.relaxed_plan_costs(task._core_task, _fact_ids(task, facts)))


def relaxed_costs(
    task: Task,
    kind: Literal["hadd", "hmax"] = "hadd",
    facts: Sequence[str] | None = None,
) -> npt.NDArray[np.int32]:
    """h_add or h_max cost of each fact from the initial state (-1: unreachable), aligned with
    ``facts`` (default: the goal facts), from one relaxed exploration."""
    return np.asarray(_core.relaxed_costs(task._core_task, kind, _fact_ids(task, facts)))
