"""The report picture ``map.png``: the map with each robot's actuation space, the unfeasible
goals, the starts and the paths, one colour per robot.

Drawing is plain numpy on an RGB array (no imaging package): actuation spaces are blended in
their robot's colour, paths are Bresenham polylines through the centre pixels of the waypoints
a robot visits, starts are filled disks, unfeasible goals small dark-red crosses.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .png import write_png

__all__ = ["RobotLayer", "render_map", "robot_colour"]

# Distinguishable colours (Tableau 10), cycled for larger teams.
_PALETTE = np.array(
    [
        (31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
        (140, 86, 75), (227, 119, 194), (127, 127, 127), (188, 189, 34), (23, 190, 207),
    ],
    dtype=np.float64,
)


def robot_colour(index: int) -> tuple[int, int, int]:
    """The colour of the ``index``-th robot (cycled)."""
    c = _PALETTE[index % len(_PALETTE)]
    return int(c[0]), int(c[1]), int(c[2])


@dataclass
class RobotLayer:
    """What to draw of one robot: its actuation space (bool mask), start pixel and path (a
    sequence of (row, col) pixels visited in order)."""

    actuation: np.ndarray
    start: tuple[int, int]
    path: Sequence[tuple[int, int]] = field(default_factory=list)


def _line(a: tuple[int, int], b: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Pixels of the segment a-b (inclusive), sampled densely enough to leave no gaps."""
    n = max(abs(b[0] - a[0]), abs(b[1] - a[1])) + 1
    rows = np.rint(np.linspace(a[0], b[0], n)).astype(np.intp)
    cols = np.rint(np.linspace(a[1], b[1], n)).astype(np.intp)
    return rows, cols


def _disk(shape: tuple[int, int], centre: tuple[int, int], radius: int) -> np.ndarray:
    rr, cc = np.ogrid[: shape[0], : shape[1]]
    return (rr - centre[0]) ** 2 + (cc - centre[1]) ** 2 <= radius * radius


def render_map(
    path: str | Path | None,
    occupied: np.ndarray,
    robots: Sequence[RobotLayer],
    unfeasible: Sequence[tuple[int, int]] = (),
) -> np.ndarray:
    """Draws the picture, writes it to ``path`` as PNG (unless None) and returns it."""
    occ = np.asarray(occupied, dtype=bool)
    h, w = occ.shape
    image = np.where(occ[..., None], 40.0, 255.0) * np.ones(3)
    for i, layer in enumerate(robots):
        # Later (usually bigger) robots over earlier ones, each translucent.
        mask = np.asarray(layer.actuation, dtype=bool)
        image[mask] = 0.55 * image[mask] + 0.45 * _PALETTE[i % len(_PALETTE)]
    for i, layer in enumerate(robots):
        dark = _PALETTE[i % len(_PALETTE)] * 0.6
        points = [tuple(map(int, p)) for p in layer.path]
        for a, b in zip(points, points[1:]):
            rows, cols = _line(a, b)
            image[rows, cols] = dark
        radius = max(2, min(h, w) // 100)
        image[_disk((h, w), layer.start, radius + 1)] = (0, 0, 0)
        image[_disk((h, w), layer.start, radius)] = _PALETTE[i % len(_PALETTE)]
    for row, col in unfeasible:
        for d in range(-2, 3):
            for r, c in ((row + d, col + d), (row + d, col - d)):
                if 0 <= r < h and 0 <= c < w:
                    image[r, c] = (150, 0, 0)
    rgb = np.clip(image, 0, 255).astype(np.uint8)
    if path is not None:
        write_png(path, rgb)
    return rgb
