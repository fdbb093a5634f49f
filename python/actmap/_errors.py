"""The typed errors of actmap. All bad-input errors are ``ValueError`` subclasses.

They are plain Python classes, so that the parts of actmap that need no native code (the
independent validator above all) load without the compiled module. The native module maps each
C++ error type (``cpp/include/actmap/errors.hpp``) onto the class of the same name here
(``bindings/module.cpp``), and Python-side checks raise the same classes.
"""

from __future__ import annotations

__all__ = [
    "InputError",
    "MapError",
    "RobotError",
    "GridError",
    "PddlError",
    "ScenarioError",
    "SweepError",
    "ZoneError",
    "OutputError",
    "OutputBusyError",
    "ReplanError",
    "PlanningError",
    "BudgetSpent",
    "ScenarioWarning",
]


class InputError(ValueError):
    """Bad input: the message names the file, line, robot or key at fault."""


class MapError(InputError):
    """A map file or occupancy array that cannot be used."""


class RobotError(InputError):
    """A robot that does not fit its map (radius, start, name)."""


class GridError(InputError):
    """A waypoint-grid parameter out of range."""


class PddlError(InputError):
    """PDDL text outside the supported subset or malformed (file:line:col)."""


class ScenarioError(InputError):
    """A scenario file that cannot be used; the message names the file and the key."""


class SweepError(InputError):
    """A sweep file (``actmap sweep``) that cannot be used; the message names the file and the
    key."""


class ZoneError(ScenarioError):
    """A zone file or keepout mask of a scenario that cannot be used; the message names the
    file and the zone."""


class OutputError(InputError):
    """An output folder that cannot be written; the message names it."""


class OutputBusyError(OutputError):
    """Another process is writing the same output folder (its lock is held)."""


class ReplanError(InputError):
    """A run that cannot be continued as asked (``actmap replan`` / ``progress``): not a
    finished output folder, an unknown goal or robot, a pose off the map or in a wall, a time
    that is not a finite number of seconds >= 0, no robot left."""


class PlanningError(RuntimeError):
    """A planning failure that is not bad input."""


class ScenarioWarning(UserWarning):
    """A scenario key actmap does not know (a typo, most often): the key is ignored; the
    message names it and the nearest known key. ``load_scenario(strict=True)`` raises
    ScenarioError instead."""


class BudgetSpent(Exception):
    """The run's wall clock ran out inside a stage (for ``robot``, when one is concerned): the
    stage that raises it reports the limit as a failure; it never leaves the run."""

    def __init__(self, robot: str | None = None) -> None:
        super().__init__(robot)
        self.robot = robot
