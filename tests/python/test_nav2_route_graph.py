"""routes/<robot>.geojson (issue 25): a Nav2 Route Server graph, checked independently.

The checker below reads only the written files: the GeoJSON structure RFC 7946 asks of a
FeatureCollection of Point and MultiLineString features, what nav2_route's README and sample
graphs ask of a graph (nodes with ``id`` and ``frame``, edges with ``id``, ``startid`` and
``endid`` naming nodes, unique ids), and that the graph is the schedule's plan: its stop nodes
are the robot's actuate segments of schedule.json in order, where they stand, with
``wait_for`` = the segment's dwell and its goals and ``t0`` in the metadata.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from actmap import plan_scenario
from actmap.nav2_route_graph import route_graph

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = [
    REPO / "data" / "scenarios" / "depot-fleet.yaml",
    REPO / "data" / "scenarios" / "corridor-high.yaml",
]


def _position(value: object) -> bool:
    return (
        isinstance(value, list)
        and len(value) >= 2
        and all(isinstance(v, (int, float)) and math.isfinite(v) for v in value)
    )


def check_geojson(graph: dict) -> tuple[list[dict], list[dict]]:
    """RFC 7946 structure and the Nav2 graph rules; returns (nodes, edges)."""
    assert graph["type"] == "FeatureCollection"
    assert isinstance(graph["features"], list)
    nodes, edges = [], []
    for f in graph["features"]:
        assert f["type"] == "Feature"
        assert isinstance(f["properties"], dict)
        geometry = f["geometry"]
        if geometry["type"] == "Point":
            assert _position(geometry["coordinates"])
            assert isinstance(f["properties"]["id"], int)
            assert f["properties"]["frame"] == "map"
            nodes.append(f)
        elif geometry["type"] == "MultiLineString":
            lines = geometry["coordinates"]
            assert isinstance(lines, list) and lines
            for line in lines:  # RFC 7946 3.1.4: two or more positions
                assert isinstance(line, list) and len(line) >= 2
                assert all(_position(p) for p in line)
            for key in ("id", "startid", "endid"):
                assert isinstance(f["properties"][key], int)
            edges.append(f)
        else:
            raise AssertionError(f"unexpected geometry {geometry['type']}")
    ids = [f["properties"]["id"] for f in nodes + edges]
    assert len(ids) == len(set(ids)), "feature ids must be unique"
    node_at = {f["properties"]["id"]: f["geometry"]["coordinates"] for f in nodes}
    for e in edges:
        start, end = e["properties"]["startid"], e["properties"]["endid"]
        assert start in node_at and end in node_at
        line = e["geometry"]["coordinates"][0]
        assert math.dist(line[0], node_at[start]) < 1e-9
        assert math.dist(line[-1], node_at[end]) < 1e-9
    return nodes, edges


@pytest.fixture(scope="module", params=SCENARIOS, ids=lambda p: p.stem)
def run(request, tmp_path_factory):
    folder = tmp_path_factory.mktemp("nav2") / "run"
    result = plan_scenario(request.param, out_dir=folder)
    assert result.valid
    return folder


def test_every_robot_has_a_graph_that_is_its_schedule(run):
    schedule = json.loads((run / "schedule.json").read_text())
    report = json.loads((run / "report.json").read_text())
    robots = [r["name"] for r in report["config"]["robots"]]
    assert sorted(p.stem for p in (run / "routes").glob("*.geojson")) == sorted(robots)
    for robot in robots:
        graph = json.loads((run / "routes" / f"{robot}.geojson").read_text())
        nodes, edges = check_geojson(graph)
        segments = schedule["robots"][robot]
        stops = [s for s in segments if s["kind"] == "actuate"]
        stop_nodes = [n for n in nodes if "operations" in n["properties"]]
        assert len(stop_nodes) == len(stops)
        for node, seg in zip(stop_nodes, stops):
            op = node["properties"]["operations"]["stop"]
            assert op["type"] == "stop" and op["trigger"] == "NODE"
            assert op["metadata"]["wait_for"] == pytest.approx(seg["t1"] - seg["t0"])
            meta = node["properties"]["metadata"]
            assert meta["goals"] == seg["goals"]
            assert meta["t0"] == pytest.approx(seg["t0"])
            assert math.dist(node["geometry"]["coordinates"], seg["path"][0]) < 1e-9
        # The nodes form one chain 0 -> 1 -> ... in visit order, starting where the robot starts.
        assert [n["properties"]["id"] for n in nodes] == list(range(len(nodes)))
        chain = [(e["properties"]["startid"], e["properties"]["endid"]) for e in edges]
        assert chain == [(i, i + 1) for i in range(len(nodes) - 1)]
        if segments:
            assert math.dist(nodes[0]["geometry"]["coordinates"], segments[0]["path"][0]) < 1e-9
            assert math.dist(nodes[-1]["geometry"]["coordinates"], segments[-1]["path"][-1]) < 1e-9


def test_a_robot_without_segments_has_an_empty_graph():
    graph = route_graph("idle", [])
    assert check_geojson(graph) == ([], [])


def test_consecutive_stops_at_one_stand_keep_a_valid_edge():
    here = [1.0, 2.0]
    segments = [
        {"t0": 0.0, "t1": 2.0, "kind": "actuate", "path": [here], "goals": ["wp_0_0"]},
        {"t0": 2.0, "t1": 3.0, "kind": "actuate", "path": [here], "goals": ["wp_0_1"]},
    ]
    nodes, edges = check_geojson(route_graph("r", segments))
    assert len(nodes) == 3 and len(edges) == 2  # start, two stops
    assert nodes[2]["properties"]["operations"]["stop"]["metadata"]["wait_for"] == 1.0


def test_a_run_without_a_plan_still_has_its_exports(tmp_path):
    """Every output folder holds the exports: without a schedule, empty graphs and no task."""
    from actmap import MapmConfig

    result = plan_scenario(
        SCENARIOS[1], config=MapmConfig(time_limit=1e-6), out_dir=tmp_path / "run"
    )
    assert not result.valid
    folder = result.out_dir
    tasks = json.loads((folder / "rmf" / "tasks.json").read_text())
    assert tasks["requests"] == []
    for robot in result.robots:
        graph = json.loads((folder / "routes" / f"{robot.name}.geojson").read_text())
        assert check_geojson(graph) == ([], [])


def test_the_returned_graphs_are_the_written_nodes_and_give_the_same_rmf_tasks(run, tmp_path):
    """write_route_graphs keeps only the nodes of each graph it wrote (the edges' polylines are
    dropped after writing); rmf/tasks.json made from them equals the one made afresh."""
    from actmap.nav2_route_graph import write_route_graphs
    from actmap.rmf_tasks import rmf_tasks

    schedule = json.loads((run / "schedule.json").read_text())
    robots = sorted(schedule["robots"])
    graphs = write_route_graphs(tmp_path / "routes", schedule, robots)
    for robot in robots:
        written = json.loads((tmp_path / "routes" / f"{robot}.geojson").read_text())
        assert written == json.loads((run / "routes" / f"{robot}.geojson").read_text())
        nodes = [f for f in written["features"] if f["geometry"]["type"] == "Point"]
        assert graphs[robot] == {**written, "features": nodes}
    assert rmf_tasks(schedule, robots, "f", graphs) == rmf_tasks(schedule, robots, "f")
