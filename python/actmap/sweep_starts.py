"""Where a sweep's robots start: spread over the site (farthest-point sampling) or lined up at
their type's dock.

A robot may start where its disk of radius + clearance (pixels, the scenario's rounding) holds
no obstacle and lies inside the map (the scenario reader's rule, ``Scenario.robot_pixels``),
and only in the largest connected region of such pixels (the site's connectivity), so that a
robot does not start sealed in a pocket it cannot leave. Distances are in pixels between pixel
centres; the chosen pixels become metres by the map's own ``pixel_to_world``.

- ``spread``: the first robot takes a random candidate (``numpy.random.default_rng(seed)``),
  each next one the candidate farthest from the robots already placed (ties: the first in
  row-major order), each from its own candidates.
- ``dock``: each robot takes the candidate nearest its type's dock (metres, map frame) that
  keeps every robot placed before at least the sum of their radii and clearances away.

A team that does not fit raises :class:`~actmap.ScenarioError` naming the robot: the run is then
a row with that error.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ._errors import ScenarioError
from .robot_spec import RobotSpec
from .scenario import metres_to_pixels

__all__ = ["place_robots", "navigable_region"]


def navigable_region(occupied: np.ndarray, radius: int, connectivity: int) -> np.ndarray:
    """The pixels where a disk of ``radius`` px fits, in their largest connected region (a
    (n, 2) array of (row, col), row-major order)."""
    from scipy import ndimage

    free = ~np.asarray(occupied, dtype=bool)
    # Distance to the nearest obstacle pixel centre: the disk (d^2 <= r^2) is clear iff it is
    # beyond r; the border keeps the disk inside the image.
    clear = ndimage.distance_transform_edt(free) > radius
    rows, cols = free.shape
    inside = np.zeros_like(clear)
    if rows > 2 * radius and cols > 2 * radius:
        inside[radius : rows - radius, radius : cols - radius] = True
    mask = clear & inside
    structure = np.ones((3, 3), bool) if connectivity == 8 else None
    labels, count = ndimage.label(mask, structure=structure)
    if count == 0:
        return np.zeros((0, 2), dtype=np.int64)
    sizes = np.bincount(labels.ravel())[1:]
    largest = int(np.argmax(sizes)) + 1
    return np.argwhere(labels == largest)


def place_robots(
    occupancy: Any,
    robots: Sequence[RobotSpec],
    mode: str,
    seed: int,
    connectivity: int,
    docks: Sequence[tuple[float, float] | None] = (),
    regions: Any = None,
) -> list[tuple[float, float]]:
    """Each robot's start (x, y) in metres (module docstring). ``regions(radius_px)`` gives a
    robot's candidates (a cache of :func:`navigable_region`); ``docks`` one per robot in dock
    mode."""
    occupied = np.asarray(occupancy.occupied, dtype=bool)
    res = float(occupancy.resolution)
    if regions is None:

        def regions(radius: int) -> np.ndarray:
            return navigable_region(occupied, radius, connectivity)

    rng = np.random.default_rng(seed)
    placed: list[np.ndarray] = []
    reach: list[float] = []  # radius + clearance of each placed robot, metres
    for index, robot in enumerate(robots):
        radius = metres_to_pixels(robot.radius + robot.clearance, res)
        candidates = regions(radius)
        if len(candidates) == 0:
            raise ScenarioError(
                f"robot '{robot.name}': no pixel of the map holds its radius + clearance "
                f"({radius} px)"
            )
        # A hair more than the sum of radii: the metres that pixel centres become carry
        # rounding, and the scenario's check of the starts is strict.
        need = np.array([r + robot.radius + robot.clearance for r in reach]) / res + 1e-6
        gaps = (
            np.stack([np.hypot(*(candidates - p).T) for p in placed])
            if placed
            else np.zeros((0, len(candidates)))
        )
        if mode == "dock":
            dock = docks[index]
            assert dock is not None
            target = np.array(occupancy.world_to_pixel(*dock), dtype=float)
            order = np.argsort(np.hypot(*(candidates - target).T), kind="stable")
            fits = (gaps >= need[:, None]).all(axis=0) if placed else np.ones(len(order), bool)
            free = order[fits[order]]
            if len(free) == 0:
                raise ScenarioError(
                    f"robot '{robot.name}': no start near its dock {list(dock)} m keeps clear "
                    "of the robots placed before it"
                )
            pick = int(free[0])
        elif placed:
            nearest = gaps.min(axis=0)
            pick = int(np.argmax(nearest))
            if not (gaps[:, pick] >= need).all():
                raise ScenarioError(
                    f"robot '{robot.name}': the map has no room left for it to start clear of "
                    "the robots placed before it"
                )
        else:
            pick = int(rng.integers(len(candidates)))
        placed.append(candidates[pick].astype(float))
        reach.append(robot.radius + robot.clearance)
    out = []
    for p in placed:
        x, y = occupancy.pixel_to_world(int(p[0]), int(p[1]))
        out.append((float(x), float(y)))
    return out
