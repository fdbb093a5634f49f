"""The geometry stage: the scenario's map, its robots in pixels, what the run keeps of their
actuation maps, and the waypoint grid (the paper's eq. 1-9, computed natively)."""

from __future__ import annotations

import contextlib
import functools
import time
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from ._errors import InputError, PlanningError, RobotError, ScenarioError
from .actuation import RobotModel
from .capabilities import (
    ANY,
    CAPABILITY_PREFIX,
    Units,
    goal_needs,
    goal_units,
    uses_capabilities,
)
from .geometry_cache import StoredGeometry, geometry_digest, offered
from .map_areas import MapAreas, map_areas
from .occupancy import OccupancyMap
from .remaining_goals import goal_area_without, needs_without, served_goals
from .run_clock import RunBudget, StageTimer
from .run_config import Progress
from .scenario import Scenario, check_finishes
from .waypoints import ActuationMasks, WaypointGrid, waypoint_grid_of_robots

__all__ = [
    "Geometry",
    "build_geometry",
    "check_spacing",
    "done_goals",
    "geometry_key",
    "naming_errors",
]


@dataclass(frozen=True)
class Geometry:
    """The map, the robots (the scenario's records, in grid order), what the run keeps of
    their actuation maps (navigable set and actuation space: ``ActuationMasks``) and the
    waypoint grid."""

    occupancy: OccupancyMap
    robots: list[RobotModel]
    masks: list[ActuationMasks]
    grid: WaypointGrid
    connectivity: int = 8  # the scenario's: of the actuation maps, cell graph and schedule
    areas: MapAreas | None = None  # zones and keepout on the map (None: the scenario has none)
    # Where the grid's goals may lie, when not everywhere: the zones' goal area, less the goals
    # already done of a resumed task (actmap.remaining_goals); None: every free cell centre.
    goal_area: np.ndarray | None = None
    # The (goal, capability) units when the scenario uses capabilities (actmap.capabilities);
    # None: the paper's model, one robot of any kind per goal.
    units: Units | None = None
    default_require: tuple[str, ...] = (ANY,)  # the scenario's
    # False when the run's deadline stopped the native geometry (build_geometry with a
    # budget): the grid then holds the waypoint layout and goals only, no robot's cells, and
    # ``masks`` is empty; the run reports it out of time in stage "geometry".
    complete: bool = True
    # The robots whose masks came from a stored geometry (actmap.geometry_cache) instead of
    # being computed: a replan's, read from the run it continues.
    reused: tuple[str, ...] = ()

    @functools.cached_property
    def goal_names(self) -> list[str]:
        """Each goal waypoint's name, in the grid's goal order."""
        return [self.grid.waypoint_name(int(c)) for c in self.grid.goals]

    @functools.cached_property
    def unfeasible(self) -> np.ndarray:
        """Per goal (grid order): no robot can achieve it (all False when the geometry was
        stopped before it knew: not shown unfeasible)."""
        if not self.complete:
            return np.zeros(len(self.grid.goals), dtype=bool)
        return np.asarray(self.grid.unfeasible, dtype=bool)


def build_geometry(
    scenario: Scenario,
    progress: Progress,
    timer: StageTimer | None = None,
    budget: RunBudget | None = None,
    stored: StoredGeometry | None = None,
) -> Geometry:
    """Loads the map, converts the robots to pixels and builds each robot's masks and the
    waypoint grid in one native call (``map_load``, ``actuation_maps`` and ``waypoint_grid``
    laps on ``timer``). With ``budget`` (the run's clock) the native call stops at its
    deadline, within milliseconds even inside one large map (its ``clock`` token), and the
    Geometry returned is not ``complete``: the waypoint layout without robots' cells.

    ``stored`` (default: the one ``actmap.geometry_cache.reusing`` offers, if any): masks of an
    earlier run on the same map; a robot whose stored masks match its key and hold its start
    skips its map (the same grid), the others' maps are computed (``Geometry.reused``)."""
    progress("loading", str(scenario.map_path))
    with naming_errors(scenario, "key 'map'"):
        occupancy = scenario.load_map()
    check_spacing(scenario, occupancy.occupied.shape)
    robots = scenario.robot_pixels(occupancy)
    areas = map_areas(scenario, occupancy)
    if timer:
        timer.lap("map_load")
    progress(
        "actuation maps",
        f"{len(robots)} robots on {occupancy.occupied.shape[1]} x "
        f"{occupancy.occupied.shape[0]} px, and the waypoint grid from them",
    )
    # One native call computes each robot's map and its cells at once, so that only one map per
    # thread is alive. Its wall time is split between the two stages in proportion to the
    # robots' summed times of each step.
    t0 = time.perf_counter()
    goal_area = areas.goal_area if areas else None
    with naming_errors(scenario, "key 'waypoint_spacing'", robots="key 'robots'"):
        done = done_goals(scenario, occupancy, areas)
        if done:
            goal_area = goal_area_without(
                occupancy.occupied, scenario.waypoint_spacing, done, goal_area
            )
        clock = budget.clock if budget is not None else None
        known = _known_masks(
            stored if stored is not None else offered(), occupancy, robots, areas, scenario
        )
        try:
            built = waypoint_grid_of_robots(
                occupancy.occupied,
                robots,
                scenario.waypoint_spacing,
                connectivity=scenario.connectivity,
                keepout=areas.keepout if areas else None,
                goal_area=goal_area,
                stop=clock,
                known=known,
            )
        except PlanningError:
            if clock is None or not clock.stopped:
                raise
            progress("actuation maps", "stopped: the run's time limit was reached")
            # The layout alone (no robot: no map to compute), for the report of the run.
            layout = waypoint_grid_of_robots(
                occupancy.occupied,
                [],
                scenario.waypoint_spacing,
                connectivity=scenario.connectivity,
                keepout=areas.keepout if areas else None,
                goal_area=goal_area,
            )
            if timer:
                timer.add({"actuation_maps": time.perf_counter() - t0})
            return Geometry(
                occupancy,
                robots,
                [],
                layout.grid,
                scenario.connectivity,
                areas,
                goal_area,
                None,
                scenario.default_require,
                complete=False,
            )
    check_finishes(
        scenario, robots, [m.navigable for m in built.masks], areas.keepout if areas else None
    )
    if timer:
        wall = time.perf_counter() - t0
        spent = built.map_seconds + built.cell_seconds
        maps_share = built.map_seconds / spent if spent > 0 else 1.0
        timer.add({"actuation_maps": wall * maps_share, "waypoint_grid": wall * (1 - maps_share)})
    return Geometry(
        occupancy,
        robots,
        built.masks,
        built.grid,
        scenario.connectivity,
        areas,
        goal_area,
        _units(scenario, built.grid, areas),
        scenario.default_require,
        reused=tuple(
            r.name
            for r, k in zip(robots, known or ())
            if k is not None
            and k.navigable.shape == occupancy.occupied.shape
            and bool(k.navigable[r.start])
        ),
    )


def _known_masks(
    stored: StoredGeometry | None,
    occupancy: OccupancyMap,
    robots: list[RobotModel],
    areas: MapAreas | None,
    scenario: Scenario,
) -> list[ActuationMasks | None] | None:
    """Per robot its stored masks whose key matches (None: computed), None without any."""
    if stored is None or not robots:
        return None
    digest = geometry_digest(
        occupancy.occupied, areas.keepout if areas else None, scenario.connectivity
    )
    known = [stored.masks(robot, digest) for robot in robots]
    return known if any(k is not None for k in known) else None


def geometry_key(geo: Geometry) -> bytes:
    """The digest ``actmap.geometry_cache`` keys the masks of ``geo``'s robots with."""
    return geometry_digest(
        geo.occupancy.occupied, geo.areas.keepout if geo.areas else None, geo.connectivity
    )


def done_goals(
    scenario: Scenario, occupancy: OccupancyMap, areas: MapAreas | None
) -> tuple[str, ...]:
    """The goals a resumed task leaves out (``actmap.remaining_goals``): its ``done_goals``
    and the goals all of whose needs its ``done_units`` serve."""
    if not scenario.done_units:
        return scenario.done_goals
    served = served_goals(
        occupancy.occupied,
        scenario.waypoint_spacing,
        scenario.done_units,
        areas.zones if areas else (),
        areas.zone_masks if areas else (),
        scenario.default_require,
    )
    return tuple(sorted(set(scenario.done_goals) | set(served)))


def check_spacing(scenario: Scenario, shape: tuple[int, ...]) -> None:
    """A waypoint spacing longer than the map's longer side makes a grid of one cell whose
    single waypoint stands for the whole map (often an unreachable one: a valid run with no
    goals, before): ScenarioError naming the key and the map's size."""
    rows, cols = int(shape[0]), int(shape[1])
    if scenario.waypoint_spacing > max(rows, cols):
        where = str(scenario.source) if scenario.source else f"scenario '{scenario.name}'"
        raise ScenarioError(
            f"{where}: key 'waypoint_spacing' is {scenario.waypoint_spacing} px, larger than "
            f"the map ({cols} x {rows} px): the waypoint grid would have one cell; make it at "
            f"most {max(rows, cols)} px"
        )


def _units(scenario: Scenario, grid: WaypointGrid, areas: MapAreas | None) -> Units | None:
    """The grid's units when some goal needs a capability other than ``any``."""
    zones = areas.zones if areas else ()
    if set(scenario.default_require) == {ANY} and all(set(z.require) <= {ANY} for z in zones):
        return None  # the paper's task, without a look at each goal
    needs = goal_needs(
        areas.zones if areas else (),
        areas.zone_masks if areas else (),
        np.asarray(grid.goal_pixels),
        scenario.default_require,
    )
    if scenario.done_units:
        # A resumed task: the units served before take their capabilities off their goals.
        names = [grid.waypoint_name(int(c)) for c in grid.goals]
        needs = needs_without(needs, names, scenario.done_units)
    if not uses_capabilities(needs):
        return None
    for robot in scenario.robots:
        if robot.name.lower().startswith(CAPABILITY_PREFIX):
            raise ScenarioError(
                f"{scenario.where()}: robot '{robot.name}': a robot name starting with "
                f"'{CAPABILITY_PREFIX}' clashes with the capability objects of the PDDL task"
            )
    caps = {r.name: r.capabilities for r in scenario.robots}
    return goal_units(grid, needs, [caps[r.name] for r in grid.robots])


@contextlib.contextmanager
def naming_errors(scenario: Scenario, key: str, *, robots: str | None = None) -> Iterator[None]:
    """Re-raises an input error of a geometry stage (same class) with the scenario file and the
    key it comes from in front (``robots`` for a RobotError, when given): the native messages
    name the robot or map, not the file."""
    try:
        yield
    except ScenarioError:
        raise
    except InputError as err:
        where = str(scenario.source) if scenario.source else f"scenario '{scenario.name}'"
        named = robots if robots is not None and isinstance(err, RobotError) else key
        raise type(err)(f"{where}: {named}: {err}") from None
