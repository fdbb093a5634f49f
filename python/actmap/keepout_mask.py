"""Nav2 keepout masks: a ROS map_server YAML + image in the costmap-filter convention.

Nav2's keepout filter reads its mask through map_server, so the mask's YAML keys mean what they
mean for a map (``image``, ``resolution``, ``origin [x, y, yaw]``, ``negate``, ``mode``,
``occupied_thresh``, ``free_thresh``), and a pixel is keepout where its occupancy exceeds
``occupied_thresh``, in every ``mode``: p = (255 - grey) / 255 (``negate``: grey / 255) for
``trinary`` and ``scale``, grey in percent for ``raw``. Unknown mask pixels (between the
thresholds, transparent in ``scale``, above 100 in ``raw``) are not keepout: Nav2's filter
skips them. The native loader applies these rules (``load_map(..., filter_mask=True)``).

The mask is resampled onto the scenario's map as Nav2 samples a mask under a costmap: each map
pixel takes the mask pixel holding its centre (map pixel -> world -> mask pixel, through the
two maps' own origins, yaws and resolutions); map pixels beyond the mask are not keepout.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ._core import load_map as _load_map
from ._core import map_format
from ._errors import InputError, ZoneError
from .map_pixels import max_map_pixels

__all__ = ["load_keepout_mask", "resample_mask"]


def load_keepout_mask(path: Path, occupancy: Any, where: str) -> np.ndarray:
    """The (H, W) bool keepout mask of ``occupancy`` from the mask file ``path`` (a ROS
    map_server YAML; ``where`` names the scenario and key in messages). ZoneError for a file
    that is not such a YAML or cannot be read, or a mask that does not overlap the map."""
    at = f"{where}: {path}"
    try:
        kind = map_format(str(path))
    except InputError as err:
        raise ZoneError(f"{where}: {err}") from None
    if kind != "ros_yaml":
        raise ZoneError(f"{at}: a keepout mask is a ROS map_server .yaml (Nav2's filter mask)")
    try:
        mask = _load_map(str(path), None, None, filter_mask=True, max_pixels=max_map_pixels(None))
    except InputError as err:
        raise ZoneError(f"{where}: {err}") from None
    resampled = resample_mask(mask, occupancy)
    return resampled


def resample_mask(mask: Any, occupancy: Any) -> np.ndarray:
    """``mask`` (an OccupancyMap whose set pixels are the area) on ``occupancy``'s pixels: a
    map pixel is set when the mask pixel holding its centre is set (beyond the mask: not)."""
    rows, cols = occupancy.occupied.shape
    rr, cc = np.mgrid[0:rows, 0:cols]
    centres = occupancy.pixels_to_world(
        np.stack([rr.ravel(), cc.ravel()], axis=1).astype(np.float64)
    )
    hit = mask.world_to_pixels(centres)
    set_pixels = np.asarray(mask.occupied, dtype=bool)
    mrows, mcols = set_pixels.shape
    inside = (hit[:, 0] >= 0) & (hit[:, 0] < mrows) & (hit[:, 1] >= 0) & (hit[:, 1] < mcols)
    out = np.zeros(rows * cols, dtype=bool)
    out[inside] = set_pixels[hit[inside, 0], hit[inside, 1]]
    return out.reshape(rows, cols)
