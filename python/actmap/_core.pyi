# Type stub of the compiled module actmap._core, generated from it by pybind11-stubgen
# (bash scripts/stubgen.sh); tests/python/test_api.py checks that it names everything the
# module exports.
"""
actmap native core (private: use the actmap package)
"""
from __future__ import annotations
import actmap
import collections.abc
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['ActuationMap', 'GoalAgenda', 'OccupancyMap', 'RobotCells', 'RobotFacts', 'SearchResult', 'SearchStats', 'StopToken', 'StripsTask', 'WaypointGrid', 'actuation_map', 'actuation_maps', 'build_task', 'cover_prices', 'coverage_problem_text', 'coverage_task', 'goal_agenda', 'improve_coverage_plan', 'load_map', 'map_format', 'plan_schedule', 'read_task', 'relaxed_costs', 'relaxed_plan_costs', 'robot_facts', 'route_min_makespan', 'route_stands', 'segments_clear', 'solve', 'solve_agendas', 'solve_many', 'start_distances', 'waypoint_grid', 'waypoint_grid_of_robots', 'worker_threads', 'write_coverage_problem', 'write_indented_json']
class OccupancyMap:
    """
    A boolean obstacle grid with resolution (m/px) and origin (x, y of the lower-left corner); rows are image rows.
    """
    @staticmethod
    def from_array(occupied: numpy.typing.ArrayLike, resolution: float = 1.0, origin: tuple[float, float] = (0.0, 0.0), yaw: float = 0.0) -> OccupancyMap:
        """
        An occupancy map holding a copy of a 2-D numpy bool array (True = obstacle); yaw (radians) rotates the image about its lower-left corner, as a ROS origin's yaw.
        """
    def __repr__(self) -> str:
        ...
    def pixel_to_world(self, row: typing.SupportsIndex, col: typing.SupportsIndex) -> tuple[float, float]:
        """
        World (x, y) of the centre of pixel (row, col).
        """
    def pixels_to_world(self, pixels: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
        """
        World (x, y) of many (row, col) points at once: an (N, 2) float array in, (N, 2) out; integers are pixel centres (as pixel_to_world), fractions lie between them.
        """
    def world_to_pixel(self, x: float, y: float) -> tuple[int, int]:
        """
        (row, col) of the pixel holding world point (x, y): col = floor((x - ox) / res), row = H - 1 - floor((y - oy) / res). May lie outside the map.
        """
    def world_to_pixels(self, points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.int64]:
        """
        (row, col) pixels of many world points at once ((N, 2) int64), as world_to_pixel.
        """
    @property
    def occupied(self) -> numpy.ndarray:
        """
        2-D bool array, True = obstacle (a read-only view, no copy).
        """
    @property
    def origin(self) -> tuple[float, float]:
        """
        World (x, y) of the lower-left corner of the lower-left pixel.
        """
    @property
    def resolution(self) -> float:
        """
        Metres per pixel.
        """
    @property
    def shape(self) -> tuple[int, int]:
        """
        (rows, cols).
        """
    @property
    def source(self) -> str:
        """
        File path, or 'array'.
        """
    @property
    def warnings(self) -> list[str]:
        """
        What loading noticed without failing (e.g. unknown ROS keys).
        """
    @property
    def yaw(self) -> float:
        """
        Rotation of the image about its lower-left corner, radians.
        """
class StopToken:
    """
    A stop switch for native calls in any thread.
    """
    def __init__(self) -> None:
        ...
    def stop(self) -> None:
        """
        Stops every native call that was given this token (grounding, search, geometry, the stop re-ordering; within ~20 ms).
        """
    @property
    def stopped(self) -> bool:
        ...
class ActuationMap:
    """
    Eq. 1-8 for one robot: free (C_free), navigable (L), actuation (A) as bool arrays; distance (BFS steps in L) and cost (AM, eq. 8) as int32 arrays, -1 where undefined. Arrays are read-only views.
    """
    def __repr__(self) -> str:
        ...
    @property
    def actuation(self) -> numpy.ndarray:
        """
        A (eq. 4): L dilated by the actuation disk.
        """
    @property
    def actuation_count(self) -> int:
        ...
    @property
    def actuation_radius(self) -> int:
        ...
    @property
    def connectivity(self) -> int:
        ...
    @property
    def cost(self) -> numpy.ndarray:
        """
        AM (eq. 8): 1 + min distance over L within the actuation radius, -1 outside A.
        """
    @property
    def distance(self) -> numpy.ndarray:
        """
        BFS steps from the start inside L (eq. 5), -1 outside L.
        """
    @property
    def free(self) -> numpy.ndarray:
        """
        C_free (eq. 2): pixels whose body disk holds no obstacle.
        """
    @property
    def line_of_sight(self) -> bool:
        """
        True when the reach is cut by line of sight (walls block it).
        """
    @property
    def name(self) -> str:
        ...
    @property
    def navigable(self) -> numpy.ndarray:
        """
        L (eq. 3): the component of C_free holding the start.
        """
    @property
    def navigable_count(self) -> int:
        ...
    @property
    def radius(self) -> int:
        ...
    @property
    def shape(self) -> tuple[int, int]:
        ...
    @property
    def start(self) -> tuple[int, int]:
        ...
class RobotCells:
    """
    One robot's facts on a WaypointGrid: cells it stands on, edges of its cell graph, reach pairs (from cell id, goal cell id), and per-goal estimated_cost (eq. 9), task_cost and feasible.
    """
    def __repr__(self) -> str:
        ...
    @property
    def cells(self) -> numpy.ndarray:
        ...
    @property
    def edges(self) -> numpy.ndarray:
        ...
    @property
    def estimated_cost(self) -> numpy.ndarray:
        ...
    @property
    def feasible(self) -> numpy.ndarray:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def pddl_name(self) -> str:
        """
        The robot's PDDL object: its name in lower case, as facts and plans spell it.
        """
    @property
    def reach(self) -> numpy.ndarray:
        ...
    @property
    def start(self) -> int:
        """
        Start cell id.
        """
    @property
    def task_cost(self) -> numpy.ndarray:
        ...
class WaypointGrid:
    """
    The downsampled waypoint grid (Sec. II-D): cells, goal waypoints and per-robot cell graphs; see actmap.waypoint_grid.
    """
    def __repr__(self) -> str:
        ...
    def cell_bounds(self, cell: typing.SupportsIndex) -> tuple[int, int, int, int]:
        """
        (r0, r1, c0, c1), half-open pixel bounds of a cell.
        """
    def cell_of_name(self, name: str) -> int:
        """
        The cell id of waypoint_name's 'wp_<row>_<col>' (any case); GridError otherwise.
        """
    def cell_of_pixel(self, row: typing.SupportsIndex, col: typing.SupportsIndex) -> int:
        ...
    def centre_pixel(self, cell: typing.SupportsIndex) -> tuple[int, int]:
        ...
    def waypoint_name(self, cell: typing.SupportsIndex) -> str:
        """
        'wp_<cell row>_<cell col>'.
        """
    @property
    def cell_cols(self) -> int:
        ...
    @property
    def cell_rows(self) -> int:
        ...
    @property
    def goal_pixels(self) -> numpy.ndarray:
        ...
    @property
    def goals(self) -> numpy.ndarray:
        ...
    @property
    def robots(self) -> list[RobotCells]:
        ...
    @property
    def shape(self) -> tuple[int, int]:
        ...
    @property
    def spacing(self) -> int:
        ...
    @property
    def unfeasible(self) -> numpy.ndarray:
        ...
class StripsTask:
    """
    A grounded STRIPS task (immutable).
    """
    def add_effects(self, op: typing.SupportsInt | typing.SupportsIndex) -> list[int]:
        ...
    def delete_effects(self, op: typing.SupportsInt | typing.SupportsIndex) -> list[int]:
        ...
    def fact_index(self, name: str) -> int:
        ...
    def fact_name(self, fact: typing.SupportsInt | typing.SupportsIndex) -> str:
        ...
    def negative_preconditions(self, op: typing.SupportsInt | typing.SupportsIndex) -> list[int]:
        ...
    def operator_name(self, op: typing.SupportsInt | typing.SupportsIndex) -> str:
        ...
    def preconditions(self, op: typing.SupportsInt | typing.SupportsIndex) -> list[int]:
        ...
    @property
    def fact_names(self) -> list[str]:
        ...
    @property
    def goal(self) -> list[int]:
        ...
    @property
    def grounding_time(self) -> float:
        ...
    @property
    def init(self) -> list[int]:
        ...
    @property
    def negative_goal(self) -> list[int]:
        ...
    @property
    def num_facts(self) -> int:
        ...
    @property
    def num_operators(self) -> int:
        ...
    @property
    def operator_names(self) -> list[str]:
        ...
    @property
    def parse_time(self) -> float:
        ...
    @property
    def warnings(self) -> list[str]:
        ...
class SearchStats:
    @property
    def evaluations(self) -> int:
        ...
    @property
    def expansions(self) -> int:
        ...
    @property
    def generated(self) -> int:
        ...
    @property
    def grounding_time(self) -> float:
        ...
    @property
    def limit(self) -> str:
        ...
    @property
    def parse_time(self) -> float:
        ...
    @property
    def peak_memory_kb(self) -> int:
        ...
    @property
    def plan_length(self) -> int:
        ...
    @property
    def search_time(self) -> float:
        ...
    @property
    def warnings(self) -> list[str]:
        ...
class SearchResult:
    @property
    def plan(self) -> list[int]:
        ...
    @property
    def stats(self) -> SearchStats:
        ...
    @property
    def status(self) -> str:
        ...
class RobotFacts:
    """
    One robot's facts in a coverage problem (all of them, or those relevant to its goals).
    """
    @property
    def edges(self) -> numpy.ndarray:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def reach(self) -> numpy.ndarray:
        ...
    @property
    def start(self) -> int:
        ...
class GoalAgenda:
    """
    One robot's goals in parts, planned one after the other (goal_agenda.hpp).
    """
    @property
    def margin(self) -> int:
        ...
    @property
    def parts(self) -> list[numpy.ndarray]:
        ...
    @property
    def robot(self) -> int:
        ...
def actuation_map(occupied: numpy.typing.ArrayLike, robot: actmap.RobotModel, connectivity: typing.SupportsIndex = 8, keepout: numpy.typing.ArrayLike | None = None, stop: StopToken | None = None) -> ActuationMap:
    ...
def actuation_maps(occupied: numpy.typing.ArrayLike, robots: collections.abc.Sequence[actmap.RobotModel], connectivity: typing.SupportsIndex = 8, keepout: numpy.typing.ArrayLike | None = None, stop: StopToken | None = None) -> list[ActuationMap]:
    ...
def build_task(facts: collections.abc.Sequence[str], init: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], goal: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], operators: collections.abc.Sequence[tuple[str, collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]]], negative_preconditions: collections.abc.Sequence[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]] = [], negative_goal: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = []) -> StripsTask:
    ...
def cover_prices(num_cells: typing.SupportsInt | typing.SupportsIndex, goals: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], reach: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.int32]], starts: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], distances: typing.Annotated[numpy.typing.ArrayLike, numpy.int32]) -> dict[str, typing.Any]:
    """
    What the farthest-goal and load bounds read (cover_prices.hpp), one pass over each robot's reach pairs (viewed, not copied): a dict of farthest (int32, -1: no stop), price and nav_price (float64, inf: none), reached_by (bool, robots x goals) and pairs (the distinct stops counted).
    """
def coverage_problem_text(grid: WaypointGrid, name: str, robots: collections.abc.Sequence[RobotFacts], goals: typing.Annotated[numpy.typing.ArrayLike, numpy.int32]) -> str:
    """
    The PDDL problem text of these robots' facts and goals.
    """
def coverage_task(grid: WaypointGrid, facts: RobotFacts, goals: typing.Annotated[numpy.typing.ArrayLike, numpy.int32]) -> tuple[StripsTask, numpy.ndarray, numpy.ndarray, numpy.ndarray]:
    """
    The grounded single-robot coverage task (what parsing and grounding its text gives) and, per operator id, its step: kinds (0 navigate, 1 actuate), a (from or standing cell), b (to or goal cell).
    """
def goal_agenda(grid: WaypointGrid, robot: typing.SupportsInt | typing.SupportsIndex, goals: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], part_goals: typing.SupportsInt | typing.SupportsIndex, margin: typing.SupportsInt | typing.SupportsIndex = 0) -> GoalAgenda:
    """
    The goal agenda of a robot's goals (see goal_agenda.hpp).
    """
def improve_coverage_plan(num_cells: typing.SupportsInt | typing.SupportsIndex, edges: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], reach: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], start: typing.SupportsInt | typing.SupportsIndex, kinds: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], a: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], b: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], time_limit: typing.SupportsFloat | typing.SupportsIndex = 5.0, stop_cells: typing.Any = None, stop_goal_offsets: typing.Any = None, stop_goals: typing.Any = None, objective: str = 'length', stop: StopToken | None = None, keep_candidate: bool = False) -> tuple[numpy.ndarray, numpy.ndarray, numpy.ndarray, dict[str, typing.Any]]:
    """
    Improves one robot's coverage plan on its cell graph (see tour_improvement.hpp): kinds 0 = navigate a->b, 1 = actuate goal b standing on a. Optional candidate stops: stop_cells[i] actuates stop_goals[stop_goal_offsets[i]:stop_goal_offsets[i+1]]. Ctrl-C and the StopToken `stop` end it within milliseconds (the best plan so far, info['stopped'] True). `keep_candidate`: the candidate stops as given (goals, order), routed along shortest paths.
    """
def load_map(path: str | os.PathLike[str], resolution: float | None = None, threshold: float | None = None, filter_mask: bool = False, max_pixels: typing.Any = None) -> OccupancyMap:
    """
    Loads an image, ROS map_server yaml or Moving AI .map file; with filter_mask, as a costmap-filter mask (set where occupancy > occupied_thresh, unknown not set). An image of more than max_pixels pixels (default 25 Mpx, 0: no limit) is refused by its header.
    """
def map_format(path: str) -> str:
    """
    The kind of map file load_map reads at `path`, by its extension: 'image', 'ros_yaml' or 'moving_ai'; MapError for an extension it does not read.
    """
def plan_schedule(robots: collections.abc.Sequence[dict[str, typing.Any]], time_limit: typing.SupportsFloat | typing.SupportsIndex = 60.0, max_orders: typing.SupportsInt | typing.SupportsIndex = 8, stop: StopToken | None = None, connectivity: typing.SupportsInt | typing.SupportsIndex = 8, polish_orders: typing.SupportsInt | typing.SupportsIndex = 4, first_order: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = []) -> dict[str, typing.Any]:
    """
    Times a team collision-free (prioritised SIPP, see schedule_planner.hpp); a StopToken `stop` ends it from another thread (ok False, reason 'stopped on request'). Each robot is a dict: name, navigable (2-D bool), start (pixel id row * cols + col), stands (int32 pixel ids), dwell (seconds per stand, >= 0), radius (px), speed (px/s), optionally finish (pixel id where it must end, or None) and fixed ((pixels, times, arrivals): a timed path kept as a reservation when it stands, ExecutionRobot::fixed); connectivity 8 or 4 (its motion); polish_orders: how many more priority orders to try after the first schedule found (the earliest-ending is kept); first_order: a priority order (robot indices) tried before the planner's own. Returns a dict: ok, reason, timelines [(pixels, times, arrivals)] in robot order, priority, kept (per robot: its fixed path kept), orders_tried, expansions, seconds.
    """
def read_task(domain: str, domain_name: str, problem: str, problem_name: str, time_limit: typing.SupportsFloat | typing.SupportsIndex = 0.0, stop: StopToken | None = None) -> StripsTask:
    """
    Parses and grounds PDDL texts (names are used in error messages); time_limit <= 0: none. Ctrl-C and the stop token end grounding.
    """
def relaxed_costs(task: StripsTask, kind: str, facts: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.int32]:
    ...
def relaxed_plan_costs(task: StripsTask, facts: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.int32]:
    ...
def robot_facts(grid: WaypointGrid, robot: typing.SupportsInt | typing.SupportsIndex, goals: numpy.typing.ArrayLike | None = None, margin: typing.SupportsInt | typing.SupportsIndex = 0, start: typing.SupportsInt | typing.SupportsIndex = -1) -> RobotFacts:
    """
    A robot's facts: all of them (goals None), or those relevant to `goals` from `start` (-1: the robot's start; see coverage_task.hpp).
    """
def route_min_makespan(num_cells: typing.SupportsInt | typing.SupportsIndex, edges: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.int32]], reach: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.int32]], starts: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], goals: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], time_limit: typing.SupportsFloat | typing.SupportsIndex = 1.0, max_iterations: typing.SupportsInt | typing.SupportsIndex = 20000, stall_iterations: typing.SupportsInt | typing.SupportsIndex = 3000, target_makespan: typing.SupportsInt | typing.SupportsIndex = 0, seed: typing.SupportsInt | typing.SupportsIndex = 1, distance_memory: typing.SupportsInt | typing.SupportsIndex = 268435456, edge_costs: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.int32]] = [], stop_costs: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = [], goal_costs: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = [], finishes: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = [], neighbours: typing.Annotated[numpy.typing.ArrayLike, numpy.int32] = ..., territory_slack: typing.SupportsFloat | typing.SupportsIndex = 0.0, territory_weight: typing.SupportsFloat | typing.SupportsIndex = 0.0, stop: StopToken | None = None) -> tuple[list[typing.Any], dict[str, typing.Any]]:
    """
    Min-makespan routes for all robots (see makespan_routing.hpp): per robot a tuple (stop cells, goal offsets, goal cells, navigations, cost), and statistics. Optional cost model, one entry per robot: edge_costs (one per edge row), stop_costs, goal_costs, finishes (cell ids, -1: none); without it a robot's cost is its parallel steps. neighbours: (n, 2) goal cell pairs for the territory pass (empty: none), territory_slack its share of the makespan a robot may grow to beyond it, territory_weight the search's price of a split pair in mean edge costs.
    """
def route_stands(grid: WaypointGrid, navigable: numpy.typing.ArrayLike, radius: typing.SupportsInt | typing.SupportsIndex, start: tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex], kinds: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], a: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], b: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], occupied: typing.Any = None) -> tuple[numpy.typing.NDArray[numpy.int32], numpy.typing.NDArray[numpy.int32], numpy.typing.NDArray[numpy.int32]]:
    """
    A route's stands (execution/route_stands.hpp): (pixels (n, 2), goal offsets (n + 1), goal cells), from one robot's plan arrays (kind 0 navigate, 1 actuate).
    """
def segments_clear(occupied: numpy.typing.ArrayLike, from_pixels: typing.Annotated[numpy.typing.ArrayLike, numpy.int64], to_pixels: typing.Annotated[numpy.typing.ArrayLike, numpy.int64]) -> numpy.typing.NDArray[numpy.bool]:
    """
    Per pair i: whether pixel from_pixels[i] sees to_pixels[i] (actmap line of sight: no obstacle pixel's closed square meets the segment between the centres); pixels outside the image see nothing.
    """
def solve(task: StripsTask, time_limit: typing.SupportsFloat | typing.SupportsIndex, max_expansions: typing.SupportsInt | typing.SupportsIndex, memory_limit_mb: typing.SupportsInt | typing.SupportsIndex, preferred: bool, landmarks: str, stop: StopToken | None = None) -> SearchResult:
    ...
def solve_agendas(grid: WaypointGrid, agendas: collections.abc.Sequence[GoalAgenda], time_limit: typing.SupportsFloat | typing.SupportsIndex, max_expansions: typing.SupportsInt | typing.SupportsIndex, memory_limit_mb: typing.SupportsInt | typing.SupportsIndex, preferred: bool, landmarks: str, stop: StopToken | None = None) -> list[typing.Any]:
    """
    Plans every agenda in parallel native threads: per agenda (search result, kinds, a, b, parts planned), the plan as step arrays (0 navigate, 1 actuate).
    """
def solve_many(tasks: collections.abc.Sequence[StripsTask], time_limit: typing.SupportsFloat | typing.SupportsIndex, max_expansions: typing.SupportsInt | typing.SupportsIndex, memory_limit_mb: typing.SupportsInt | typing.SupportsIndex, preferred: bool, landmarks: str, stop: StopToken | None = None) -> list[SearchResult]:
    ...
def start_distances(num_cells: typing.SupportsInt | typing.SupportsIndex, edges: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.int32]], starts: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> numpy.typing.NDArray[numpy.int32]:
    """
    Breadth-first distances from each robot's start over its cell graph (-1: not connected), an int32 array (robots, num_cells).
    """
def waypoint_grid(occupied: numpy.typing.ArrayLike, maps: collections.abc.Sequence[ActuationMap], spacing: typing.SupportsIndex, names: collections.abc.Sequence[str] | None = None) -> WaypointGrid:
    ...
def waypoint_grid_of_robots(occupied: numpy.typing.ArrayLike, robots: collections.abc.Sequence[actmap.RobotModel], spacing: typing.SupportsIndex, connectivity: typing.SupportsIndex = 8, keepout: numpy.typing.ArrayLike | None = None, goal_area: numpy.typing.ArrayLike | None = None, stop: StopToken | None = None, known: collections.abc.Sequence[tuple[numpy.typing.NDArray[numpy.bool_], numpy.typing.NDArray[numpy.bool_]] | None] | None = None) -> tuple[WaypointGrid, list[tuple[numpy.ndarray, numpy.ndarray]], dict[str, float]]:
    """
    waypoint_grid(occupied, actuation_maps(occupied, robots, connectivity, keepout), spacing) with goals only inside goal_area (when given), without every robot's map alive at once (waypoint_grid.hpp): the grid, per robot a tuple (navigable, actuation) of bool images (all the run keeps of its map), and the seconds spent on maps and on cells, summed over the robots. Ctrl-C and the StopToken `stop` end it within milliseconds, even inside one large map (PlanningError for the token). `known`: per robot None or its (navigable, actuation) masks from an earlier build on the same map, robot geometry, connectivity and keepout (the caller's to guarantee); masks holding the robot's start skip its map (waypoint_grid.hpp).
    """
def worker_threads() -> int:
    """
    Threads the core's parallel loops use at most: the hardware threads, at most the CPUs this process may run on (its affinity), at most ACTMAP_THREADS when that is a positive integer. Read at each call.
    """
def write_coverage_problem(path: str, grid: WaypointGrid, name: str, robots: collections.abc.Sequence[RobotFacts], goals: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], stop: StopToken | None = None) -> None:
    """
    Writes coverage_problem_text(...) to `path` in blocks; a StopToken `stop` ends it between two blocks (PlanningError, the file left partial).
    """
def write_indented_json(path: str, compact: str, indent: typing.SupportsInt | typing.SupportsIndex) -> None:
    """
    Writes json.dumps(value, indent=indent) + newline to `path` from `compact`, json.dumps(value, separators=(',', ':')) (json_indent.hpp).
    """
__version__: str = '0.1.0'
