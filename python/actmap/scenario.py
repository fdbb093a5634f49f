"""Scenario files: a map, a waypoint spacing and a team of robots, in YAML.

The format (pinned: outside tools write such files; further keys are allowed and ignored)::

    name: corridor-high
    map: ../maps/longCorridor.png   # image, ROS map_server .yaml or Moving AI .map (relative)
    resolution: 0.1                 # m/px; required for images, read from a ROS .yaml otherwise
    waypoint_spacing: 10            # s_r in pixels
    robots:
      - name: r1
        radius: 0.6                 # metres
        actuation_radius: 0.6       # metres, optional, default = radius
        line_of_sight: false        # optional: true = the reach stops at walls (default: disk)
        start: [10.0, 15.0]         # x, y in metres, world frame (ROS: origin = lower-left pixel)

Lengths in metres become pixels as ``round(metres / resolution)``, rounding halves up (so that
0.6 / 0.1 = 5.999999999999999 gives 6); starts become pixels by the map's world -> pixel rule
(``col = floor((x - ox) / res)``, ``row = H - 1 - floor((y - oy) / res)``).

Everything is checked when the file is read, before any work: missing or mistyped keys, a map
file that does not exist, duplicate robot names. ``Scenario.robot_pixels`` checks each start
against the loaded map (inside the image, not on an obstacle).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ._errors import InputError

__all__ = ["ScenarioError", "RobotSpec", "PixelRobot", "Scenario", "load_scenario",
           "metres_to_pixels"]


class ScenarioError(InputError):
    """A scenario file that cannot be used; the message names the file and the key."""


@dataclass(frozen=True)
class RobotSpec:
    """A robot as the scenario file gives it, in metres and world coordinates."""

    name: str
    radius: float
    actuation_radius: float
    start: tuple[float, float]
    line_of_sight: bool = False


@dataclass(frozen=True)
class PixelRobot:
    """A robot on a loaded map: radii in pixels, start as a (row, col) pixel, and whether its
    reach stops at walls (``line_of_sight``)."""

    name: str
    radius: int
    actuation_radius: int
    start: tuple[int, int]
    line_of_sight: bool = False


def metres_to_pixels(metres: float, resolution: float) -> int:
    """``round(metres / resolution)``, halves up, robust to binary fractions (0.6/0.1 -> 6)."""
    return int(math.floor(metres / resolution + 0.5))


@dataclass(frozen=True)
class Scenario:
    """A checked scenario. ``map_path`` is absolute; ``resolution`` is None for ROS/.map files
    that carry their own (then the loaded map's resolution is used)."""

    name: str
    map_path: Path
    resolution: float | None
    waypoint_spacing: int
    robots: tuple[RobotSpec, ...]
    source: Path | None = None

    def load_map(self) -> Any:
        """The occupancy map, with the scenario's resolution for plain images."""
        from .occupancy import load_map

        occupancy = load_map(self.map_path, resolution=self.resolution)
        if self.resolution is not None and not math.isclose(
            occupancy.resolution, self.resolution, rel_tol=1e-9
        ):
            raise ScenarioError(
                f"{self._where()}: key 'resolution' is {self.resolution} but the map "
                f"{self.map_path} says {occupancy.resolution}"
            )
        return occupancy

    def robot_pixels(self, occupancy: Any) -> list[PixelRobot]:
        """Robots converted to pixels on ``occupancy``; a start outside the image or on an
        obstacle raises ScenarioError naming the robot."""
        res = float(occupancy.resolution)
        occupied = np.asarray(occupancy.occupied)
        rows, cols = occupied.shape
        out = []
        for robot in self.robots:
            row, col = occupancy.world_to_pixel(*robot.start)
            if not (0 <= row < rows and 0 <= col < cols):
                raise ScenarioError(
                    f"{self._where()}: robot '{robot.name}': start {list(robot.start)} m is "
                    f"pixel (row {row}, col {col}), outside the {cols} x {rows} px map"
                )
            if occupied[row, col]:
                raise ScenarioError(
                    f"{self._where()}: robot '{robot.name}': start {list(robot.start)} m is "
                    f"pixel (row {row}, col {col}), inside an obstacle"
                )
            out.append(PixelRobot(robot.name, metres_to_pixels(robot.radius, res),
                                  metres_to_pixels(robot.actuation_radius, res), (row, col),
                                  robot.line_of_sight))
        return out

    def _where(self) -> str:
        return str(self.source) if self.source else f"scenario '{self.name}'"


_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_-]*")
_IMAGE_SUFFIXES = {".png", ".pgm", ".ppm", ".bmp", ".jpg", ".jpeg", ".tif", ".tiff"}


def _number(where: str, key: str, value: Any, *, positive: bool, integer: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ScenarioError(f"{where}: key '{key}' must be a number, got {value!r}")
    if integer and not float(value).is_integer():
        raise ScenarioError(f"{where}: key '{key}' must be an integer, got {value!r}")
    if not math.isfinite(value) or (value <= 0 if positive else value < 0):
        bound = "> 0" if positive else ">= 0"
        raise ScenarioError(f"{where}: key '{key}' must be {bound}, got {value!r}")
    return float(value)


def _robot(where: str, index: int, entry: Any) -> RobotSpec:
    key = f"robots[{index}]"
    if not isinstance(entry, dict):
        raise ScenarioError(f"{where}: key '{key}' must be a mapping with name, radius, start")
    for required in ("name", "radius", "start"):
        if required not in entry:
            raise ScenarioError(f"{where}: key '{key}.{required}' is missing")
    name = entry["name"]
    if not isinstance(name, (str, int)) or isinstance(name, bool) or str(name) == "":
        raise ScenarioError(f"{where}: key '{key}.name' must be a non-empty string")
    name = str(name)
    if not _NAME.fullmatch(name):
        raise ScenarioError(
            f"{where}: key '{key}.name' = {name!r}: start with a letter, then use letters, "
            "digits, '_' or '-' (it becomes a PDDL object and a file name)"
        )
    radius = _number(where, f"{key}.radius", entry["radius"], positive=False)
    act = entry.get("actuation_radius", radius)
    act = _number(where, f"{key}.actuation_radius", act, positive=False)
    start = entry["start"]
    if (
        not isinstance(start, (list, tuple))
        or len(start) != 2
        or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in start)
    ):
        raise ScenarioError(f"{where}: key '{key}.start' must be [x, y] in metres, got {start!r}")
    line_of_sight = entry.get("line_of_sight", False)
    if not isinstance(line_of_sight, bool):
        raise ScenarioError(
            f"{where}: key '{key}.line_of_sight' must be true or false, got {line_of_sight!r}")
    return RobotSpec(name, radius, act, (float(start[0]), float(start[1])), line_of_sight)


def load_scenario(path: str | Path) -> Scenario:
    """Reads and checks a scenario file (see the module docstring for the format)."""
    source = Path(path)
    where = str(source)
    if not source.is_file():
        raise ScenarioError(f"{where}: scenario file does not exist")
    try:
        data = yaml.safe_load(source.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as err:
        raise ScenarioError(f"{where}: cannot read the scenario file: {err}") from err
    except yaml.YAMLError as err:
        raise ScenarioError(f"{where}: not valid YAML: {err}") from err
    if not isinstance(data, dict):
        raise ScenarioError(
            f"{where}: expected a mapping with keys name, map, waypoint_spacing, robots")
    for required in ("map", "waypoint_spacing", "robots"):
        if required not in data:
            raise ScenarioError(f"{where}: key '{required}' is missing")

    name = str(data.get("name") or source.stem)
    if not isinstance(data["map"], str) or not data["map"]:
        raise ScenarioError(f"{where}: key 'map' must be a file path")
    map_path = (source.parent / data["map"]).resolve()
    if not map_path.is_file():
        raise ScenarioError(f"{where}: key 'map': map file {map_path} does not exist")

    resolution = data.get("resolution")
    if resolution is not None:
        resolution = _number(where, "resolution", resolution, positive=True)
    elif map_path.suffix.lower() in _IMAGE_SUFFIXES:
        raise ScenarioError(
            f"{where}: key 'resolution' is missing: it is required for image maps ({map_path.name})"
        )

    spacing = int(_number(where, "waypoint_spacing", data["waypoint_spacing"], positive=True,
                          integer=True))
    robots_data = data["robots"]
    if not isinstance(robots_data, list) or not robots_data:
        raise ScenarioError(f"{where}: key 'robots' must be a non-empty list")
    robots = tuple(_robot(where, i, entry) for i, entry in enumerate(robots_data))
    seen: set[str] = set()
    for robot in robots:
        # PDDL names are case-insensitive: "R1" and "r1" would be one object.
        if robot.name.lower() in seen:
            raise ScenarioError(f"{where}: key 'robots': duplicate robot name '{robot.name}'")
        seen.add(robot.name.lower())
    return Scenario(name, map_path, resolution, spacing, robots, source.resolve())
