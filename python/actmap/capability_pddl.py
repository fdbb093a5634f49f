"""The PDDL task of a scenario with capabilities: ``data/domains/coverage-capabilities.pddl``.

Used only when some goal needs a capability other than ``any`` (``actmap.capabilities``);
otherwise the run's PDDL is the paper's, byte for byte (``actmap.coverage``). The problem holds
what the paper's holds (each robot's cell graph, reach pairs and start: the same facts, from the
same native writer) and, besides:

- the objects ``cap-<name> - capability`` of every capability named (sorted; ``cap-any``
  always);
- ``(capable r cap-c)`` for every capability c of robot r, and ``(capable r cap-any)``;
- the goal ``(actuated wp cap-c)`` for every feasible (goal, capability) unit, in unit order
  (goal order, then capability); a robot's agents/<robot>.pddl holds that robot's units.

So a unit's goal is reachable in these facts iff some robot having its capability reaches its
waypoint, iff the unit is feasible by the grid and the capabilities (EC >= 0 for a robot
having the capability): the EC <=> task feasibility of the paper's task, per unit. The
validator's model of the full problem (:func:`capability_model`) answers the same atoms from
the grid's arrays, without text.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ._errors import GridError
from .capabilities import Units, capability_object
from .coverage import CoverageInit, coverage_model, problem_text, robot_facts
from .names import pddl_name
from .validation.model import Atom, Literal, Problem
from .waypoints import WaypointGrid

__all__ = [
    "CAPABILITY_DOMAIN",
    "CapableInit",
    "capability_model",
    "capability_problem_text",
    "write_capability_problem",
]

#: The typed domain's name.
CAPABILITY_DOMAIN = "coverage-capabilities"
_OBJECTS_END = "    - waypoint)\n  (:init\n"
_GOAL = "  (:goal (and\n"


def capability_problem_text(
    grid: WaypointGrid, name: str, units: Units, robots: Sequence[int], unit_ids: Any
) -> str:
    """The typed problem ``name`` with the facts of ``robots`` (grid indices) and the goal of
    units ``unit_ids`` (module docstring)."""
    return "".join(_parts(grid, name, units, robots, unit_ids))


def write_capability_problem(
    path: Path, grid: WaypointGrid, name: str, units: Units, robots: Sequence[int], unit_ids: Any
) -> None:
    """Writes :func:`capability_problem_text` to ``path`` part by part (never joined)."""
    with open(path, "w", encoding="utf-8") as out:
        out.writelines(_parts(grid, name, units, robots, unit_ids))


def _parts(
    grid: WaypointGrid, name: str, units: Units, robots: Sequence[int], unit_ids: Any
) -> list[str]:
    """The typed problem as pieces: the paper's problem text of the same facts (native), cut
    where the capability objects, the ``capable`` facts and the goal go."""
    unit_ids = np.asarray(unit_ids, dtype=np.int64).reshape(-1)
    goal_cells = np.asarray(grid.goals, dtype=np.int64)
    cells = np.unique(goal_cells[units.goal[unit_ids]]).astype(np.int32)
    facts = [robot_facts(grid, r) for r in robots]
    text = problem_text(grid, name, facts, cells)
    domain = text.find("(:domain coverage)\n")
    objects = text.find(_OBJECTS_END)
    goal = text.rfind(_GOAL)
    if not 0 <= domain < objects < goal or not text.endswith("  ))\n)\n"):
        raise GridError("capability_problem_text: the native problem text has another layout")
    caps = " ".join(capability_object(c) for c in units.capabilities)
    capable = "".join(
        f"    (capable {grid.robots[r].pddl_name} {capability_object(c)})\n"
        for r in robots
        for c in sorted(units.robot_capabilities[r])
    )
    goals = "".join(
        f"    (actuated {grid.waypoint_name(int(goal_cells[units.goal[u]]))} "
        f"{capability_object(units.capability[u])})\n"
        for u in unit_ids.tolist()
    )
    after_domain = domain + len("(:domain coverage)\n")
    return [
        text[:domain],
        f"(:domain {CAPABILITY_DOMAIN})\n",
        text[after_domain:objects],
        f"    - waypoint\n    {caps} - capability)\n  (:init\n{capable}",
        text[objects + len(_OBJECTS_END) : goal],
        _GOAL,
        goals,
        "  ))\n)\n",
    ]


class CapableInit(CoverageInit):
    """:class:`~actmap.coverage.CoverageInit` and the ``(capable r cap-c)`` atoms."""

    def __init__(self, grid: WaypointGrid, robots: Sequence[Any], units: Units) -> None:
        super().__init__(grid, robots)
        index = {r.name: k for k, r in enumerate(grid.robots)}
        self._capable = [
            (r.pddl_name, capability_object(c))
            for r in robots
            for c in sorted(units.robot_capabilities[index[r.name]])
        ]
        self._capable_set = frozenset(self._capable)

    def __contains__(self, atom: object) -> bool:
        if isinstance(atom, tuple) and len(atom) == 3 and atom[0] == "capable":
            return (atom[1], atom[2]) in self._capable_set
        return super().__contains__(atom)

    def __iter__(self) -> Iterator[Atom]:
        yield from super().__iter__()
        for r, c in self._capable:
            yield ("capable", r, c)

    def __len__(self) -> int:
        return super().__len__() + len(self._capable)

    def check(self, check_atom: Any) -> str | None:
        message = super().check(check_atom)
        if message or not self._capable:
            return message
        atom: Atom = ("capable", *self._capable[0])
        found = check_atom(atom)
        return f"atom {atom!r}: {found}" if found else None


def capability_model(grid: WaypointGrid, units: Units, *, name: str = "coverage") -> Problem:
    """The validator's model of the full typed problem (every robot, every feasible unit)."""
    base = coverage_model(grid, name=name)
    objects = dict(base.objects)
    objects.update((capability_object(c), ("capability",)) for c in units.capabilities)
    goal_cells = np.asarray(grid.goals, dtype=np.int64)
    feasible = np.flatnonzero(~units.unfeasible)
    goal = tuple(
        Literal(
            (
                "actuated",
                grid.waypoint_name(int(goal_cells[units.goal[u]])),
                capability_object(units.capability[u]),
            )
        )
        for u in feasible.tolist()
    )
    init = CapableInit(grid, list(grid.robots), units)
    return Problem(pddl_name(name), CAPABILITY_DOMAIN, objects, init, goal)
