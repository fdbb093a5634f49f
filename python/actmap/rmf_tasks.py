"""``rmf/tasks.json``: one Open-RMF task request per robot, from the timed schedule.

Each robot that has stops gets a direct ``robot_task_request`` (rmf_api_msgs
``robot_task_request.json``) whose request (``task_request.json``) is a ``compose`` task
(rmf_fleet_adapter ``task_description__compose.json``): for every stop, in schedule order, a
``go_to_place`` phase to where it stands and a ``perform_action`` phase of the robot's action
(``category`` "clean": actmap's robots cover an area with a tool) with
``unix_millis_action_duration_estimate`` = the stop's dwell, ``use_tool_sink`` and
``expected_finish_location`` = the stand; then, for a robot with a finish, a last
``go_to_place`` there. The action's free ``description`` carries what an action executor needs:
the goals (waypoint names), the stand in the map frame and the schedule's ``t0``/``t1``.

Places are named ``<robot>_n<id>``, after the node of ``routes/<robot>.geojson`` at the same
point (its coordinates are in ``places`` too): a site whose RMF navigation graph uses other
names maps them there. The file::

    {"frame": "map", "fleet": "<scenario name>", "places": {"r1_n1": [x, y], ...},
     "requests": [{"type": "robot_task_request", "robot": "r1", "fleet": ..., "request": ...}]}
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from .indented_json import write_indented_json
from .nav2_route_graph import route_graph

__all__ = ["ACTION", "robot_task_request", "rmf_tasks", "write_rmf_tasks"]

#: The perform_action category of a stop (what FleetUpdateHandle::add_performable_action names).
ACTION = "clean"


def _place(robot: str, node_id: int) -> str:
    return f"{robot}_n{node_id}"


def robot_task_request(
    robot: str, fleet: str, graph: Mapping[str, Any], action: str = ACTION
) -> dict[str, Any] | None:
    """The robot's direct task request from its route graph (``route_graph``), None when it
    has no stop."""
    nodes = [f for f in graph["features"] if f["geometry"]["type"] == "Point"]
    phases: list[dict[str, Any]] = []
    stops = 0
    for node in nodes[1:]:
        props = node["properties"]
        meta = props["metadata"]
        place = _place(robot, props["id"])
        phases.append({"activity": {"category": "go_to_place", "description": place}})
        if meta["kind"] != "stop":
            continue
        stops += 1
        wait = props["operations"]["stop"]["metadata"]["wait_for"]
        phases.append(
            {
                "activity": {
                    "category": "perform_action",
                    "description": {
                        "category": action,
                        "description": {
                            "goals": meta["goals"],
                            "stand": node["geometry"]["coordinates"],
                            "frame": props["frame"],
                            "t0": meta["t0"],
                            "t1": meta["t1"],
                        },
                        "unix_millis_action_duration_estimate": int(round(wait * 1000)),
                        "use_tool_sink": True,
                        "expected_finish_location": place,
                    },
                }
            }
        )
    if stops == 0:
        return None
    return {
        "type": "robot_task_request",
        "robot": robot,
        "fleet": fleet,
        "request": {
            "category": "compose",
            "description": {
                "category": action,
                "detail": f"actmap coverage: {stops} stops",
                "phases": phases,
            },
            "labels": ["actmap"],
            "fleet_name": fleet,
        },
    }


def rmf_tasks(
    schedule: Mapping[str, Any] | None,
    robots: Sequence[str],
    fleet: str,
    graphs: Mapping[str, Mapping[str, Any]] | None = None,
) -> dict[str, Any]:
    """The content of rmf/tasks.json (module docstring) from schedule.json's content (None:
    no schedule, no requests); ``graphs``: the robots' route graphs of that schedule when
    already built (``actmap.nav2_route_graph.write_route_graphs`` returns them), else built."""
    frame = str(schedule.get("frame", "map")) if schedule is not None else "map"
    timed = schedule.get("robots", {}) if schedule is not None else {}
    places: dict[str, list[float]] = {}
    requests = []
    for robot in robots:
        graph = (
            graphs[robot]
            if graphs is not None and robot in graphs
            else route_graph(robot, timed.get(robot, []), frame)
        )
        for f in graph["features"]:
            if f["geometry"]["type"] == "Point":
                places[_place(robot, f["properties"]["id"])] = f["geometry"]["coordinates"]
        request = robot_task_request(robot, fleet, graph)
        if request is not None:
            requests.append(request)
    return {"frame": frame, "fleet": fleet, "places": places, "requests": requests}


def write_rmf_tasks(
    folder: str | Path,
    schedule: Mapping[str, Any] | None,
    robots: Sequence[str],
    fleet: str,
    graphs: Mapping[str, Mapping[str, Any]] | None = None,
) -> None:
    """Writes ``folder/tasks.json`` (the folder is made; ``graphs`` as for ``rmf_tasks``)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    # The bytes of json.dumps(indent=1), written natively (actmap.indented_json).
    write_indented_json(folder / "tasks.json", rmf_tasks(schedule, robots, fleet, graphs), 1)
