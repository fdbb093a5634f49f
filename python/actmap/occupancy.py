"""Occupancy maps: loading map files and wrapping numpy arrays.

Pixels are (row, col) with row 0 at the top of the image; ``resolution`` is metres per pixel and
``origin`` the world (x, y) of the lower-left corner of the map (ROS map_server convention). The
pinned conversion is ``col = floor((x - ox) / res)``, ``row = H - 1 - floor((y - oy) / res)``;
a pixel's world point is its centre.
"""

from __future__ import annotations

import os
import warnings

from ._core import OccupancyMap
from ._core import load_map as _load_map

__all__ = ["OccupancyMap", "load_map"]


def load_map(
    path: str | os.PathLike[str],
    *,
    resolution: float | None = None,
    threshold: float | None = None,
) -> OccupancyMap:
    """Load an occupancy map from a file.

    Formats (by extension): images ``.png .pgm .ppm .pnm .bmp`` (grey, grey+alpha, RGB, RGBA,
    8 or 16 bit; occupancy ``p = (max - grey) / max`` with grey the mean of the colour channels,
    obstacle where ``p > threshold``, default 0.5, resolution default 1.0, origin (0, 0)); ROS
    map_server ``.yaml``/``.yml`` (resolution, origin ``[x, y, yaw]`` with any yaw, negate,
    thresholds and mode read from the file; unknown keys are ignored with a ``UserWarning``, as
    map_server ignores them; unknown pixels are obstacles; ``resolution``/``threshold`` given here override the
    file's ``resolution``/``occupied_thresh``); Moving AI ``.map`` (``. G S`` free,
    ``@ O T W`` blocked; a threshold is an error there).

    Raises:
        MapError: missing or unreadable file, unknown format, empty image, malformed yaml or
            ``.map`` (the message names the file and the line or key).
    """
    occupancy = _load_map(os.fspath(path), resolution, threshold)
    # The native loader never prints; what it noticed (unknown ROS keys, which map_server
    # ignores as well) reaches the caller as warnings.
    for message in occupancy.warnings:
        warnings.warn(message, UserWarning, stacklevel=2)
    return occupancy
