"""report.json's ``zones``: per zone of the scenario (file order), what became of it.

``{name: {kind, goals, unfeasible, require, covered_by}}``: ``goals`` the goal waypoints whose
centre pixel lies in the zone (none for a skip zone: they are removed; a keepout zone's goals
stay, covered by reach from outside), ``unfeasible`` those of them no robot can achieve (with
capabilities: those with a (goal, capability) unit nobody can serve; ``unfeasible_units`` then
says which capability is missing), ``require`` the capabilities a goal there needs (the zone's
``require``, or the scenario's ``default_require`` when it has none; ``["any"]``: one robot of
any kind), ``covered_by`` per goal and capability the robots whose validated plan actuates it
for that capability (``{"wp_3_4": {"mop": ["mop"], "uv": ["uv"]}}``; ``any`` without
capabilities; empty without a valid plan).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .capabilities import ANY
from .coverage_plan import ACTUATE, CoveragePlan
from .geometry import Geometry

__all__ = ["ZoneReport", "zone_report", "unfeasible_units"]


@dataclass(frozen=True)
class ZoneReport:
    """One zone's entry of report.json's ``zones``."""

    kind: str
    goals: list[str]
    unfeasible: list[str]
    require: list[str]
    covered_by: dict[str, dict[str, list[str]]]
    unfeasible_units: list[dict[str, str]] | None = field(default=None)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "kind": self.kind,
            "goals": self.goals,
            "unfeasible": self.unfeasible,
            "require": self.require,
            "covered_by": self.covered_by,
        }
        if self.unfeasible_units is not None:
            out["unfeasible_units"] = self.unfeasible_units
        return out


def unfeasible_units(geo: Geometry) -> list[dict[str, str]] | None:
    """report.json's ``unfeasible_units`` (a scenario with capabilities; else None): each
    (goal, capability) unit no robot can serve, with why (``missing``)."""
    units = geo.units
    if units is None:
        return None
    names = geo.goal_names
    return [
        {
            "goal": names[int(units.goal[u])],
            "capability": units.capability[u],
            "missing": units.missing(u),
        }
        for u in np.flatnonzero(units.unfeasible).tolist()
    ]


def _covered(geo: Geometry, plan: CoveragePlan) -> dict[str, dict[str, set[str]]]:
    """goal name -> capability -> robots actuating it for that capability in ``plan``."""
    names = [r.name for r in geo.grid.robots]
    acts = np.flatnonzero(plan.kinds == ACTUATE)
    goal_cells = np.asarray(geo.grid.goals, dtype=np.int64)
    out: dict[str, dict[str, set[str]]] = {}
    for i in acts.tolist():
        g = int(np.searchsorted(goal_cells, int(plan.b[i])))
        if g >= len(goal_cells) or goal_cells[g] != plan.b[i]:
            continue
        cap = plan.capabilities[int(plan.caps[i])] if plan.capabilities else ANY
        out.setdefault(geo.goal_names[g], {}).setdefault(cap, set()).add(names[plan.robots[i]])
    return out


def zone_report(geo: Geometry, plan: CoveragePlan, valid: bool) -> dict[str, ZoneReport] | None:
    """The zones' entries (None when the scenario has no zones); ``plan`` is the run's merged
    plan, read only when it is ``valid``."""
    areas = geo.areas
    if areas is None or not areas.zones:
        return None
    names = geo.goal_names
    pixels = np.asarray(geo.grid.goal_pixels, dtype=np.int64).reshape(-1, 2)
    covered = _covered(geo, plan) if valid else {}
    units = geo.units
    bad = np.array(geo.unfeasible, dtype=bool)
    missing = unfeasible_units(geo) or []
    if units is not None:
        bad[units.goal[units.unfeasible]] = True
    out: dict[str, ZoneReport] = {}
    for zone, mask in zip(areas.zones, areas.zone_masks):
        inside = [int(g) for g in np.flatnonzero(mask[pixels[:, 0], pixels[:, 1]])]
        goals = [names[g] for g in inside]
        held = set(goals)
        out[zone.name] = ZoneReport(
            zone.kind,
            goals,
            [names[g] for g in inside if bad[g]],
            list(zone.require or geo.default_require),
            {
                g: {c: sorted(rs) for c, rs in sorted(covered[g].items())}
                for g in goals
                if g in covered
            },
            None if units is None else [m for m in missing if m["goal"] in held],
        )
    return out
