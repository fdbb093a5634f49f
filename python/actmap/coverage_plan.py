"""A plan of the coverage domain on a waypoint grid, kept as integers from the search to the files.

The per-robot search returns operator ids; a coverage task (``actmap.coverage.robot_task``)
knows what each of its operators does on the grid (native: ``build_coverage_task``), so the
search's plan becomes a :class:`CoveragePlan` of cell ids without any text. The stop
re-ordering (``actmap.tour``), the merge, the validator's input, the routes and the map's paths
all read those integers. Text is made only where it is written: ``lines()`` gives the IPC
actions for plan.txt, parallel_plan.txt and the public accessors of a run
(``MapmResult.plan``, ``agent_plans``), with the names of ``actmap.waypoints.waypoint_names``.

A plan that comes as text (a centralized search over a task read from PDDL, a user's plan) is
read once, at that boundary, by :meth:`CoveragePlan.from_actions`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._errors import InputError
from .capabilities import CAPABILITY_PREFIX
from .validation.plan import PlanStep, as_plan_steps
from .waypoints import WaypointGrid, cell_ids, waypoint_names

__all__ = ["ACTIONS", "ACTUATE", "NAVIGATE", "CoveragePlan"]

NAVIGATE, ACTUATE = 0, 1
#: The coverage domain's action names by kind: ``(navigate r from to)``, ``(actuate r at goal)``.
ACTIONS = ("navigate", "actuate")


def _ids(values: Any, what: str) -> np.ndarray:
    """An int32 copy (the plan's own, frozen below: a caller's array is never frozen)."""
    if isinstance(values, (str, bytes)):
        raise InputError(f"CoveragePlan: {what} must be integer ids, got {values!r:.60}")
    try:
        array = np.asarray(values)
        if array.size and array.dtype.kind not in "iu":
            raise TypeError(array.dtype)
        if array.size and (array.min() < -(2**31) or array.max() >= 2**31):
            raise OverflowError  # casting would wrap it silently
        return np.array(array, dtype=np.int32).reshape(-1)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"CoveragePlan: {what} must be integer ids, got {values!r:.60}") from None


@dataclass(frozen=True, eq=False)
class CoveragePlan:
    """Ground actions of the coverage domain on ``grid``, in plan order: action ``i`` is
    ``ACTIONS[kinds[i]]`` of robot ``robots[i]`` (its index in ``grid.robots``) from cell
    ``a[i]`` to cell ``b[i]`` (navigate), or standing on ``a[i]`` actuating goal ``b[i]``
    (actuate). The arrays are int32, of equal length, and not to be written to.

    With capabilities (``actmap.capabilities``; ``capabilities``: the capability names, in the
    order ``caps`` indexes them) the plan is one of the typed domain: actuation ``i`` is
    ``(actuate r at goal cap-<capabilities[caps[i]]>)`` (``caps`` is -1 on navigations).
    Without (the default: empty names, ``caps`` None) it is the paper's domain."""

    grid: WaypointGrid
    robots: np.ndarray
    kinds: np.ndarray
    a: np.ndarray
    b: np.ndarray
    caps: Any = None
    capabilities: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not isinstance(self.grid, WaypointGrid):
            raise InputError(
                f"CoveragePlan: grid must be a WaypointGrid, got {type(self.grid).__name__}"
            )
        names = ("robots", "kinds", "a", "b")
        arrays = [_ids(getattr(self, k), k) for k in names]
        if len({len(v) for v in arrays}) != 1:
            raise InputError("CoveragePlan: robots, kinds, a and b must have equal lengths")
        # Every id is one of the grid's (so that naming a plan never fails half-way).
        cells = self.grid.cell_rows * self.grid.cell_cols
        for k, values, limit in zip(
            names, arrays, (len(self.grid.robots), len(ACTIONS), cells, cells)
        ):
            if values.size and (values.min() < 0 or values.max() >= limit):
                bad = int(values[(values < 0) | (values >= limit)][0])
                raise InputError(f"CoveragePlan: {k} holds {bad}, outside 0..{limit - 1}")
        for name, values in zip(names, arrays):
            values.flags.writeable = False
            object.__setattr__(self, name, values)
        object.__setattr__(self, "capabilities", tuple(self.capabilities))
        if not self.capabilities:
            if self.caps is not None:
                raise InputError("CoveragePlan: caps given without capability names")
            return
        caps = _ids(np.zeros(0) if self.caps is None else self.caps, "caps")
        if len(caps) != len(arrays[0]):
            raise InputError("CoveragePlan: caps must have one entry per action")
        acts = arrays[1] == ACTUATE
        if np.any(caps[~acts] != -1) or (
            acts.any() and (caps[acts].min() < 0 or caps[acts].max() >= len(self.capabilities))
        ):
            raise InputError(
                "CoveragePlan: caps must be -1 on navigations and a capability index on actuations"
            )
        caps.flags.writeable = False
        object.__setattr__(self, "caps", caps)

    @classmethod
    def of_robot(cls, grid: WaypointGrid, robot: int, kinds: Any, a: Any, b: Any) -> CoveragePlan:
        """One robot's plan from its step arrays (as ``improve_coverage_plan`` gives them)."""
        kinds = _ids(kinds, "kinds")
        return cls(grid, np.full(len(kinds), robot, dtype=np.int32), kinds, a, b)

    @classmethod
    def empty(cls, grid: WaypointGrid, capabilities: tuple[str, ...] = ()) -> CoveragePlan:
        return cls(grid, (), (), (), (), () if capabilities else None, capabilities)

    @classmethod
    def concat(cls, grid: WaypointGrid, plans: Iterable[CoveragePlan]) -> CoveragePlan:
        """The plans one after the other (the merge, MAPM line 3); all of one domain (the
        same capability names)."""
        parts = list(plans)
        if not parts:
            return cls.empty(grid)
        names = parts[0].capabilities
        if any(p.capabilities != names for p in parts):
            raise InputError("CoveragePlan.concat: plans of different capability names")
        return cls(
            grid,
            *(
                np.concatenate([getattr(p, k) for p in parts])
                for k in ("robots", "kinds", "a", "b")
            ),
            np.concatenate([p.caps for p in parts]) if names else None,
            names,
        )

    @classmethod
    def from_actions(
        cls, grid: WaypointGrid, actions: Iterable[object], capabilities: tuple[str, ...] = ()
    ) -> CoveragePlan:
        """Reads a plan given as ground actions (IPC strings, ``(name, args)`` pairs, the
        planner's ``Action`` objects): robot names as in ``grid.robots`` (any case), waypoint
        names through ``grid.cell_of_name``; with ``capabilities``, actuations of the typed
        domain (a fourth argument ``cap-<name>``, one of them).

        Raises:
            InputError: an action that is not a coverage action of a robot of the grid, or a
                waypoint name that is not a cell of it (naming the action).
        """
        robot_of = {r.pddl_name: k for k, r in enumerate(grid.robots)}
        kind_of = {name: k for k, name in enumerate(ACTIONS)}
        cap_of = {CAPABILITY_PREFIX + c: k for k, c in enumerate(capabilities)}
        robots, kinds, cells, caps = [], [], [], []
        for step in as_plan_steps(list(actions)):
            kind = kind_of.get(step.name, -1)
            arity = 4 if capabilities and kind == ACTUATE else 3
            if kind < 0 or len(step.args) != arity or step.args[0] not in robot_of:
                raise InputError(f"{step} is not a coverage action of a robot of the grid")
            if arity == 4 and step.args[3] not in cap_of:
                raise InputError(f"{step}: '{step.args[3]}' is not a capability of the task")
            robots.append(robot_of[step.args[0]])
            kinds.append(kind)
            cells.extend(step.args[1:3])
            caps.append(cap_of[step.args[3]] if arity == 4 else -1)
        try:
            ab = cell_ids(grid, cells).reshape(-1, 2)
        except ValueError as err:
            raise InputError(f"coverage plan: {err}") from None
        return cls(
            grid, robots, kinds, ab[:, 0], ab[:, 1], caps if capabilities else None, capabilities
        )

    def __len__(self) -> int:
        return len(self.kinds)

    def of(self, robot: int) -> CoveragePlan:
        """The actions of robot ``robot`` (its index in the grid), in order."""
        keep = self.robots == robot
        return CoveragePlan(
            self.grid,
            self.robots[keep],
            self.kinds[keep],
            self.a[keep],
            self.b[keep],
            None if self.caps is None else self.caps[keep],
            self.capabilities,
        )

    def _capability_args(self) -> list[tuple[str, ...]]:
        """Per action the arguments after the three of the paper's domain: none there, the
        capability object of an actuation in the typed domain."""
        if not self.capabilities:
            return [()] * len(self)
        names = [CAPABILITY_PREFIX + c for c in self.capabilities]
        return [(names[c],) if c >= 0 else () for c in self.caps.tolist()]

    def _names(self) -> tuple[list[str], list[str], list[str]]:
        robots = [r.pddl_name for r in self.grid.robots]  # PDDL names are lower-cased
        n = len(self)
        cells = waypoint_names(self.grid, np.concatenate([self.a, self.b]))
        return [robots[r] for r in self.robots.tolist()], cells[:n], cells[n:]

    def lines(self) -> list[str]:
        """The IPC text of each action, ``(navigate r1 wp_0_0 wp_0_1)`` (for the files)."""
        robots, a, b = self._names()
        extra = self._capability_args()
        return [
            f"({' '.join((ACTIONS[k], r, x, y, *e))})"
            for k, r, x, y, e in zip(self.kinds.tolist(), robots, a, b, extra)
        ]

    def steps(self) -> list[PlanStep]:
        """The actions as the independent validator's ground steps (name, argument names)."""
        robots, a, b = self._names()
        extra = self._capability_args()
        return [
            PlanStep(ACTIONS[k], (r, x, y, *e))
            for k, r, x, y, e in zip(self.kinds.tolist(), robots, a, b, extra)
        ]

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, CoveragePlan):
            return NotImplemented
        return (
            self.grid is other.grid
            and self.capabilities == other.capabilities
            and all(
                np.array_equal(getattr(self, k), getattr(other, k))
                for k in ("robots", "kinds", "a", "b")
            )
            and (not self.capabilities or np.array_equal(self.caps, other.caps))
        )

    __hash__ = None  # type: ignore[assignment]  # equal plans may be different objects

    def __repr__(self) -> str:
        return f"CoveragePlan({len(self)} actions)"
