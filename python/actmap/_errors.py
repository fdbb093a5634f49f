"""The typed errors of actmap. All bad-input errors are ``ValueError`` subclasses.

They are plain Python classes, so that the parts of actmap that need no native code (the
independent validator above all) load without the compiled module. The native module maps each
C++ error type (``cpp/include/actmap/errors.hpp``) onto the class of the same name here
(``bindings/module.cpp``), and Python-side checks raise the same classes.
"""

from __future__ import annotations

__all__ = ["InputError", "MapError", "RobotError", "GridError", "PddlError", "PlanningError"]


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


class PlanningError(RuntimeError):
    """A planning failure that is not bad input."""
