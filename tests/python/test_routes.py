"""routes/<robot>.yaml: the Nav2 panel's waypoint format, read back by the example script."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import actmap
import numpy as np
import pytest
import yaml
from actmap.routes import Route, Stop, route_poses, route_yaml
from conftest import DATA, REPO

EXAMPLE = REPO / "examples" / "nav2" / "follow_routes.py"


def _example():
    spec = importlib.util.spec_from_file_location("follow_routes", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_format_is_the_nav2_panels(tmp_path: Path) -> None:
    occ = actmap.OccupancyMap.from_array(np.zeros((10, 10), dtype=bool), 0.5, (1.0, 2.0))
    route = Route("r", (9, 0), (Stop((9, 4), ("wp_0_0",)), Stop((5, 4), ("wp_0_1",)),
                                Stop((5, 4), ("wp_0_2",))))
    text = route_yaml(route_poses(route, occ))
    data = yaml.safe_load(text)
    assert list(data) == ["waypoints"]
    assert list(data["waypoints"]) == ["waypoint0", "waypoint1", "waypoint2", "waypoint3"]
    first = data["waypoints"]["waypoint0"]
    assert set(first) == {"pose", "orientation"}
    assert first["pose"] == [1.25, 2.25, 0.0]  # the start pixel's centre, z = 0
    # waypoint0 faces +x (towards waypoint1), waypoint1 faces +y (up the image), the last two
    # (the same spot) keep that heading; [w, x, y, z] with w first.
    yaws = [2 * math.atan2(p["orientation"][3], p["orientation"][0])
            for p in data["waypoints"].values()]
    assert yaws == pytest.approx([0.0, math.pi / 2, math.pi / 2, math.pi / 2])
    assert all(p["orientation"][1:3] == [0.0, 0.0] for p in data["waypoints"].values())
    # The example script reads it back without ROS.
    path = tmp_path / "routes" / "r.yaml"
    path.parent.mkdir()
    path.write_text(text)
    example = _example()
    routes = example.read_routes(tmp_path)
    assert list(routes) == ["r"]
    assert routes["r"][1][:3] == (3.25, 2.25, 0.0)
    fields = example.pose_fields(routes["r"][1])
    assert fields["frame_id"] == "map"
    assert fields["orientation"] == pytest.approx((0, 0, math.sin(math.pi / 4),
                                                   math.cos(math.pi / 4)))


def test_example_refuses_a_malformed_file(tmp_path: Path) -> None:
    (tmp_path / "bad.yaml").write_text("waypoints:\n  waypoint0: {pose: [1, 2]}\n")
    with pytest.raises(ValueError, match="waypoint0"):
        _example().read_route(tmp_path / "bad.yaml")


def test_example_imports_no_ros() -> None:
    import sys

    _example()
    assert not {"rclpy", "geometry_msgs", "nav2_simple_commander"} & set(sys.modules)


def test_stands_are_navigable_and_reach_their_goals(tmp_path: Path) -> None:
    scenario = actmap.load_scenario(DATA / "scenarios" / "lab-high.yaml")
    result = actmap.plan_scenario(scenario)
    for route, amap, robot in zip(result.routes, result.maps, result.robots):
        nav = np.asarray(amap.navigable)
        for stop in route.stops:
            assert nav[stop.pixel]
            for g in stop.goals:
                gr, gc = result.report["waypoints"][result.grid.waypoint_name(g)]
                r, c = stop.pixel
                assert (gr - r) ** 2 + (gc - c) ** 2 <= robot.actuation_radius ** 2
