"""actmap: heterogeneous multi-robot coverage planning with actuation maps.

The compiled core lives in the private module ``actmap._core``; this package is its typed face.
"""

from . import planning
from ._core import __version__
from ._errors import GridError, InputError, MapError, PddlError, PlanningError, RobotError

__all__ = [
    "__version__",
    "InputError",
    "MapError",
    "RobotError",
    "GridError",
    "PddlError",
    "PlanningError",
    "planning",
]
