"""Occupancy maps: loading map files and wrapping numpy arrays.

Pixels are (row, col) with row 0 at the top of the image; ``resolution`` is metres per pixel and
``origin`` the world (x, y) of the lower-left corner of the map (ROS map_server convention). The
pinned conversion is ``col = floor((x - ox) / res)``, ``row = H - 1 - floor((y - oy) / res)``;
a pixel's world point is its centre.
"""

from __future__ import annotations

import numbers
import os
import warnings

from ._core import OccupancyMap, map_format
from ._core import load_map as _load_map
from ._errors import MapError
from .map_pixels import max_map_pixels

__all__ = ["OccupancyMap", "load_map", "map_format"]


def load_map(
    path: str | os.PathLike[str],
    *,
    resolution: float | None = None,
    threshold: float | None = None,
    max_pixels: int | None = None,
) -> OccupancyMap:
    """Load an occupancy map from a file.

    Formats (by extension): images ``.png .pgm .ppm .pnm .bmp`` (grey, grey+alpha, RGB, RGBA,
    8 or 16 bit; occupancy ``p = (max - grey) / max`` with grey the mean of the colour channels,
    obstacle where ``p > threshold``, default 0.5, resolution default 1.0, origin (0, 0)); ROS
    map_server ``.yaml``/``.yml`` (resolution, origin ``[x, y, yaw]`` with any yaw, negate,
    thresholds and mode read from the file; unknown keys are ignored with a ``UserWarning``, as
    map_server ignores them; unknown pixels are obstacles; ``resolution``/``threshold`` given
    here override the file's ``resolution``/``occupied_thresh``); Moving AI ``.map``
    (``. G S`` free, ``@ O T W`` blocked; a threshold is an error there). Only regular files
    are read (a FIFO or device is refused before it is opened). An image (or a ROS yaml's
    image) of more than ``max_pixels`` pixels is refused by its header before decoding
    (default: ``actmap.map_pixels``, 25 Mpx or ``ACTMAP_MAX_MAP_PIXELS``; 0: no limit).

    Raises:
        MapError: missing or unreadable file, unknown format, empty image, malformed yaml or
            ``.map``, a path or option of the wrong type (the message names the file and the
            line or key).
    """
    if isinstance(path, bytes) or not isinstance(path, (str, os.PathLike)):
        raise MapError(f"load_map: path must be a file path (str or os.PathLike), got {path!r:.60}")
    try:
        file = os.fspath(path)
    except TypeError as err:  # an os.PathLike whose __fspath__ returns bytes or nonsense
        raise MapError(f"load_map: path {path!r:.60} is not a usable file path: {err}") from None
    if not isinstance(file, str):
        raise MapError(f"load_map: path must be a str path, got {file!r:.60}")
    for key, value in (("resolution", resolution), ("threshold", threshold)):
        if value is not None and (
            isinstance(value, bool) or not isinstance(value, (int, float, numbers.Real))
        ):
            raise MapError(f"{file}: {key} must be a number, got {value!r:.60}")
    occupancy = _load_map(file, resolution, threshold, max_pixels=max_map_pixels(max_pixels))
    # The native loader never prints; what it noticed (unknown ROS keys, which map_server
    # ignores as well) reaches the caller as warnings.
    for message in occupancy.warnings:
        warnings.warn(message, UserWarning, stacklevel=2)
    return occupancy
