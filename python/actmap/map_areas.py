"""A scenario's areas on its loaded map: the zones' pixels, where robots may not drive
(keepout zones and the keepout mask) and where goals are (cover and skip zones).

``goal_area`` is the union of the cover zones when there is one (else the whole map), less the
skip zones; ``keepout`` the union of the keepout zones and the resampled keepout mask. Both go
to the native waypoint grid (C++ ``actuation/area_masks.hpp``): keepout leaves every robot's
navigable set L (its centre never enters; the body may overlap, as with Nav2's keepout filter
without an inflation layer), the goal area limits the goal waypoints. Keepout is no obstacle:
the reach and line of sight pass over it, so a goal inside stays coverable from outside.
Everything downstream (EC, the cell graph, the task, validation, bounds, the schedule) follows
from L and the goals. A scenario without zones or mask has no areas (None), and its run is the
one it always was.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .keepout_mask import load_keepout_mask
from .scenario import Scenario
from .zones import Zone, zone_pixels

__all__ = ["MapAreas", "map_areas"]


@dataclass(frozen=True)
class MapAreas:
    """The areas of a scenario on its map: each zone (file order) with its pixel mask, the
    keepout mask's own pixels (None without a mask), and the two masks the grid reads
    (``keepout``, ``goal_area``: None when there is no such area)."""

    zones: tuple[Zone, ...]
    zone_masks: tuple[np.ndarray, ...]
    mask_keepout: np.ndarray | None
    keepout: np.ndarray | None
    goal_area: np.ndarray | None


def map_areas(scenario: Scenario, occupancy: Any) -> MapAreas | None:
    """The scenario's areas on ``occupancy``; None when it has neither zones nor a mask."""
    if not scenario.zones and scenario.keepout_mask is None:
        return None
    where = scenario.where()
    source = f"{where}: {scenario.zones_path}"
    masks = tuple(zone_pixels(zone, occupancy, source) for zone in scenario.zones)
    shape = np.asarray(occupancy.occupied).shape
    mask_keepout = None
    if scenario.keepout_mask is not None:
        mask_keepout = load_keepout_mask(
            scenario.keepout_mask, occupancy, f"{where}: key 'keepout_mask'"
        )

    def union(kind: str) -> np.ndarray | None:
        chosen = [m for z, m in zip(scenario.zones, masks) if z.kind == kind]
        if not chosen:
            return None
        out = np.zeros(shape, dtype=bool)
        for m in chosen:
            out |= m
        return out

    keepout = union("keepout")
    if mask_keepout is not None:
        keepout = mask_keepout.copy() if keepout is None else keepout | mask_keepout
    cover, skip = union("cover"), union("skip")
    goal_area = cover
    if skip is not None:
        goal_area = ~skip if goal_area is None else goal_area & ~skip
    return MapAreas(scenario.zones, masks, mask_keepout, keepout, goal_area)
