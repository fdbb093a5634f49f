"""The largest map image actmap decodes: a rule of memory, not of maps.

A compressed image says little about its decoded size (a 466 KB PNG of 20,000 x 20,000 px
decodes to 400 Mpx, and the actuation maps need tens of bytes per pixel and robot), so the
native loader refuses an image by the width and height in its header, before decoding, when it
has more than the limit: ``DEFAULT_MAX_PIXELS`` (25 Mpx, e.g. 5000 x 5000), or the environment's
``ACTMAP_MAX_MAP_PIXELS``, or ``load_map(max_pixels=...)`` / ``--max-map-pixels``; 0 lifts it.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator

from ._errors import MapError

__all__ = ["DEFAULT_MAX_PIXELS", "MAX_PIXELS_ENV", "max_map_pixels", "max_pixels_set"]

DEFAULT_MAX_PIXELS = 25_000_000  # cpp/include/actmap/grid/load_options.hpp: the same default
MAX_PIXELS_ENV = "ACTMAP_MAX_MAP_PIXELS"


def max_map_pixels(value: object = None) -> int:
    """The limit in force: ``value`` when given, else the environment's, else the default;
    MapError for anything but an integer >= 0."""
    source = "max_pixels"
    if value is None:
        text = os.environ.get(MAX_PIXELS_ENV)
        if text is None:
            return DEFAULT_MAX_PIXELS
        source = MAX_PIXELS_ENV
        try:
            value = int(text.strip())
        except ValueError:
            raise MapError(f"{MAX_PIXELS_ENV}={text!r:.60}: expected an integer >= 0") from None
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise MapError(f"{source} must be an integer >= 0 (0: no limit), got {value!r:.60}")
    return value


@contextlib.contextmanager
def max_pixels_set(value: int | None) -> Iterator[None]:
    """The environment's limit set to ``value`` for the block (None: left as it is), so that
    every map the block loads, wherever from, gets it."""
    if value is None:
        yield
        return
    max_map_pixels(value)  # checked before it is set
    before = os.environ.get(MAX_PIXELS_ENV)
    os.environ[MAX_PIXELS_ENV] = str(value)
    try:
        yield
    finally:
        if before is None:
            os.environ.pop(MAX_PIXELS_ENV, None)
        else:
            os.environ[MAX_PIXELS_ENV] = before
