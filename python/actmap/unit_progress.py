"""What a run with capabilities has done: its (goal, capability) units, by a time or a stop.

In a run whose goals need capabilities (``actmap.capabilities``) the work is per *unit*, a
(goal, capability) pair, and a robot serving several units of one goal actuates it once per
unit at one stop (``actmap.capability_plans``). The schedule names a stop's goals with that
multiplicity (``"goals": ["wp_8_33", "wp_8_33"]``: two units) but not their capabilities; the
run's plan.txt says which (``(actuate r at wp cap-<c>)``), in the order the robot serves them.
So the units robot r has served by the end of its stop k are, for each goal g, the first n of
its actuations of g in plan order, n being how often g is listed in r's stops up to k: a stop
ends as a whole, and the route keeps the plan's stops and their goals in order.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ._errors import ReplanError
from .capabilities import ANY, CAPABILITY_PREFIX
from .names import pddl_name

__all__ = ["Unit", "plan_units", "units_served"]

Unit = tuple[str, str]  # (goal waypoint name, capability)


def plan_units(path: Path) -> dict[str, list[Unit]]:
    """Per robot (PDDL name) its actuations in plan.txt as (goal, capability), in plan order;
    an actuation of the paper's domain (no capability argument) serves ``any``. ReplanError
    for a file that is missing or not a coverage plan."""
    try:
        text = path.read_text()
    except OSError as err:
        raise ReplanError(f"{path}: cannot read the run's plan: {err}") from None
    out: dict[str, list[Unit]] = {}
    for number, line in enumerate(text.splitlines(), 1):
        words = line.strip().strip("()").split()
        if not words or words[0].startswith(";") or words[0] == "navigate":
            continue
        if words[0] != "actuate" or len(words) not in (4, 5):
            raise ReplanError(f"{path}:{number}: not an action of the coverage domain")
        capability = ANY
        if len(words) == 5:
            if not words[4].startswith(CAPABILITY_PREFIX):
                raise ReplanError(f"{path}:{number}: {words[4]!r:.60} is not a capability object")
            capability = words[4][len(CAPABILITY_PREFIX) :]
        out.setdefault(words[1], []).append((words[3], capability))
    return out


def units_served(
    schedule: Mapping[str, Sequence[Mapping[str, Any]]],
    units: Mapping[str, Sequence[Unit]],
    *,
    at: float | None = None,
    stops: Mapping[str, int] | None = None,
) -> frozenset[Unit]:
    """The units served (module docstring) by the robots of ``schedule`` (segments by robot,
    as schedule.json has them; ``units``: :func:`plan_units`): in the actuate segments that
    ended by ``at`` seconds, or in each robot's first ``stops[robot]`` actuate segments."""
    if (at is None) == (stops is None):
        raise ValueError("units_served: give either at or stops")
    done: set[Unit] = set()
    for robot, segments in schedule.items():
        actuate = [s for s in segments if s["kind"] == "actuate"]
        if stops is not None:
            ended = actuate[: stops.get(robot, 0)]
        else:
            assert at is not None
            ended = [s for s in actuate if float(s["t1"]) <= at]
        listed: dict[str, int] = {}
        for segment in ended:
            for goal in segment["goals"]:
                listed[goal] = listed.get(goal, 0) + 1
        if not listed:
            continue
        by_goal: dict[str, list[str]] = {}
        for goal, capability in units.get(pddl_name(robot), ()):
            by_goal.setdefault(goal, []).append(capability)
        for goal, count in listed.items():
            served = by_goal.get(goal, [])
            if len(served) < count:
                raise ReplanError(
                    f"robot '{robot}': its schedule actuates {goal} {count} times by then, its "
                    f"plan.txt {len(served)} times: the two files are not of one run"
                )
            done.update((goal, c) for c in served[:count])
    return frozenset(done)
