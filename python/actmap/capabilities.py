"""Capabilities: what kind of work each robot does, and what each goal needs (issue 24).

Scenario keys (pinned): per robot ``capabilities: [mop, uv, ...]`` (default ``[any]``), per zone
``require: [mop, uv]`` (``actmap.zones``) and at the top ``default_require`` (default
``[any]``) for the goals outside every zone that has a ``require``. Names follow the project's
name rule (``actmap.names``) and, like PDDL names, are case-insensitive: they are kept in
lower case. ``any`` is the capability every robot has: a required ``any`` is one robot of any
kind, the paper's model.

**What a goal needs.** A goal waypoint needs the union of the ``require`` lists of the zones
holding it (its centre pixel, as for the zones themselves), or ``default_require`` when no zone
holding it has a ``require``. It is achieved only when, for every capability c it needs, some
robot having c has actuated it *for c*.

**The unit of work** is a (goal, capability) pair, a *unit*: the assignment strategies hand out
units, and a goal needing two capabilities goes to two robots, or to one robot having both,
which then serves both units (two actuations at one stop: a mop pass and a UV pass take their
own time each). A unit is feasible for robot r iff the goal is feasible for r (its reach, the
paper's EC >= 0) and r has the capability; a unit no robot can serve is unfeasible, reported
with the capability that is missing. For the native stages that take reach pairs (the
min-makespan routing, the lower bounds) unit u is the virtual goal cell ``num_cells + u``: r
reaches it from every stand it reaches the goal from, if r has the capability; no edge leads
there, so it is only ever a goal, never a stand.

**When a scenario uses capabilities**: when some goal needs a capability other than ``any``.
Otherwise (the robots may still list capabilities) the run is the paper's, byte for byte: the
paper's domain, one goal per waypoint.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._errors import ScenarioError
from .names import name_problem, pddl_name
from .names import short_repr as _short

__all__ = [
    "ANY",
    "CAPABILITY_PREFIX",
    "Units",
    "capability_list",
    "capability_object",
    "goal_needs",
    "goal_units",
    "uses_capabilities",
]

#: The capability every robot has.
ANY = "any"
#: PDDL objects of capabilities are ``cap-<name>``: robots, waypoints and capabilities share
#: one problem's object names.
CAPABILITY_PREFIX = "cap-"


def capability_list(value: Any, who: str, key: str, error: type[ScenarioError]) -> tuple[str, ...]:
    """A checked, non-empty list of capability names (lower case, file order, no repeats);
    ``error`` (a ScenarioError class) naming ``who`` and ``key`` otherwise."""
    if isinstance(value, str) or not isinstance(value, list) or not value:
        raise error(
            f"{who}: key '{key}' must be a non-empty list of capability names, got "
            f"{_short(value, 60)}"
        )
    out: list[str] = []
    for item in value:
        if not isinstance(item, str) or name_problem(item) is not None:
            raise error(
                f"{who}: key '{key}' holds {_short(item, 40)}, not a capability name (a letter, "
                "then letters, digits, '_' or '-')"
            )
        if len(item) > 64:
            raise error(f"{who}: key '{key}': capability {_short(item, 40)} is too long (> 64)")
        name = pddl_name(item)
        if name in out:
            raise error(f"{who}: key '{key}': capability '{name}' is listed twice")
        out.append(name)
    return tuple(out)


def capability_object(name: str) -> str:
    """The PDDL object of capability ``name``."""
    return CAPABILITY_PREFIX + name


@dataclass(frozen=True)
class Units:
    """The (goal, capability) units of a grid (goal order, then capability order of the goal's
    needs: sorted), and who can serve them.

    ``goal[u]``: unit u's goal index (grid goal order); ``capability[u]``: its capability;
    ``needs[g]``: the capabilities goal g needs; ``robot_capabilities[r]``: robot r's (``any``
    included); ``feasible[r, u]``: r can serve u; ``reach[r]``: r's (stand cell, virtual goal
    ``num_cells + u``) pairs; ``capabilities``: every capability named (sorted, ``any``
    included), the PDDL capability objects."""

    num_cells: int
    goal: np.ndarray
    capability: tuple[str, ...]
    needs: tuple[tuple[str, ...], ...]
    robot_capabilities: tuple[frozenset[str], ...]
    feasible: np.ndarray
    reach: tuple[np.ndarray, ...]
    capabilities: tuple[str, ...]

    def __len__(self) -> int:
        return len(self.capability)

    @property
    def unfeasible(self) -> np.ndarray:
        """Per unit: no robot can serve it."""
        return np.asarray(~self.feasible.any(axis=0), dtype=bool)

    @property
    def virtual(self) -> np.ndarray:
        """Each unit's virtual goal cell id (int32)."""
        return (self.num_cells + np.arange(len(self))).astype(np.int32)

    def missing(self, u: int) -> str:
        """Why unit u is unfeasible: the capability nobody has, or nobody having it reaches."""
        c = self.capability[u]
        if c == ANY:
            return "no robot reaches it"
        if not any(c in caps for caps in self.robot_capabilities):
            return f"no robot has capability '{c}'"
        return f"no robot with capability '{c}' reaches it"

    def served(self, robot: int, units: Sequence[int]) -> dict[int, list[int]]:
        """Goal index -> the units of ``units`` (robot ``robot``'s) on it, ascending."""
        out: dict[int, list[int]] = {}
        for u in sorted(int(v) for v in units):
            out.setdefault(int(self.goal[u]), []).append(u)
        return out


def goal_units(
    grid: Any,
    needs: Sequence[tuple[str, ...]],
    robot_capabilities: Sequence[Sequence[str]],
) -> Units:
    """The units of ``grid`` (a WaypointGrid) whose goal g needs ``needs[g]`` (sorted names),
    with the robots' capabilities in grid order."""
    goals = np.asarray(grid.goals, dtype=np.int64)
    if len(needs) != len(goals):
        raise ValueError(f"goal_units: {len(needs)} needs for {len(goals)} goals")
    caps = tuple(frozenset(c) | {ANY} for c in robot_capabilities)
    unit_goal = np.asarray([g for g, need in enumerate(needs) for _ in need], dtype=np.int64)
    unit_cap = tuple(c for need in needs for c in need)
    n = int(grid.cell_rows) * int(grid.cell_cols)
    goal_of_cell = np.full(n, -1, dtype=np.int64)
    goal_of_cell[goals] = np.arange(len(goals))
    # Units of each goal, as a CSR table: goal g's units are first[g]:first[g + 1].
    counts = np.asarray([len(need) for need in needs], dtype=np.int64)
    first = np.concatenate([[0], np.cumsum(counts)])
    feasible = np.zeros((len(caps), len(unit_cap)), dtype=bool)
    reaches = []
    for r, robot in enumerate(grid.robots):
        has = np.fromiter((c in caps[r] for c in unit_cap), dtype=bool, count=len(unit_cap))
        goal_ok = np.asarray(robot.feasible, dtype=bool)
        if len(unit_cap):
            feasible[r] = goal_ok[unit_goal] & has
        pairs = np.asarray(robot.reach, dtype=np.int64).reshape(-1, 2)
        g = goal_of_cell[pairs[:, 1]]
        pairs, g = pairs[g >= 0], g[g >= 0]
        # Every pair (stand, goal g) becomes one pair per unit of g that r has the capability of.
        reps = counts[g]
        stand = np.repeat(pairs[:, 0], reps)
        unit = np.repeat(first[g], reps) + (
            np.arange(int(reps.sum())) - np.repeat(np.cumsum(reps) - reps, reps)
        )
        keep = has[unit] if len(unit) else np.zeros(0, dtype=bool)
        out = np.stack([stand[keep], n + unit[keep]], axis=1).astype(np.int32)
        reaches.append(out[np.lexsort((out[:, 1], out[:, 0]))] if len(out) else out.reshape(0, 2))
    names = sorted({ANY} | set(unit_cap) | {c for cs in caps for c in cs})
    return Units(n, unit_goal, unit_cap, tuple(needs), caps, feasible, tuple(reaches), tuple(names))


def goal_needs(
    zones: Sequence[Any],
    zone_masks: Sequence[np.ndarray],
    goal_pixels: np.ndarray,
    default: tuple[str, ...],
) -> tuple[tuple[str, ...], ...]:
    """Per goal (its centre pixel, row and column in ``goal_pixels``) the capabilities it
    needs, sorted: the union of the ``require`` of the zones (``actmap.zones.Zone``, with their
    pixel masks) holding it, else ``default``."""
    pixels = np.asarray(goal_pixels, dtype=np.int64).reshape(-1, 2)
    given: list[set[str]] = [set() for _ in range(len(pixels))]
    for zone, mask in zip(zones, zone_masks):
        if not zone.require:
            continue
        for g in np.flatnonzero(mask[pixels[:, 0], pixels[:, 1]]).tolist():
            given[g].update(zone.require)
    fallback = tuple(sorted(set(default)))
    return tuple(tuple(sorted(s)) if s else fallback for s in given)


def uses_capabilities(needs: Sequence[tuple[str, ...]]) -> bool:
    """Whether some goal needs a capability other than ``any`` (module docstring)."""
    return any(need != (ANY,) for need in needs)
