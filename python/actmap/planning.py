"""The native domain-independent planner (lama-first, unit cost) behind a typed Python API.

``Task.from_pddl(domain, problem)`` parses and grounds PDDL (paths or text);
``Task.from_strips(...)`` builds a grounded task directly (e.g. a coverage task from a grid).
``solve`` runs lazy greedy best-first search with FF and landmark count under limits and
returns a :class:`SearchResult`; ``solve_many`` solves several tasks in parallel threads.
``relaxed_plan_costs`` and ``relaxed_costs`` give per-fact relaxed costs from the initial state.

All long calls release the GIL. Grounding and search stop on their limits, on Ctrl-C (within
about 50 ms in the main thread: ``KeyboardInterrupt`` is raised) and on a :class:`StopToken`
flipped from any thread (a search then ends with status "limit_reached", limit "stopped";
grounding raises :class:`actmap.PlanningError`).

Arguments are checked before any native call: a wrong type or an out-of-range value raises
:class:`actmap.InputError` (a ValueError) naming the argument; a fact or operator id outside
the task raises ``IndexError``. Bad PDDL raises :class:`actmap.PddlError` with
``file:line:col``.
"""

from __future__ import annotations

import math
import numbers
import operator
import os
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal, Union

import numpy as np
import numpy.typing as npt

from . import _core
from ._errors import InputError, PddlError, PlanningError
from .validation.source import check_regular_file, is_inline_text

__all__ = [
    "Action",
    "NO_LIMIT_PAST",
    "SearchResult",
    "SearchStats",
    "StopToken",
    "Task",
    "relaxed_costs",
    "relaxed_plan_costs",
    "solve",
    "solve_many",
]

PddlInput = Union[str, "os.PathLike[str]"]
Status = Literal["solved", "unsolvable", "limit_reached"]

#: A stop switch for native calls: ``token.stop()`` from any thread ends every grounding
#: (``Task.from_pddl``) and search (``solve``, ``solve_many``) given ``stop=token``.
StopToken = _core.StopToken

_MAX_COUNT = 2**63 - 1  # max_expansions is a C++ long long
_MAX_MEMORY_MB = 2**40  # the C++ limit (its byte count must fit in 64 bits)
_LANDMARKS = ("full", "goals", "none")


def _type_name(value: object) -> str:
    return type(value).__name__


#: Seconds from which a time limit is taken as none (~31 years): 1e308 s overflowed the native
#: deadline, and every search "reached" it at once.
NO_LIMIT_PAST = 1e9


def _seconds(name: str, value: object) -> float:
    """A time limit: a finite real number > 0 (NaN would silently mean "no limit"); 0.0 (no
    limit) from ``NO_LIMIT_PAST`` seconds on."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputError(
            f"{name} must be a number of seconds, got {_type_name(value)} {value!r:.60}"
        )
    seconds = float(value)
    if not math.isfinite(seconds) or seconds <= 0:
        raise InputError(f"{name} must be a finite number of seconds > 0, got {value!r}")
    return 0.0 if seconds >= NO_LIMIT_PAST else seconds


def _count(name: str, value: object, maximum: int) -> int:
    """A positive integer count (2.7 is not silently 2; 2**70 does not wrap)."""
    if isinstance(value, bool) or isinstance(value, float):
        raise InputError(f"{name} must be an integer, got {_type_name(value)} {value!r}")
    try:
        count = operator.index(value)  # type: ignore[arg-type]
    except TypeError:
        raise InputError(
            f"{name} must be an integer, got {_type_name(value)} {value!r:.60}"
        ) from None
    if not 1 <= count <= maximum:
        raise InputError(f"{name} must be from 1 to {maximum}, got {count}")
    return count


def checked_stop(value: object) -> _core.StopToken | None:
    """``value`` if it is a StopToken or None; raises InputError otherwise."""
    if value is not None and not isinstance(value, _core.StopToken):
        raise InputError(
            f"stop must be an actmap.planning.StopToken or None, got {_type_name(value)}"
        )
    return value


def _task(name: str, value: object) -> Task:
    if not isinstance(value, Task):
        raise InputError(
            f"{name} must be an actmap.planning.Task (Task.from_pddl or "
            f"Task.from_strips), got {_type_name(value)}"
        )
    return value


def _read_pddl(value: PddlInput, what: str) -> tuple[str, str]:
    """Returns (text, name for messages): a path of an existing file is read, text kept. Path
    or text is told by the validator's rule (``validation.source.is_inline_text``), so that both
    readers take the same argument the same way."""
    if isinstance(value, bytes) or not isinstance(value, (str, os.PathLike)):
        raise InputError(f"{what}: expected a path or PDDL text, got {_type_name(value)}")
    if is_inline_text(value):
        return str(value), f"<{what}>"
    path = Path(value)
    check_regular_file(path, PddlError)
    if not _is_file(os.fspath(path)):
        shown = repr(str(value)[:200])
        raise PddlError(
            f"{shown}: no such PDDL file"
            + (" (and not PDDL text: it does not start with '(')" if isinstance(value, str) else "")
        )
    return _read_file(path, what), str(path)


def _read_file(path: Path, what: str) -> str:
    try:
        return path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise PddlError(f"{path}: cannot read the {what} file: {exc.strerror or exc}") from exc


def _is_file(value: str) -> bool:
    try:
        return len(value) < 4096 and Path(value).is_file()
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
    """Outcome of a search: status, plan (ground actions) and statistics; ``operators`` is the
    same plan as the task's operator ids (what a coverage task reads its plan from, see
    ``actmap.coverage.CoverageTask.plan_of``)."""

    status: Status
    plan: list[Action]
    stats: SearchStats
    operators: tuple[int, ...] = ()


class Task:
    """A grounded planning task (immutable): integer facts and unit-cost operators."""

    __slots__ = ("_core_task",)

    def __init__(self, core_task: _core.StripsTask) -> None:
        self._core_task = core_task

    @classmethod
    def from_pddl(
        cls,
        domain: PddlInput,
        problem: PddlInput,
        *,
        time_limit: float | None = None,
        stop: StopToken | None = None,
    ) -> Task:
        """Parses and grounds a domain and a problem, each a file path or PDDL text.

        ``time_limit`` (seconds, parsing included; default none) bounds grounding, which can
        blow up; ``stop`` ends it from another thread; Ctrl-C ends it too.

        Raises:
            PddlError: ``file:line:col: message`` (a ValueError) for bad PDDL.
            InputError: a wrong argument type or limit, naming the argument.
            PlanningError: the time limit or ``stop`` ended grounding (no task is built).
        """
        t = 0.0 if time_limit is None else _seconds("time_limit", time_limit)
        token = checked_stop(stop)
        # The limit counts from this call: reading the files is inside it, as is parsing.
        deadline = time.monotonic() + t if t > 0 else None
        dtext, dname = _read_pddl(domain, "domain")
        ptext, pname = _read_pddl(problem, "problem")
        if deadline is not None:
            t = deadline - time.monotonic()
            if t <= 0:
                raise PlanningError(
                    f"parsing stopped: time limit of {time_limit:g} s reached while reading "
                    "the files"
                )
        return cls(_core.read_task(dtext, dname, ptext, pname, t, token))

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
        if isinstance(facts, str) or not isinstance(facts, Iterable):
            raise InputError(f"facts must be a sequence of fact names, got {_type_name(facts)}")
        facts = list(facts)
        for f in facts:
            if not isinstance(f, str):
                raise InputError(f"facts: every fact name must be a str, got {_type_name(f)}")
        if not isinstance(operators, Iterable):
            raise InputError(f"operators must be a sequence, got {_type_name(operators)}")
        for spec in operators:
            if isinstance(spec, str) or not isinstance(spec, Sequence) or len(spec) not in (4, 5):
                raise InputError(f"operator {spec!r:.80}: expected (name, pre, add, del[, neg])")
            name, pre, add, dele = spec[0], spec[1], spec[2], spec[3]
            ops.append((str(name), _ints(pre), _ints(add), _ints(dele)))
            negative.append(_ints(spec[4]) if len(spec) == 5 else [])
        return cls(
            _core.build_task(facts, _ints(init), _ints(goal), ops, negative, _ints(negative_goal))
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
        if not isinstance(name, str):
            raise InputError(f"fact_index: name must be a str, got {_type_name(name)}")
        index = int(self._core_task.fact_index(name))
        if index < 0 and not name.startswith("("):
            index = int(self._core_task.fact_index(f"({name})"))
        if index < 0:
            raise InputError(f"unknown fact {name!r:.80}")
        return index

    def operator(self, op: int) -> tuple[list[int], list[int], list[int]]:
        """(preconditions, add effects, delete effects) of an operator."""
        self._check(op, self.num_operators, "operator")
        t = self._core_task
        return list(t.preconditions(op)), list(t.add_effects(op)), list(t.delete_effects(op))

    @staticmethod
    def _check(i: int, n: int, what: str) -> None:
        """Index arguments: an integer (not a bool or float) in [0, n), else IndexError
        (range) or InputError (type). Negative ids are not counted from the end."""
        if isinstance(i, (bool, float)):
            raise InputError(f"{what} id must be an integer, got {_type_name(i)} {i!r}")
        try:
            index = operator.index(i)
        except TypeError:
            raise InputError(f"{what} id must be an integer, got {_type_name(i)}") from None
        if not 0 <= index < n:
            raise IndexError(f"{what} id {index} out of range [0, {n})")

    def __repr__(self) -> str:
        return f"Task(num_facts={self.num_facts}, num_operators={self.num_operators})"


def _ints(values: object) -> list[int]:
    """Fact ids: integers (1.5 is not silently 1) that fit the native int."""
    if isinstance(values, str) or not isinstance(values, Iterable):
        raise InputError(f"expected a list of fact ids, got {values!r:.80}")
    out = []
    for v in values:
        if isinstance(v, (bool, float)):
            raise InputError(f"fact id must be an integer, got {_type_name(v)} {v!r}")
        try:
            i = operator.index(v)
        except TypeError:
            raise InputError(f"fact id must be an integer, got {_type_name(v)}") from None
        if not -(2**31) <= i < 2**31:
            raise InputError(f"fact id {i} out of range")
        out.append(i)
    return out


def checked_limits(
    time_limit: float | None, max_expansions: int | None, memory_limit_mb: int | None
) -> tuple[float, int, int]:
    """The limits as the native calls take them (0: no limit); raises InputError naming a
    wrong one."""
    return (
        0.0 if time_limit is None else _seconds("time_limit", time_limit),
        0 if max_expansions is None else _count("max_expansions", max_expansions, _MAX_COUNT),
        0
        if memory_limit_mb is None
        else _count("memory_limit_mb", memory_limit_mb, _MAX_MEMORY_MB),
    )


def _search_options(preferred_operators: object, landmarks: object) -> tuple[bool, str]:
    if not isinstance(preferred_operators, bool):
        raise InputError(
            f"preferred_operators must be True or False, got {_type_name(preferred_operators)}"
        )
    if not isinstance(landmarks, str) or landmarks not in _LANDMARKS:
        raise InputError(f"landmarks must be one of {', '.join(_LANDMARKS)}, got {landmarks!r:.60}")
    return preferred_operators, landmarks


def search_stats(raw: _core.SearchResult) -> SearchStats:
    """The counters of a native search result (also of a goal agenda's, see
    :mod:`actmap.goal_agenda`)."""
    s = raw.stats
    return SearchStats(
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


def _result(task: Task, raw: _core.SearchResult) -> SearchResult:
    stats = search_stats(raw)
    ops = tuple(raw.plan)
    name = task._core_task.operator_name  # the plan's names only, not the whole task's
    plan = [Action.parse(name(op)) for op in ops]
    return SearchResult(status=raw.status, plan=plan, stats=stats, operators=ops)


def solve(
    task: Task,
    *,
    time_limit: float | None = None,
    max_expansions: int | None = None,
    memory_limit_mb: int | None = None,
    preferred_operators: bool = True,
    landmarks: Literal["full", "goals", "none"] = "full",
    stop: StopToken | None = None,
) -> SearchResult:
    """Solves ``task`` (lazy GBFS, FF + landmark count, preferred operators, unit cost).

    Limits: wall seconds of search (a finite number > 0), expanded states and MiB of search
    data (integers >= 1); None = no limit. ``landmarks``: the landmark-count heuristic's
    landmarks ("full": backchained fact and disjunctive landmarks, "goals": goal facts only,
    "none": FF alone). ``stop``: a :class:`StopToken` that ends the search from another thread.
    Ctrl-C raises KeyboardInterrupt within about 50 ms. Returns a :class:`SearchResult` whose
    status is "solved", "unsolvable" or "limit_reached".

    Raises:
        InputError: a wrong argument type or out-of-range limit, naming the argument.
    """
    _task("task", task)
    t, e, m = checked_limits(time_limit, max_expansions, memory_limit_mb)
    pref, lm = _search_options(preferred_operators, landmarks)
    raw = _core.solve(task._core_task, t, e, m, pref, lm, checked_stop(stop))
    return _result(task, raw)


def solve_many(
    tasks: Sequence[Task],
    *,
    time_limit: float | None = None,
    max_expansions: int | None = None,
    memory_limit_mb: int | None = None,
    preferred_operators: bool = True,
    landmarks: Literal["full", "goals", "none"] = "full",
    stop: StopToken | None = None,
) -> list[SearchResult]:
    """Solves every task in parallel native threads; results in order.

    ``time_limit`` bounds the whole call (one deadline for all tasks, also those waiting for a
    free thread); the expansion and memory limits apply to each search. Other arguments as in
    :func:`solve`.
    """
    if isinstance(tasks, (str, bytes)) or not isinstance(tasks, Iterable):
        raise InputError(
            f"tasks must be a sequence of actmap.planning.Task, got {_type_name(tasks)}"
        )
    tasks = [_task(f"tasks[{i}]", task) for i, task in enumerate(tasks)]
    t, e, m = checked_limits(time_limit, max_expansions, memory_limit_mb)
    pref, lm = _search_options(preferred_operators, landmarks)
    raws = _core.solve_many(
        [task._core_task for task in tasks], t, e, m, pref, lm, checked_stop(stop)
    )
    return [_result(task, raw) for task, raw in zip(tasks, raws)]


def _fact_ids(task: Task, facts: Sequence[str] | None) -> list[int]:
    _task("task", task)
    if facts is None:
        return task.goal
    if isinstance(facts, str) or not isinstance(facts, Iterable):
        raise InputError(f"facts must be a sequence of fact names, got {_type_name(facts)}")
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
    ids = _fact_ids(task, facts)
    if kind not in ("hadd", "hmax"):
        raise InputError(f"kind must be 'hadd' or 'hmax', got {kind!r:.60}")
    return np.asarray(_core.relaxed_costs(task._core_task, kind, ids))
