"""actmap: heterogeneous multi-robot coverage planning with actuation maps.

The compiled core lives in the private module ``actmap._core``; this package is its typed face.
"""

from . import planning, validation
from ._core import __version__
from ._errors import GridError, InputError, MapError, PddlError, PlanningError, RobotError
from .actuation import ActuationMap, RobotModel, actuation_map, actuation_maps
from .assignment import Assignment, assign_goals
from .coverage import coverage_problem, single_robot_problem
from .mapm import MapmConfig, MapmResult, plan_scenario
from .occupancy import OccupancyMap, load_map
from .scenario import Scenario, ScenarioError, load_scenario
from .validation import ValidationResult, validate
from .waypoints import RobotCells, WaypointGrid, waypoint_grid

__all__ = [
    "__version__",
    "InputError",
    "MapError",
    "RobotError",
    "GridError",
    "PddlError",
    "PlanningError",
    "OccupancyMap",
    "load_map",
    "ActuationMap",
    "RobotModel",
    "actuation_map",
    "actuation_maps",
    "RobotCells",
    "WaypointGrid",
    "waypoint_grid",
    "coverage_problem",
    "single_robot_problem",
    "validation",
    "validate",
    "ValidationResult",
    "planning",
    "Scenario",
    "ScenarioError",
    "load_scenario",
    "Assignment",
    "assign_goals",
    "MapmConfig",
    "MapmResult",
    "plan_scenario",
]
