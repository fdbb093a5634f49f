"""Scenario files: the pinned format, unit conversions, and clear errors before any work."""

from __future__ import annotations

from pathlib import Path

import pytest
from actmap import InputError
from actmap.scenario import ScenarioError, load_scenario, metres_to_pixels

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"


def write(tmp_path: Path, text: str, name: str = "s.yaml") -> Path:
    (tmp_path / "map.png").write_bytes((ROOT / "data" / "maps" / "longCorridor.png").read_bytes())
    path = tmp_path / name
    path.write_text(text)
    return path


GOOD = """\
name: t
map: map.png
resolution: 0.1
waypoint_spacing: 10
robots:
  - name: r1
    radius: 0.6
    start: [10.0, 15.0]
"""


def test_metres_become_pixels_by_rounding():
    assert 0.6 / 0.1 == pytest.approx(6) and 0.6 / 0.1 < 6
    assert metres_to_pixels(0.6, 0.1) == 6
    assert metres_to_pixels(2.5, 0.1) == 25
    assert metres_to_pixels(0.04, 0.1) == 0
    assert metres_to_pixels(0.05, 0.1) == 1


def test_pinned_format_reads_with_defaults(tmp_path):
    s = load_scenario(write(tmp_path, GOOD))
    assert s.name == "t" and s.waypoint_spacing == 10 and s.resolution == 0.1
    assert s.map_path == (tmp_path / "map.png").resolve()
    (r,) = s.robots
    assert (r.name, r.radius, r.actuation_radius, r.start) == ("r1", 0.6, 0.6, (10.0, 15.0))


@pytest.mark.parametrize("name", sorted(p.name for p in SCENARIOS.glob("*.yaml")))
def test_shipped_scenarios_load(name):
    s = load_scenario(SCENARIOS / name)
    assert s.name == name.removesuffix(".yaml")
    assert s.robots and s.waypoint_spacing > 0
    if name.split("-")[0] in ("corridor", "extremities", "mutex", "lab"):
        assert s.waypoint_spacing in (10, 15)  # the paper's densities H and L
    else:  # the real-map scenarios: every start on a free pixel of its map
        assert len(s.robot_pixels(s.load_map())) == len(s.robots)


def test_the_paper_scenarios_are_all_shipped():
    names = {p.stem for p in SCENARIOS.glob("*.yaml")}
    for problem in ("corridor", "extremities", "mutex", "lab"):
        assert {f"{problem}-high", f"{problem}-low"} <= names


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (GOOD.replace("map: map.png\n", ""), "key 'map' is missing"),
        (GOOD.replace("waypoint_spacing: 10\n", ""), "key 'waypoint_spacing' is missing"),
        (GOOD.replace("map: map.png", "map: nowhere.png"), "does not exist"),
        (GOOD.replace("resolution: 0.1\n", ""), "key 'resolution' is missing"),
        (GOOD.replace("resolution: 0.1", "resolution: -1"), "'resolution' must be > 0"),
        (GOOD.replace("waypoint_spacing: 10", "waypoint_spacing: 0"), "waypoint_spacing"),
        (GOOD.replace("waypoint_spacing: 10", "waypoint_spacing: 2.5"), "integer"),
        (GOOD.replace("    radius: 0.6\n", ""), "robots\\[0\\].radius' is missing"),
        (GOOD.replace("radius: 0.6", "radius: big"), "robots\\[0\\].radius' must be a number"),
        (GOOD.replace("[10.0, 15.0]", "[10.0]"), "robots\\[0\\].start"),
        (GOOD.replace("name: r1", "name: 1r"), "start with a letter"),
        (GOOD + "  - name: R1\n    radius: 1\n    start: [1, 1]\n", "duplicate robot name"),
        (GOOD.replace("robots:\n", "robots: []\n").split("  - name")[0], "non-empty list"),
        ("[1, 2", "not valid YAML"),
        ("- a\n- b\n", "expected a mapping"),
    ],
)
def test_scenario_errors_name_the_key(tmp_path, text, message):
    path = write(tmp_path, text)
    with pytest.raises(ScenarioError, match=message) as err:
        load_scenario(path)
    assert str(path) in str(err.value)
    assert isinstance(err.value, (InputError, ValueError))


def test_missing_scenario_file(tmp_path):
    with pytest.raises(ScenarioError, match="does not exist"):
        load_scenario(tmp_path / "none.yaml")
