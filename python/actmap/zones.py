"""Zones: areas of the map, in a GeoJSON file, that say where goals are and where robots drive.

The file (pinned: outside tools write it) is a GeoJSON FeatureCollection (RFC 7946) of
``Polygon`` / ``MultiPolygon`` features in the map frame: coordinates are metres, ``[x, y]``
in the frame of the map's origin (a third coordinate, an altitude, is allowed and ignored),
outer boundary first, then its holes, as Nav2's coverage server takes its areas. Each feature's
``properties``:

- ``name``: unique, the name reports use (the project's name rule, ``actmap.names``);
- ``kind``: ``cover`` (when at least one cover zone exists, goals are only inside cover zones:
  an area selection), ``skip`` (no goals inside) or ``keepout`` (no robot may drive there:
  its centre never enters; see :mod:`actmap.keepout`);
- ``require`` (optional): the capabilities a goal inside needs (a non-empty list of capability
  names; ``any``: one robot of any kind). A goal needs the union of the ``require`` of the
  zones holding it, or the scenario's ``default_require`` when none has one
  (:mod:`actmap.capabilities`).

A frame can be named, as a ROS message's ``frame_id``, at the top (``"frame_id": "map"``) or
per feature (``properties.frame_id``); any frame other than ``map`` is refused, and so is an
RFC 7946-obsolete ``crs`` member naming anything (a file in longitude/latitude, most often).

**Which pixels a zone holds.** A pixel belongs to a zone when its centre (the map's pixel ->
world rule, ``OccupancyMap.pixels_to_world``) lies strictly inside the zone's polygons (holes
excluded; shapely's ``contains_xy``). A goal waypoint is in a zone when its centre pixel is.

**Hostile files** are typed errors (:class:`~actmap.ZoneError`, a ScenarioError) naming the file
and the zone (its name, or its feature index when it has none): not a FeatureCollection, a
geometry other than Polygon / MultiPolygon, an empty or zero-area geometry, an open or short
ring, a non-finite coordinate, a self-intersecting polygon or a hole outside its boundary
(shapely's ``explain_validity`` says where), more than :data:`MAX_ZONE_VERTICES` vertices in a
zone or :data:`MAX_FILE_VERTICES` in the file, a file beyond :data:`MAX_ZONE_BYTES`, an unknown
kind, a missing or duplicate name, a zone wholly outside the map (checked once the map is
loaded: coordinates in another frame, most often).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ._errors import InputError, ZoneError
from .capabilities import capability_list
from .names import MAX_NAME

if TYPE_CHECKING:  # shapely is imported where a zone file is read: not by every run
    from shapely.geometry import MultiPolygon, Polygon
from .names import short_repr as _short

__all__ = [
    "ZONE_KINDS",
    "MAX_ZONE_BYTES",
    "MAX_ZONE_VERTICES",
    "MAX_FILE_VERTICES",
    "Zone",
    "load_zones",
    "zone_pixels",
]

#: The kinds a zone may have.
ZONE_KINDS = ("cover", "skip", "keepout")
#: A zone file larger than this is refused before it is parsed.
MAX_ZONE_BYTES = 64 << 20
#: Vertices (over all rings) of one zone, and of the whole file, beyond which it is refused.
MAX_ZONE_VERTICES = 100_000
MAX_FILE_VERTICES = 500_000
_FRAMES = ("map",)


@dataclass(frozen=True)
class Zone:
    """One zone of a zone file: its name, kind, required capabilities (lower case, file order;
    empty when the zone has no ``require``) and its area in the map frame (a valid shapely
    Polygon or MultiPolygon, metres)."""

    name: str
    kind: str
    require: tuple[str, ...]
    area: Polygon | MultiPolygon


def load_zones(path: Path, where: str) -> tuple[Zone, ...]:
    """Reads and checks the zone file ``path`` (``where`` names the scenario and key in
    messages); the zones in file order. Every check of the module docstring that needs no map
    is made here: ZoneError otherwise."""
    at = f"{where}: {path}"
    try:
        size = path.stat().st_size
    except OSError as err:
        raise ZoneError(f"{at}: zone file cannot be read: {err}") from None
    if size > MAX_ZONE_BYTES:
        raise ZoneError(f"{at}: zone file of {size} bytes (at most {MAX_ZONE_BYTES})")
    try:
        data = json.loads(path.read_bytes())
    except (OSError, ValueError, RecursionError) as err:
        raise ZoneError(f"{at}: not a GeoJSON file: {str(err)[:200]}") from None
    if not isinstance(data, dict) or data.get("type") != "FeatureCollection":
        raise ZoneError(f"{at}: expected a GeoJSON FeatureCollection")
    _check_crs(at, data)
    _check_frame(at, "the file", data.get("frame_id"))
    features = data.get("features")
    if not isinstance(features, list):
        raise ZoneError(f"{at}: key 'features' must be a list of Feature objects")
    zones: list[Zone] = []
    seen: set[str] = set()
    total = 0
    for index, feature in enumerate(features):
        zone, vertices = _zone(at, index, feature)
        total += vertices
        if total > MAX_FILE_VERTICES:
            raise ZoneError(
                f"{at}: zone '{zone.name}': the file holds more than {MAX_FILE_VERTICES} vertices"
            )
        if zone.name in seen:
            raise ZoneError(f"{at}: zone '{zone.name}': duplicate zone name")
        seen.add(zone.name)
        zones.append(zone)
    return tuple(zones)


def _check_crs(at: str, data: dict[str, Any]) -> None:
    crs = data.get("crs")
    if crs is None:
        return
    props = crs.get("properties") if isinstance(crs, dict) else None
    name = props.get("name") if isinstance(props, dict) else None
    if name not in _FRAMES:
        raise ZoneError(
            f"{at}: 'crs' {_short(name if name is not None else crs, 80)}: zones are metres in "
            "the map frame (no crs, or frame_id 'map'), not geographic coordinates"
        )


def _check_frame(at: str, who: str, frame: Any) -> None:
    if frame is not None and frame not in _FRAMES:
        raise ZoneError(
            f"{at}: {who}: frame_id {_short(frame, 60)}: zones must be given in the map frame "
            "('map')"
        )


def _zone(at: str, index: int, feature: Any) -> tuple[Zone, int]:
    """One feature as a Zone, and its vertex count."""
    if not isinstance(feature, dict) or feature.get("type") != "Feature":
        raise ZoneError(f"{at}: feature {index}: expected a GeoJSON Feature object")
    props = feature.get("properties")
    if not isinstance(props, dict):
        raise ZoneError(f"{at}: feature {index}: has no properties (name and kind needed)")
    name = props.get("name")
    if name is None:
        raise ZoneError(f"{at}: feature {index}: property 'name' is missing")
    # Zone names appear in reports and messages only (no PDDL object, no file): any short
    # printable text.
    if (
        not isinstance(name, str)
        or not name.strip()
        or len(name) > MAX_NAME
        or not name.isprintable()
    ):
        raise ZoneError(
            f"{at}: feature {index}: property 'name' must be printable text of 1 to "
            f"{MAX_NAME} characters, got {_short(name, 60)}"
        )
    who = f"{at}: zone '{name}'"
    kind = props.get("kind")
    if kind not in ZONE_KINDS:
        raise ZoneError(f"{who}: kind {_short(kind, 40)} is not one of {', '.join(ZONE_KINDS)}")
    _check_frame(at, f"zone '{name}'", props.get("frame_id"))
    require = _require(who, props.get("require"))
    area, vertices = _area(who, feature.get("geometry"))
    return Zone(name, kind, require, area), vertices


def _require(who: str, value: Any) -> tuple[str, ...]:
    if value is None:
        return ()
    return capability_list(value, who, "require", ZoneError)


def _area(who: str, geometry: Any) -> tuple[Polygon | MultiPolygon, int]:
    """The checked shapely area of a GeoJSON geometry, and its vertex count."""
    import shapely
    from shapely.geometry import MultiPolygon
    from shapely.validation import explain_validity

    if not isinstance(geometry, dict):
        raise ZoneError(f"{who}: has no geometry (empty)")
    kind = geometry.get("type")
    coordinates = geometry.get("coordinates")
    if kind == "Polygon":
        parts = [coordinates]
    elif kind == "MultiPolygon":
        if not isinstance(coordinates, list):
            raise ZoneError(f"{who}: MultiPolygon coordinates must be a list of polygons")
        parts = coordinates
    else:
        raise ZoneError(f"{who}: geometry {_short(kind, 40)} (expected Polygon or MultiPolygon)")
    if not isinstance(parts, list) or not parts:
        raise ZoneError(f"{who}: empty geometry")
    vertices = _count_vertices(who, parts)
    polygons = [_polygon(who, p, k) for k, p in enumerate(parts)]
    area: Polygon | MultiPolygon = polygons[0] if kind == "Polygon" else MultiPolygon(polygons)
    if not area.is_valid:
        raise ZoneError(f"{who}: invalid polygon: {explain_validity(area)}")
    if area.is_empty or area.area <= 0.0:
        raise ZoneError(f"{who}: empty geometry (no area)")
    shapely.prepare(area)
    return area, vertices


def _count_vertices(who: str, parts: list[Any]) -> int:
    """Counts vertices before any is converted, so that a huge file fails fast."""
    total = 0
    for part in parts:
        if not isinstance(part, list) or not part:
            raise ZoneError(f"{who}: a polygon must be a non-empty list of rings")
        for ring in part:
            if not isinstance(ring, list):
                raise ZoneError(f"{who}: a ring must be a list of positions")
            total += len(ring)
            if total > MAX_ZONE_VERTICES:
                raise ZoneError(f"{who}: more than {MAX_ZONE_VERTICES} vertices")
    return total


def _polygon(who: str, rings: list[Any], part: int) -> Polygon:
    from shapely.geometry import Polygon

    checked = []
    for k, ring in enumerate(rings):
        what = "boundary" if k == 0 else f"hole {k}"
        points = []
        for position in ring:
            if (
                not isinstance(position, list)
                or len(position) not in (2, 3)
                or not all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                    for v in position
                )
            ):
                raise ZoneError(
                    f"{who}: polygon {part} {what}: position {_short(position, 60)} is not "
                    "[x, y] in finite metres"
                )
            points.append((float(position[0]), float(position[1])))
        if len(points) < 4:
            raise ZoneError(
                f"{who}: polygon {part} {what}: a ring needs at least 4 positions, got "
                f"{len(points)}"
            )
        if points[0] != points[-1]:
            raise ZoneError(f"{who}: polygon {part} {what}: ring is not closed (first != last)")
        checked.append(points)
    return Polygon(checked[0], checked[1:])


def zone_pixels(zone: Zone, occupancy: Any, where: str) -> np.ndarray:
    """The (H, W) bool mask of the pixels whose centres lie strictly inside ``zone`` on
    ``occupancy`` (an OccupancyMap). Only the pixels of the zone's bounding box are tested. A
    zone wholly outside the map's extent is a ZoneError naming it (``where``: file)."""
    import shapely

    rows, cols = occupancy.occupied.shape
    x0, y0, x1, y1 = zone.area.bounds
    corners = np.array([[x0, y0], [x0, y1], [x1, y0], [x1, y1]], dtype=np.float64)
    try:
        pixels = occupancy.world_to_pixels(corners)
    except InputError as err:
        raise ZoneError(f"{where}: zone '{zone.name}': {err}") from None
    r0 = max(int(pixels[:, 0].min()) - 1, 0)
    r1 = min(int(pixels[:, 0].max()) + 2, rows)
    c0 = max(int(pixels[:, 1].min()) - 1, 0)
    c1 = min(int(pixels[:, 1].max()) + 2, cols)
    if r0 >= r1 or c0 >= c1:
        raise ZoneError(
            f"{where}: zone '{zone.name}': lies outside the {cols} x {rows} px map (bounds "
            f"x {x0:g}..{x1:g}, y {y0:g}..{y1:g} m; coordinates in another frame?)"
        )
    mask = np.zeros((rows, cols), dtype=bool)
    rr, cc = np.mgrid[r0:r1, c0:c1]
    centres = occupancy.pixels_to_world(
        np.stack([rr.ravel(), cc.ravel()], axis=1).astype(np.float64)
    )
    inside = shapely.contains_xy(zone.area, centres[:, 0], centres[:, 1])
    mask[r0:r1, c0:c1] = np.asarray(inside, dtype=bool).reshape(r1 - r0, c1 - c0)
    return mask


def zones_of_kind(zones: Sequence[Zone], kind: str) -> list[Zone]:
    """The zones of ``kind``, in file order."""
    return [z for z in zones if z.kind == kind]
