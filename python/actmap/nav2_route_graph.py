"""``routes/<robot>.geojson``: a robot's timed route as a Nav2 Route Server graph.

The format is the one nav2_route's README and its sample graphs describe (read by its
``GeoJsonGraphFileLoader``): a GeoJSON ``FeatureCollection`` whose nodes are ``Point`` features
with ``properties: {id, frame}`` and whose edges are ``MultiLineString`` features with
``properties: {id, startid, endid}``. Node ids are ``0 .. n-1`` in the order the robot visits
them, edge ids follow (``n ..``), so that no two features share an id::

    node 0            where the robot is at t = 0 (its start)
    node 1 .. k       its stops in schedule order (one per actuate segment), each with
                      operations.stop = {"type": "stop", "trigger": "NODE",
                                         "metadata": {"wait_for": seconds}}
                      and metadata {"t0", "t1", "goals"}: when it stands there, what it actuates
    node k + 1        where it ends, when it drives on after its last stop (its finish)
    edge i            node i -> node i + 1: the schedule's driven polyline between them, with
                      metadata {"t0", "t1"} (waits on the way are inside that interval)

Everything is read from the content of schedule.json (:meth:`Schedule.to_json`), so the graph
is the schedule's own plan, and a graph can be rebuilt from a finished folder alone.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from .indented_json import write_indented_json

__all__ = ["route_graph", "write_route_graphs"]

Point = list[float]


def _node(node_id: int, xy: Point, frame: str, metadata: dict[str, Any]) -> dict[str, Any]:
    return {
        "type": "Feature",
        "properties": {"id": node_id, "frame": frame, "metadata": metadata},
        "geometry": {"type": "Point", "coordinates": [float(xy[0]), float(xy[1])]},
    }


def _edge(
    edge_id: int, start: int, end: int, line: list[Point], t0: float, t1: float
) -> dict[str, Any]:
    """The edge feature; ``line`` is used as it is (lists of two floats, not copied)."""
    if len(line) < 2:  # a LineString needs two positions (RFC 7946 3.1.4)
        line = [line[0], line[0]]
    return {
        "type": "Feature",
        "properties": {
            "id": edge_id,
            "startid": start,
            "endid": end,
            "metadata": {"t0": t0, "t1": t1},
        },
        "geometry": {
            "type": "MultiLineString",
            "coordinates": [line],  # route_graph's points: already [float, float] lists
        },
    }


def _extend(line: list[Point], path: Sequence[Sequence[float]]) -> None:
    for x, y in path:
        point = [float(x), float(y)]
        if not line or line[-1] != point:
            line.append(point)


def route_graph(
    robot: str, segments: Sequence[Mapping[str, Any]], frame: str = "map"
) -> dict[str, Any]:
    """The Nav2 route graph of one robot's schedule segments (schedule.json's
    ``robots[robot]``); an empty collection for a robot without segments."""
    if not segments:
        return {"type": "FeatureCollection", "name": robot, "features": []}
    nodes: list[tuple[Point, dict[str, Any], float | None]] = []  # position, metadata, wait
    legs: list[tuple[list[Point], float, float]] = []  # the line into each node after the first
    start = [float(v) for v in segments[0]["path"][0]]
    nodes.append((start, {"kind": "start", "t0": float(segments[0]["t0"])}, None))
    line: list[Point] = [start]
    leg_t0 = float(segments[0]["t0"])
    for seg in segments:
        kind = seg["kind"]
        if kind == "navigate":
            _extend(line, seg["path"])
        elif kind == "actuate":
            here = [float(v) for v in seg["path"][0]]
            _extend(line, [here])
            t0, t1 = float(seg["t0"]), float(seg["t1"])
            meta = {"kind": "stop", "t0": t0, "t1": t1, "goals": list(seg["goals"])}
            legs.append((line, leg_t0, t0))
            nodes.append((here, meta, t1 - t0))
            line, leg_t0 = [here], t1
    end = float(segments[-1]["t1"])
    if len(line) > 1:  # it drives on after its last stop: to its finish
        legs.append((line, leg_t0, end))
        nodes.append((line[-1], {"kind": "finish", "t0": end}, None))
    features = []
    for node_id, (xy, meta, wait) in enumerate(nodes):
        feature = _node(node_id, xy, frame, meta)
        if wait is not None:
            feature["properties"]["operations"] = {
                "stop": {"type": "stop", "trigger": "NODE", "metadata": {"wait_for": wait}}
            }
        features.append(feature)
    for i, (leg, t0, t1) in enumerate(legs):
        features.append(_edge(len(nodes) + i, i, i + 1, leg, t0, t1))
    return {"type": "FeatureCollection", "name": robot, "features": features}


def write_route_graphs(
    folder: str | Path, schedule: Mapping[str, Any] | None, robots: Sequence[str]
) -> dict[str, dict[str, Any]]:
    """``folder/<robot>.geojson`` for each of ``robots``, from ``schedule`` (schedule.json's
    content; None when the run has no schedule: each robot's graph is then empty). Returns
    the graphs by robot with their node features only (``actmap.rmf_tasks`` builds its
    requests from those; the edges' polylines, most of a graph, are not kept through the rest
    of the writing). Each file is written by the native
    indented-JSON writer (``actmap.indented_json``), the bytes of ``json.dumps(indent=1)``."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    frame = str(schedule.get("frame", "map")) if schedule is not None else "map"
    timed = schedule.get("robots", {}) if schedule is not None else {}
    graphs = {}
    for robot in robots:
        graph = route_graph(robot, timed.get(robot, []), frame)
        write_indented_json(folder / f"{robot}.geojson", graph, 1)
        nodes = [f for f in graph["features"] if f["geometry"]["type"] == "Point"]
        graphs[robot] = {"type": graph["type"], "name": graph["name"], "features": nodes}
    return graphs
