"""actmap: heterogeneous multi-robot coverage planning with actuation maps.

The compiled core lives in the private module ``actmap._core``; this package is its typed face.
Names backed by native code load on first use (PEP 562), so that the pure-Python parts, the
typed errors and the independent validator (``actmap.validation``, ``actmap-validate``), work
without the compiled module: an outside checker must not depend on the code it checks.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from . import validation
from ._errors import (
    GridError,
    InputError,
    MapError,
    PddlError,
    PlanningError,
    ReplanError,
    RobotError,
    ScenarioWarning,
    SweepError,
    ZoneError,
)
from .validation import ValidationResult, validate

if TYPE_CHECKING:
    from . import planning
    from ._core import __version__
    from .actuation import ActuationMap, RobotModel, actuation_map, actuation_maps
    from .assignment import Assignment, assign_goals
    from .coverage import coverage_problem, single_robot_problem
    from .fleet_sweep import sweep
    from .mapm import MapmConfig, MapmResult, plan_scenario
    from .occupancy import OccupancyMap, load_map
    from .replan import replan
    from .scenario import Scenario, ScenarioError, load_scenario
    from .sweep_spec import SweepSpec, load_sweep
    from .waypoints import (
        ActuationMasks,
        RobotCells,
        WaypointGrid,
        waypoint_grid,
        waypoint_grid_of_robots,
    )

# name -> module that defines it (relative to this package); "" = the module itself.
_LAZY = {
    "__version__": "._core",
    "planning": "",
    "OccupancyMap": ".occupancy",
    "load_map": ".occupancy",
    "ActuationMap": ".actuation",
    "RobotModel": ".actuation",
    "actuation_map": ".actuation",
    "actuation_maps": ".actuation",
    "RobotCells": ".waypoints",
    "WaypointGrid": ".waypoints",
    "waypoint_grid": ".waypoints",
    "waypoint_grid_of_robots": ".waypoints",
    "ActuationMasks": ".waypoints",
    "coverage_problem": ".coverage",
    "single_robot_problem": ".coverage",
    "Scenario": ".scenario",
    "ScenarioError": ".scenario",
    "load_scenario": ".scenario",
    "Assignment": ".assignment",
    "assign_goals": ".assignment",
    "MapmConfig": ".mapm",
    "MapmResult": ".mapm",
    "plan_scenario": ".mapm",
    "sweep": ".fleet_sweep",
    "SweepSpec": ".sweep_spec",
    "load_sweep": ".sweep_spec",
    "replan": ".replan",
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'actmap' has no attribute {name!r}")
    value = (
        importlib.import_module(f".{name}", __name__)
        if module == ""
        else getattr(importlib.import_module(module, __name__), name)
    )
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


__all__ = [
    "__version__",
    "InputError",
    "MapError",
    "RobotError",
    "GridError",
    "PddlError",
    "PlanningError",
    "ScenarioWarning",
    "ZoneError",
    "OccupancyMap",
    "load_map",
    "ActuationMap",
    "RobotModel",
    "actuation_map",
    "actuation_maps",
    "RobotCells",
    "WaypointGrid",
    "waypoint_grid",
    "waypoint_grid_of_robots",
    "ActuationMasks",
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
    "SweepError",
    "sweep",
    "SweepSpec",
    "load_sweep",
    "ReplanError",
    "replan",
]
