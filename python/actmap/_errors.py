"""The typed errors of actmap. All bad-input errors are ``ValueError`` subclasses.

They are defined by the native module (so C++ exceptions arrive as these classes) and
re-exported here; Python-side checks raise the same classes.
"""

from ._core import GridError, InputError, MapError, PddlError, PlanningError, RobotError

__all__ = ["InputError", "MapError", "RobotError", "GridError", "PddlError", "PlanningError"]
