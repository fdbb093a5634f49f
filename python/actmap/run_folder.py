"""Writing a run's folder: the PDDL files, the plans, the robots' actuation masks
(geometry.npz: actmap.geometry_cache), the routes and schedule, the pictures
and the page (map.png, animation.gif, report.html: actmap.drawings, which records what it could
not draw instead of failing) and report.json (last, so that its times include the writing of
the others)."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import TYPE_CHECKING

from .coverage_plan import NAVIGATE
from .drawings import draw_run_pictures
from .geometry import geometry_key
from .geometry_cache import GEOMETRY_FILE, write_geometry
from .indented_json import write_indented_json
from .memory_release import cyclic_gc_paused, release_freed_memory
from .nav2_route_graph import write_route_graphs
from .render import RobotLayer
from .rmf_tasks import write_rmf_tasks
from .routes import write_routes
from .run_report import TIMES_INCLUDE

if TYPE_CHECKING:
    from .run_result import MapmResult

__all__ = ["write_run_folder", "map_layers"]


def write_run_folder(result: MapmResult, folder: Path, started: float) -> None:
    """Writes every file of ``result`` into ``folder``; ``started`` is the perf_counter value
    the run's total counts from (``times.write`` and ``times.total`` are completed here).
    The memory the stages freed is given back first, and the cyclic collector waits
    (``actmap.memory_release``): the writing's peak is then far under the routing's."""
    t_write = time.perf_counter()
    release_freed_memory()
    with cyclic_gc_paused():
        _write_files(result, folder, started, t_write)


def _write_files(result: MapmResult, folder: Path, started: float, t_write: float) -> None:
    (folder / "domain.pddl").write_text(result.domain)
    result.pddl.write(folder)
    if result.valid:
        # The plan's only text: the files (and the result's accessors, which they share).
        plan = result.plan
        (folder / "plan.txt").write_text(
            "".join(a + "\n" for a in plan) + f"; cost = {len(plan)} (unit cost)\n"
        )
        (folder / "parallel_plan.txt").write_text(
            "".join(line + "\n" for line in result.parallel_plan_lines())
        )
    geo = result.geometry
    if geo.complete and geo.masks:
        # The robots' masks, for a run that continues this one (actmap.geometry_cache).
        write_geometry(folder / GEOMETRY_FILE, geo.robots, geo.masks, geometry_key(geo))
    if result.routes:
        write_routes(folder / "routes", result.routes, result.occupancy)
    schedule = result.schedule.to_json(result.grid) if result.schedule.ok else None
    if schedule is not None:
        (folder / "schedule.json").write_text(json.dumps(schedule) + "\n")
    # The exports for fleet managers, in every folder (empty without a schedule).
    names = [robot.name for robot in result.robots]
    graphs = write_route_graphs(folder / "routes", schedule, names)
    write_rmf_tasks(folder / "rmf", schedule, names, result.scenario.name, graphs)
    report = result.report
    unfeasible = [tuple(report["waypoints"][name]) for name in report["unfeasible_goals"]]
    # Pictures never lose the run: what could not be drawn is said in report.json.
    report.pop("not_drawn", None)
    not_drawn = draw_run_pictures(
        folder, result, map_layers(result), unfeasible, schedule, animate=result.animate
    )
    if not_drawn:
        report["not_drawn"] = not_drawn
    times = result.run_report.times
    now = time.perf_counter()
    times["write"] = times.get("write", 0.0) + now - t_write
    times["total"] = now - started
    report["times_include"] = TIMES_INCLUDE
    write_indented_json(folder / "report.json", report, 2)  # json.dumps(indent=2)'s bytes


def map_layers(result: MapmResult) -> list[RobotLayer]:
    """What map.png draws of each robot: its start, path through the centre of each cell it
    navigates to (the driven path replaces it when there is a schedule), the goals its line
    of sight hides and the goals it was assigned."""
    grid = result.grid
    los = result.run_report.line_of_sight
    assigned = result.report["assignment"]
    layers = []
    for robot in result.robots:
        path = [robot.start]
        plan = result.robot_plans.get(robot.name)
        if plan is not None:
            for cell in plan.b[plan.kinds == NAVIGATE].tolist():
                row, col = grid.centre_pixel(int(cell))
                path.append((int(row), int(col)))
        hidden = [] if los is None else los.hidden_goals.get(robot.name, [])
        waypoints = result.report["waypoints"]
        goals = [tuple(waypoints[n]) for n in assigned.get(robot.name, [])]
        layers.append(
            RobotLayer(None, robot.start, path, [tuple(waypoints[n]) for n in hidden], goals)
        )
    return layers
