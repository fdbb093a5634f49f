"""A run's actuation masks kept in its folder (``geometry.npz``), for the runs that continue it.

A robot's navigable set L and actuation space A (``actmap.waypoints.ActuationMasks``, what a run
keeps of its actuation map) depend only on the map, the keepout, the connectivity and the
robot's geometry (pixel radius, reach, line of sight): not on where in L it starts, since L is
the component of its start. ``actmap replan`` continues a run with the same map and robots at
new poses inside their L, so it reads them back instead of computing the maps again
(``known`` of ``actmap.waypoints.waypoint_grid_of_robots``: the native grid then evaluates only
the BFS from the new start and eq. 8 at the goal centres, and gives the same grid).

The file is a zip (``numpy.load`` reads it) of, per robot, its two masks bit-packed
(``numpy.packbits``, row-major) and ``index.json``: per robot name its key, the SHA-256 of
everything its masks depend on (``FORMAT``, the actmap version, the map's shape and pixels, the
keepout pixels, the connectivity, the robot's radius, reach and line of sight) and its members.
A robot's masks are used only when the key recomputed from the run that reads them is the same
and the masks hold the robot's start (checked natively): a stale, foreign or damaged file is
never trusted. Reading never raises: a missing, unreadable or corrupted file (or member)
gives no masks for the robots concerned, and those maps are computed (``StoredGeometry.problem``
says why). The bytes are deterministic (fixed zip timestamps and compression level).

``reusing(stored)`` makes ``actmap.geometry.build_geometry`` offer the stored masks for the
duration of a ``with`` block: how ``actmap replan`` hands them to the whole pipeline (a task
with capabilities, robots added by ``--add``: those compute only their own maps) without a
parameter through every stage.
"""

from __future__ import annotations

import contextlib
import contextvars
import hashlib
import io
import json
import zipfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .actuation import RobotModel
from .waypoints import ActuationMasks

__all__ = [
    "FORMAT",
    "GEOMETRY_FILE",
    "StoredGeometry",
    "geometry_digest",
    "offered",
    "read_geometry",
    "reusing",
    "robot_key",
    "write_geometry",
]

GEOMETRY_FILE = "geometry.npz"
FORMAT = 1  # raised whenever what the masks are, or how they are stored, changes
_DATE = (1980, 1, 1, 0, 0, 0)  # fixed member timestamps: the same run, the same bytes
_LEVEL = 1  # deflate level: the masks are long runs, level 1 packs them nearly as tight
_INDEX = "index.json"
_HEADER_MAX = 4096  # bytes of a member beyond its packed bits (the .npy header)

_offered: contextvars.ContextVar[StoredGeometry | None] = contextvars.ContextVar(
    "actmap_stored_geometry", default=None
)


def _version() -> str:
    from ._core import __version__

    return str(__version__)


def geometry_digest(occupied: np.ndarray, keepout: np.ndarray | None, connectivity: int) -> bytes:
    """The SHA-256 of what every robot's masks on this map depend on besides the robot."""
    occ = np.ascontiguousarray(occupied, dtype=bool)
    h = hashlib.sha256()
    h.update(f"actmap-geometry/{FORMAT}/{_version()}/{occ.shape}/{int(connectivity)}".encode())
    h.update(np.packbits(occ).tobytes())
    if keepout is None:
        h.update(b"no keepout")
    else:
        h.update(b"keepout")
        h.update(np.packbits(np.ascontiguousarray(keepout, dtype=bool)).tobytes())
    return h.digest()


def robot_key(digest: bytes, robot: RobotModel) -> str:
    """The key of ``robot``'s masks on the map of ``digest``: its geometry, not its start."""
    reach = robot.radius if robot.actuation_radius is None else robot.actuation_radius
    h = hashlib.sha256(digest)
    h.update(f"/{int(robot.radius)}/{int(reach)}/{bool(robot.line_of_sight)}".encode())
    return h.hexdigest()


def _member(array: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.lib.format.write_array(buf, np.ascontiguousarray(array), allow_pickle=False)
    return buf.getvalue()


def write_geometry(
    path: Path,
    robots: Sequence[RobotModel],
    masks: Sequence[ActuationMasks],
    digest: bytes,
) -> None:
    """Writes the robots' masks (robot order) to ``path`` under their keys."""
    index: dict[str, Any] = {"format": FORMAT, "robots": {}}
    members: list[tuple[str, bytes]] = []
    for i, (robot, m) in enumerate(zip(robots, masks)):
        shape = [int(v) for v in m.navigable.shape]
        names = {"navigable": f"navigable_{i}.npy", "actuation": f"actuation_{i}.npy"}
        index["robots"][robot.name] = {"key": robot_key(digest, robot), "shape": shape, **names}
        members.append((names["navigable"], _member(np.packbits(m.navigable))))
        members.append((names["actuation"], _member(np.packbits(m.actuation))))
    with zipfile.ZipFile(path, "w") as archive:
        for name, data in [(_INDEX, json.dumps(index, sort_keys=True).encode()), *members]:
            info = zipfile.ZipInfo(name, date_time=_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            archive.writestr(info, data, compresslevel=_LEVEL)


class StoredGeometry:
    """The masks a run folder's ``geometry.npz`` holds, read member by member on request."""

    def __init__(self, data: bytes | None, problem: str = "") -> None:
        self.problem = problem  # why some or all masks are not offered ("" when none)
        self._archive: zipfile.ZipFile | None = None
        self._index: dict[str, Any] = {}
        if data is None:
            return
        try:
            archive = zipfile.ZipFile(io.BytesIO(data))
            index = json.loads(archive.read(_INDEX))
            if not isinstance(index, dict) or index.get("format") != FORMAT:
                raise ValueError(f"format {index.get('format')!r:.20}, not {FORMAT}")
            robots = index.get("robots")
            if not isinstance(robots, dict):
                raise ValueError("no robots in its index")
        except Exception as err:  # a damaged file is never trusted, and never fatal
            self.problem = f"{GEOMETRY_FILE}: not readable ({type(err).__name__}: {err})"[:200]
            return
        self._archive = archive
        self._index = robots

    def masks(self, robot: RobotModel, digest: bytes) -> ActuationMasks | None:
        """``robot``'s stored masks when their key is the one ``digest`` and the robot give
        and they read back whole; else None (the robot's map is then computed)."""
        entry = self._index.get(robot.name)
        if self._archive is None or not isinstance(entry, dict):
            return None
        if entry.get("key") != robot_key(digest, robot):
            self.problem = self.problem or f"{GEOMETRY_FILE}: robot '{robot.name}': stale key"
            return None
        try:
            shape = tuple(int(v) for v in entry["shape"])
            if len(shape) != 2 or min(shape) <= 0:
                raise ValueError(f"shape {shape}")
            pair = [self._read(str(entry[k]), shape) for k in ("navigable", "actuation")]
        except Exception as err:  # hostile content: the map is computed instead
            self.problem = (
                f"{GEOMETRY_FILE}: robot '{robot.name}': not readable ({type(err).__name__}: {err})"
            )[:200]
            return None
        return ActuationMasks(pair[0], pair[1])

    def _read(self, name: str, shape: tuple[int, int]) -> np.ndarray:
        assert self._archive is not None
        size = shape[0] * shape[1]
        packed = (size + 7) // 8
        info = self._archive.getinfo(name)
        if info.file_size > packed + _HEADER_MAX:  # never inflate more than a mask can be
            raise ValueError(f"member {name} is {info.file_size} bytes")
        with self._archive.open(info) as member:
            buf = io.BytesIO(member.read(packed + _HEADER_MAX + 1))
        # The header checked before any array is made of it (a forged shape allocates nothing).
        major, _ = np.lib.format.read_magic(buf)
        read_header = (
            np.lib.format.read_array_header_1_0
            if major == 1
            else np.lib.format.read_array_header_2_0
        )
        got, fortran, dtype = read_header(buf)
        if got != (packed,) or fortran or dtype != np.uint8:
            raise ValueError(f"member {name}: {dtype} {got}")
        bits = np.frombuffer(buf.read(packed), dtype=np.uint8)
        if bits.shape != (packed,):
            raise ValueError(f"member {name}: {bits.size} of {packed} bytes")
        return np.unpackbits(bits, count=size).reshape(shape).view(bool)


def read_geometry(folder: Path) -> StoredGeometry:
    """The stored masks of the run folder ``folder`` (none, with the reason, when the file is
    missing or unreadable: never an error)."""
    path = Path(folder) / GEOMETRY_FILE
    try:
        data = path.read_bytes()
    except OSError as err:
        return StoredGeometry(None, f"{GEOMETRY_FILE}: {type(err).__name__}")
    return StoredGeometry(data)


@contextlib.contextmanager
def reusing(stored: StoredGeometry | None) -> Iterator[None]:
    """Within the block, ``offered()`` is ``stored`` (``actmap.geometry.build_geometry``
    offers its masks to the native grid)."""
    token = _offered.set(stored)
    try:
        yield
    finally:
        _offered.reset(token)


def offered() -> StoredGeometry | None:
    """The stored geometry of the enclosing ``reusing`` block, None outside one."""
    return _offered.get()
