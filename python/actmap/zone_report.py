"""report.json's ``zones``: per zone of the scenario (file order), what became of it.

``{name: {kind, goals, unfeasible, require, covered_by}}``: ``goals`` the goal waypoints whose
centre pixel lies in the zone (none for a skip zone: they are removed; a keepout zone's goals
stay, covered by reach from outside), ``unfeasible`` those of them no robot can achieve,
``require`` the capabilities a goal there needs (``["any"]``: one robot of any kind),
``covered_by`` per goal the robots whose validated plan actuates it (empty without a valid
plan).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .geometry import Geometry

__all__ = ["ZoneReport", "zone_report"]


@dataclass(frozen=True)
class ZoneReport:
    """One zone's entry of report.json's ``zones``."""

    kind: str
    goals: list[str]
    unfeasible: list[str]
    require: list[str]
    covered_by: dict[str, list[str]]

    def to_json(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "goals": self.goals,
            "unfeasible": self.unfeasible,
            "require": self.require,
            "covered_by": self.covered_by,
        }


def zone_report(
    geo: Geometry, assigned: dict[str, list[str]], valid: bool
) -> dict[str, ZoneReport] | None:
    """The zones' entries (None when the scenario has no zones); ``assigned`` is the run's
    goal assignment (robot -> goal names), read only when the plan is ``valid``."""
    areas = geo.areas
    if areas is None or not areas.zones:
        return None
    names = geo.goal_names
    pixels = np.asarray(geo.grid.goal_pixels, dtype=np.int64).reshape(-1, 2)
    robots_of: dict[str, list[str]] = {}
    if valid:
        for robot, goals in assigned.items():
            for goal in goals:
                robots_of.setdefault(goal, []).append(robot)
    out: dict[str, ZoneReport] = {}
    for zone, mask in zip(areas.zones, areas.zone_masks):
        inside = [int(g) for g in np.flatnonzero(mask[pixels[:, 0], pixels[:, 1]])]
        goals = [names[g] for g in inside]
        out[zone.name] = ZoneReport(
            zone.kind,
            goals,
            [names[g] for g in inside if geo.unfeasible[g]],
            list(zone.require),
            {g: sorted(robots_of[g]) for g in goals if g in robots_of},
        )
    return out
