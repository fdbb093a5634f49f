"""Plans of the typed domain with capabilities (``data/domains/coverage-capabilities.pddl``).

Each robot plans its goal cells on its own as always (its task's goals are the cells of its
(goal, capability) units, each once: the native per-robot machinery is unchanged); its plan
then becomes one of the typed domain by :func:`serve_units`: the first actuation of a goal
becomes one actuation per unit of the robot on that goal (``(actuate r at wp cap-mop)`` then
``(actuate r at wp cap-uv)``, at the same stand), a later actuation of the same goal keeps the
capability of its first unit. So every unit assigned to the robot is served by it, and only by
a robot that has the capability (``(capable r c)`` is a precondition the validator checks).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ._errors import PlanningError
from .capabilities import Units
from .coverage_plan import ACTUATE, CoveragePlan

__all__ = ["relabel_like", "serve_units"]


def serve_units(plan: CoveragePlan, units: Units, robot: int, mine: Sequence[int]) -> CoveragePlan:
    """Robot ``robot``'s ``plan`` (paper's domain, its actions only) serving its units
    ``mine`` in the typed domain (module docstring). PlanningError when the plan actuates a
    goal the robot has no unit of (never expected: its task's goals are its units' goals)."""
    names = units.capabilities
    index = {c: k for k, c in enumerate(names)}
    goal_cells = np.asarray(plan.grid.goals, dtype=np.int64)
    served = units.served(robot, mine)
    done: dict[int, int] = {}
    out: list[tuple[int, int, int, int]] = []
    for kind, a, b in zip(plan.kinds.tolist(), plan.a.tolist(), plan.b.tolist()):
        if kind != ACTUATE:
            out.append((kind, a, b, -1))
            continue
        g = int(np.searchsorted(goal_cells, b))
        if g >= len(goal_cells) or goal_cells[g] != b or g not in served:
            raise PlanningError(
                f"robot '{plan.grid.robots[robot].name}': its plan actuates "
                f"{plan.grid.waypoint_name(b)}, which is not the goal of one of its units"
            )
        if g in done:
            out.append((kind, a, b, done[g]))
            continue
        caps = [index[units.capability[u]] for u in served[g]]
        done[g] = caps[0]
        out.extend((kind, a, b, c) for c in caps)
    return _plan(plan, robot, out, names)


def relabel_like(plan: CoveragePlan, source: CoveragePlan) -> CoveragePlan:
    """``plan`` (one robot's, paper's domain: rebuilt from ``source``'s actions in another
    order, as the wait repair does) with the capabilities ``source`` gives the same
    actuations, in order; ``plan`` itself when ``source`` has none."""
    if not source.capabilities:
        return plan
    queue: dict[tuple[int, int], list[int]] = {}
    for kind, a, b, c in zip(
        source.kinds.tolist(), source.a.tolist(), source.b.tolist(), source.caps.tolist()
    ):
        if kind == ACTUATE:
            queue.setdefault((a, b), []).append(c)
    out = []
    for kind, a, b in zip(plan.kinds.tolist(), plan.a.tolist(), plan.b.tolist()):
        caps = queue.get((a, b)) if kind == ACTUATE else None
        if kind == ACTUATE and not caps:
            raise PlanningError("relabel_like: the plan actuates what its source does not")
        out.append((kind, a, b, caps.pop(0) if caps else -1))
    robot = int(plan.robots[0]) if len(plan) else 0
    return _plan(plan, robot, out, source.capabilities)


def _plan(
    plan: CoveragePlan, robot: int, steps: list[tuple[int, int, int, int]], names: tuple[str, ...]
) -> CoveragePlan:
    columns = [np.asarray(v, dtype=np.int32) for v in zip(*steps)]
    if not steps:
        columns = [np.zeros(0, dtype=np.int32)] * 4
    kinds, a, b, caps = columns
    return CoveragePlan(
        plan.grid, np.full(len(steps), robot, dtype=np.int32), kinds, a, b, caps, names
    )
