"""Hostile scenarios and geometry arguments: each must give a typed error naming the file, key or
argument (or a correct result), never a crash, a hang or a raw traceback.

The cases come from a hostile test of the project (issue 7): alias bombs, duplicate keys, YAML
1.1's ``1e7``, NaN starts, integers past 2^31, a resolution contradicting the ROS map's, ROS yaml
syntax errors reported as the wrong problem, pybind11's "incompatible function arguments".
"""

from __future__ import annotations

import struct
import subprocess
import sys
import zlib
from pathlib import Path

import actmap
import numpy as np
import pytest
from actmap import plan_scenario
from actmap._errors import ScenarioWarning
from actmap.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
MAPS = ROOT / "data" / "maps"

GOOD = """\
name: t
map: mutually_exclusive.png
resolution: 0.1
waypoint_spacing: 15
robots:
  - name: r1
    radius: 1.5
    start: [4.6, 4.4]
"""


def write(tmp_path: Path, text: str | bytes, name: str = "s.yaml") -> Path:
    (tmp_path / "mutually_exclusive.png").write_bytes(
        (MAPS / "mutually_exclusive.png").read_bytes()
    )
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text)
    return path


def refused(path: Path, match: str) -> str:
    """The typed error message of loading and running ``path``; it must name the file."""
    with pytest.raises(actmap.InputError, match=match) as err:
        plan_scenario(load_scenario(path))
    message = str(err.value)
    assert path.name in message, message
    assert "incompatible function arguments" not in message
    return message


# A billion laughs: nine levels of ten aliases each expand to 10^9 strings.
BOMB = (
    "a: &a ["
    + ",".join(['"lol"'] * 10)
    + "]\n"
    + "".join(
        f"{chr(98 + i)}: &{chr(98 + i)} [" + ",".join([f"*{chr(97 + i)}"] * 10) + "]\n"
        for i in range(8)
    )
)


@pytest.mark.parametrize(
    ("text", "match"),
    [
        (BOMB + GOOD, "s.yaml:1:4: .*anchors and aliases are not allowed"),
        (GOOD.replace("name: t", "name: &n t") + "other: *n\n", "anchors and aliases"),
        (GOOD.replace("start: [4.6, 4.4]", "start: &s [4.6, 4.4]"), "anchors and aliases"),
        (GOOD + "x: <<\n", "not valid YAML"),  # the merge key as a value
        (GOOD + "x: " + "[" * 10000 + "]" * 10000 + "\n", "nested more than 32 levels"),
        (GOOD + "robots: []\n", r"s.yaml:9:1: .*duplicate key 'robots'"),
        (
            GOOD.replace("    radius: 1.5\n", "    radius: 1.5\n    radius: 3\n"),
            r"s.yaml:8:5: .*duplicate key 'radius'",
        ),
        (GOOD + "# " + "x" * (1 << 20) + "\n", "1 MiB"),
        (b"name: t\nmap: \xff\xfe\n", "not UTF-8"),
        (GOOD.replace("mutually_exclusive.png", '"a\\0b.png"'), "key 'map'"),
        (GOOD.replace("mutually_exclusive.png", "x" * 5000 + ".png"), "key 'map'"),
        (GOOD.replace("[4.6, 4.4]", "[.nan, 4.4]"), r"robot 'r1'.*robots\[0\].start.*finite"),
        (GOOD.replace("[4.6, 4.4]", "[4.6, -.inf]"), r"robot 'r1'.*finite"),
        (GOOD.replace("[4.6, 4.4]", "[1e300, 4.4]"), r"robot 'r1'.*robots\[0\].start"),
        (GOOD.replace("[4.6, 4.4]", "[1e15, 4.4]"), r"robot 'r1'.*outside the"),
        (GOOD.replace("[4.6, 4.4]", "[4.6, 1" + "0" * 400 + "]"), r"robot 'r1'.*finite"),
        (GOOD.replace("radius: 1.5", "radius: 1e300"), r"robots\[0\].radius.*largest radius"),
        (GOOD.replace("radius: 1.5", "radius: 1e9"), r"robots\[0\].radius.*largest radius"),
        (GOOD.replace("radius: 1.5", "radius: 1" + "0" * 400), r"robots\[0\].radius.*finite"),
        (GOOD.replace("resolution: 0.1", "resolution: 1e-320"), r"robot 'r1'.*no pixel"),
        (
            GOOD.replace("radius: 1.5", "radius: 100"),
            r"key 'robots\[0\]'.*robot 'r1'.*not navigable for its radius.*leaves the map",
        ),
        (
            GOOD.replace("[4.6, 4.4]", "[0.2, 0.2]"),
            r"key 'robots\[0\]'.*robot 'r1'.*not navigable for its radius",
        ),
        (
            GOOD.replace("waypoint_spacing: 15", "waypoint_spacing: 2147483647"),
            # Refused against the map's size before the grid's own overflow guard sees it.
            "key 'waypoint_spacing'.*larger than the map",
        ),
        (
            GOOD.replace("waypoint_spacing: 15", "waypoint_spacing: 2147483600"),
            # Refused against the map's size before the grid's own overflow guard sees it.
            "key 'waypoint_spacing'.*larger than the map",
        ),
        (
            GOOD.replace("waypoint_spacing: 15", "waypoint_spacing: 1e12"),
            "key 'waypoint_spacing' must be at most 2147483647",
        ),
        (
            GOOD.replace("waypoint_spacing: 15", "waypoint_spacing: 1" + "0" * 400),
            "key 'waypoint_spacing' must be a finite number",
        ),
        (
            GOOD.replace("waypoint_spacing: 15", "waypoint_spacing: '15'"),
            "a number in quotes is a string",
        ),
        (GOOD.replace("name: r1", "name: " + "r" * 200), r"robots\[0\].name.*at most 128"),
        (
            GOOD.replace(
                "  - name: r1\n    radius: 1.5\n    start: [4.6, 4.4]\n",
                "  - {name: r1, radius: 1.5, start: [4.6, 4.4]}\n"
                + "".join(
                    f"  - {{name: r{i}, radius: 1, start: [4.6, 4.4]}}\n" for i in range(2, 1003)
                ),
            ),
            "at most 1000",
        ),
    ],
)
def test_hostile_scenarios_are_refused_naming_file_and_key(tmp_path, text, match):
    refused(write(tmp_path, text), match)


def test_exponent_floats_are_numbers_as_in_yaml_1_2(tmp_path):
    # YAML 1.1 (PyYAML) reads 1e7 as a string: "must be a number, got '1e7'".
    path = write(
        tmp_path,
        GOOD.replace("resolution: 0.1", "resolution: 1e-1")
        .replace("waypoint_spacing: 15", "waypoint_spacing: 1.5E+1")
        .replace("[4.6, 4.4]", "[46e-1, +4.4e0]")
        + "extra: [1e7, 1_0e1, .5e1]\n",
    )
    with pytest.warns(ScenarioWarning, match="unknown key 'extra'"):
        s = load_scenario(path)
    assert s.resolution == 0.1 and s.waypoint_spacing == 15
    assert s.robots[0].start == (4.6, 4.4)
    # Strings that merely look alike stay strings (and are refused as such where a number is due).
    refused(
        write(tmp_path, GOOD.replace("resolution: 0.1", "resolution: e5"), "e.yaml"),
        "'resolution' must be a number, got 'e5'",
    )


def test_the_billion_laughs_cost_nothing(tmp_path):
    # Refused at the first anchor: no expansion at all, so a child process with 200 MB of address
    # space is plenty (the expansion would need gigabytes and minutes).
    path = write(tmp_path, BOMB + GOOD)
    code = (
        "import resource, sys; resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30));"
        "from actmap.scenario import load_scenario, ScenarioError\n"
        "try:\n load_scenario(sys.argv[1])\nexcept ScenarioError as e:\n print(e)"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code, str(path)], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0 and "anchors and aliases" in proc.stdout, proc.stderr


def test_spacing_that_used_to_segfault_is_exit_2_on_the_command_line(tmp_path):
    path = write(tmp_path, GOOD.replace("waypoint_spacing: 15", "waypoint_spacing: 2147483647"))
    proc = subprocess.run(
        [sys.executable, "-m", "actmap", "run", path.name, "--quiet", "--out", "o"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=300,
    )
    assert proc.returncode == 2, proc.stderr
    assert "waypoint_spacing" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "o").exists()


def test_a_resolution_contradicting_the_ros_map_is_refused(tmp_path):
    (tmp_path / "depot.yaml").write_bytes((MAPS / "depot.yaml").read_bytes())
    (tmp_path / "depot.pgm").write_bytes((MAPS / "depot.pgm").read_bytes())
    base = (
        "name: d\nmap: depot.yaml\nwaypoint_spacing: 14\nrobots:\n  - name: r1\n"
        "    radius: 0.15\n    start: [1.025, 14.325]\n"
    )
    for text in (base, base.replace("map:", "resolution: 0.05\nmap:")):
        result = plan_scenario(load_scenario(write(tmp_path, text, "ok.yaml")))
        assert result.occupancy.resolution == 0.05 and result.robots[0].radius == 3
    # 0.1 would silently halve the radius in pixels and move the start.
    message = refused(
        write(tmp_path, base.replace("map:", "resolution: 0.1\nmap:"), "bad.yaml"),
        "key 'resolution' is 0.1 m/px but the map",
    )
    assert "0.05" in message


@pytest.mark.parametrize(
    ("text", "match"),
    [
        # yaml-cpp, as map_server, reports an unclosed collection where the input runs out.
        ("image: [unclosed\n", r"m.yaml:2: not valid YAML"),
        ("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0\n", r"m.yaml:4: not valid YAML"),
        ("image: *alias\nresolution: 0.1\n", "m.yaml:1.*anchor"),
    ],
)
def test_ros_yaml_syntax_errors_name_their_line(tmp_path, text, match):
    # The scenario names the map; the map's own error names its file, line and key.
    (tmp_path / "m.yaml").write_text(text)
    path = write(
        tmp_path, GOOD.replace("mutually_exclusive.png", "m.yaml").replace("resolution: 0.1\n", "")
    )
    message = refused(path, match)
    assert "key 'map'" in message and "missing required key" not in message


def test_plan_scenario_arguments_of_the_wrong_type_name_the_argument(tmp_path):
    path = write(tmp_path, GOOD)
    for kwargs, name in [
        ({"strategy": 1}, "strategy"),
        ({"costs": ["am"]}, "costs"),
        ({"config": "lb"}, "config"),
        ({"centralized": "yes"}, "centralized"),
        ({"improve": 0}, "improve"),
        ({"time_limit": "10"}, "time_limit"),
        ({"progress": 3}, "progress"),
        ({"out_dir": 5}, "out_dir"),
        ({"force": 1}, "force"),
        ({"config": actmap.MapmConfig(strategy=None)}, "config.strategy"),
        ({"config": actmap.MapmConfig(max_expansions=2.7)}, "config.max_expansions"),
    ]:
        with pytest.raises(actmap.InputError, match=name):
            plan_scenario(path, **kwargs)
    for scenario in (5, None, [path]):
        with pytest.raises(actmap.InputError, match="scenario"):
            plan_scenario(scenario)


OCC = np.zeros((20, 30), dtype=bool)
BIG = 2**40


def _am():
    return actmap.actuation_map(OCC, 2, (10, 10))


@pytest.mark.parametrize(
    ("call", "error", "match"),
    [
        (lambda: actmap.actuation_map(OCC, BIG, (10, 10)), actmap.RobotError, "radius"),
        (lambda: actmap.actuation_map(OCC, -BIG, (10, 10)), actmap.RobotError, "radius"),
        (lambda: actmap.actuation_map(OCC, 2, (BIG, 1)), actmap.RobotError, "start row"),
        (lambda: actmap.actuation_map(OCC, 2, (1, -BIG)), actmap.RobotError, "start column"),
        (
            lambda: actmap.actuation_map(OCC, 2, (10, 10), actuation_radius=BIG),
            actmap.RobotError,
            "actuation radius",
        ),
        (
            lambda: actmap.actuation_map(OCC, 2, (10, 10), connectivity=BIG),
            actmap.RobotError,
            "connectivity",
        ),
        (lambda: actmap.actuation_map(OCC, "2", (10, 10)), actmap.RobotError, "radius"),
        (lambda: actmap.actuation_map(OCC, 2.5, (10, 10)), actmap.RobotError, "radius"),
        (lambda: actmap.actuation_map(OCC, 2, 10), actmap.RobotError, "start"),
        (lambda: actmap.actuation_map(OCC, 2, (10, 10), name=7), actmap.RobotError, "name"),
        (lambda: actmap.actuation_map("map", 2, (10, 10)), actmap.MapError, "numpy"),
        (lambda: actmap.actuation_maps(OCC, 5), actmap.RobotError, "robots"),
        (lambda: actmap.actuation_maps(OCC, [("a", BIG, (1, 1))]), actmap.RobotError, "radius"),
        (
            lambda: actmap.actuation_maps(OCC, [{"radius": 2, "start": (1, 1), "colour": 3}]),
            actmap.RobotError,
            "robots\\[0\\]",
        ),
        (lambda: actmap.waypoint_grid(OCC, [_am()], 2147483647), actmap.GridError, "spacing"),
        (lambda: actmap.waypoint_grid(OCC, [_am()], 2147483600), actmap.GridError, "spacing"),
        (lambda: actmap.waypoint_grid(OCC, [_am()], 10**12), actmap.GridError, "spacing"),
        (lambda: actmap.waypoint_grid(OCC, [_am()], "10"), actmap.GridError, "spacing"),
        (lambda: actmap.waypoint_grid(OCC, 5, 10), actmap.GridError, "maps"),
        (lambda: actmap.waypoint_grid(OCC, [_am(), "x"], 10), actmap.GridError, "ActuationMap"),
        (lambda: actmap.waypoint_grid(OCC, [_am()], 10, names=[1]), actmap.GridError, "names"),
        (lambda: actmap.waypoint_grid(OCC, [_am()], 10, names="a"), actmap.GridError, "names"),
        (lambda: actmap.load_map(5), actmap.MapError, "path"),
        (lambda: actmap.load_map(None), actmap.MapError, "path"),
        (lambda: actmap.load_map(b"x.png"), actmap.MapError, "path"),
        (
            lambda: actmap.load_map(MAPS / "lab.png", resolution="0.1"),
            actmap.MapError,
            "lab.png: resolution",
        ),
        (
            lambda: actmap.load_map(MAPS / "lab.png", resolution=float("nan")),
            actmap.MapError,
            "lab.png: resolution",
        ),
        (
            lambda: actmap.load_map(MAPS / "lab.png", threshold=[0.5]),
            actmap.MapError,
            "lab.png: threshold",
        ),
        (
            lambda: actmap.load_map(MAPS / "lab.png", resolution=10**400),
            actmap.MapError,
            "resolution",
        ),
        (lambda: actmap.OccupancyMap.from_array(OCC, "x"), actmap.MapError, "resolution"),
        (lambda: actmap.OccupancyMap.from_array(OCC, 1.0, (1,)), actmap.MapError, "origin"),
        (
            lambda: actmap.OccupancyMap.from_array(OCC).world_to_pixel(float("nan"), 0),
            actmap.MapError,
            "no pixel",
        ),
        (lambda: actmap.OccupancyMap.from_array(OCC).world_to_pixel("1", 0), actmap.MapError, "x"),
        (
            lambda: actmap.OccupancyMap.from_array(OCC).pixel_to_world(2**70, 0),
            actmap.MapError,
            "row",
        ),
        (
            lambda: actmap.waypoint_grid(OCC, [_am()], 10).waypoint_name(BIG),
            actmap.GridError,
            "cell id",
        ),
        (
            lambda: actmap.waypoint_grid(OCC, [_am()], 10).cell_bounds("a"),
            actmap.GridError,
            "cell id",
        ),
        (
            lambda: actmap.waypoint_grid(OCC, [_am()], 10).cell_of_pixel(0, BIG),
            actmap.GridError,
            "pixel column",
        ),
    ],
)
def test_geometry_arguments_out_of_range_or_of_the_wrong_type(call, error, match):
    with pytest.raises(error, match=match) as err:
        call()
    assert "incompatible function arguments" not in str(err.value)


def test_the_largest_accepted_spacing_gives_the_one_cell_answer():
    am = _am()
    one = actmap.waypoint_grid(OCC, [am], 2**31 - 1 - OCC.size)
    assert (one.cell_rows, one.cell_cols) == (1, 1)
    assert np.asarray(one.goals).tolist() == [0]
    same = actmap.waypoint_grid(OCC, [am], 30)  # the map's larger side: the same single cell
    assert np.asarray(same.goal_pixels).tolist() == np.asarray(one.goal_pixels).tolist()
    assert np.asarray(one.robots[0].estimated_cost).tolist() == [1]


@pytest.mark.parametrize(
    ("suffix", "match"),
    [
        # The loader reads .pnm as an image: without a resolution it would silently get 1 m/px.
        (".pnm", "key 'resolution' is missing: it is required for image maps"),
        # A format the loader does not read is refused when the scenario is read, not later.
        (".jpg", r"key 'map':.*unknown map format '\.jpg'"),
    ],
)
def test_map_kind_comes_from_the_loaders_one_list(tmp_path, suffix, match):
    (tmp_path / f"m{suffix}").write_bytes((MAPS / "mutually_exclusive.png").read_bytes())
    path = write(
        tmp_path,
        GOOD.replace("mutually_exclusive.png", f"m{suffix}").replace("resolution: 0.1\n", ""),
    )
    with pytest.raises(actmap.InputError, match=match):
        load_scenario(path)


# ---- issue 27: maps that hung or exhausted memory, values that were silently wrong -----------


def _png_header_only(path: Path, width: int, height: int) -> Path:
    """A PNG whose header declares width x height px and whose data is a few bytes: a decoder
    would allocate the whole image before finding out (a 466 KB PNG can declare 400 Mpx)."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        crc = zlib.crc32(kind + data) & 0xFFFFFFFF
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)

    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    path.write_bytes(
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(b"\x00" * 64))
        + chunk(b"IEND", b"")
    )
    return path


@pytest.mark.parametrize("kind", ["png", "pgm", "bmp"])
def test_an_image_too_large_to_decode_is_refused_by_its_header(tmp_path, kind):
    path = tmp_path / f"huge.{kind}"
    if kind == "png":
        _png_header_only(path, 20_000, 20_000)
    elif kind == "pgm":
        path.write_bytes(b"P5\n# a comment\n20000 20000\n255\n" + b"\x00" * 64)
    else:
        info = struct.pack("<IiiHHIIiiII", 40, 20_000, -20_000, 1, 8, 0, 0, 0, 0, 0, 0)
        path.write_bytes(b"BM" + struct.pack("<IHHI", 54 + 64, 0, 0, 54) + info + b"\x00" * 64)
    with pytest.raises(actmap.MapError, match="20000 x 20000 px is larger than the limit"):
        actmap.load_map(path)


def test_the_pixel_limit_can_be_lowered_and_raised(tmp_path, monkeypatch):
    path = write(tmp_path, GOOD)
    image = tmp_path / "mutually_exclusive.png"
    with pytest.raises(actmap.MapError, match="larger than the limit of 1000 pixels"):
        actmap.load_map(image, max_pixels=1000)
    monkeypatch.setenv("ACTMAP_MAX_MAP_PIXELS", "1000")
    with pytest.raises(actmap.MapError, match="ACTMAP_MAX_MAP_PIXELS"):
        actmap.load_map(image)
    assert actmap.load_map(image, max_pixels=0).occupied.shape == (220, 459)  # 0: no limit
    proc = subprocess.run(
        [sys.executable, "-m", "actmap", "run", path.name, "--quiet", "--out", "o"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=300,
    )
    assert proc.returncode == 2, proc.stderr
    assert "larger than the limit" in proc.stderr and "Traceback" not in proc.stderr
    proc = subprocess.run(
        [sys.executable, "-m", "actmap", "actuation", path.name, "--out", "a"]
        + ["--max-map-pixels", "200000"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr  # the option overrides the environment
    monkeypatch.setenv("ACTMAP_MAX_MAP_PIXELS", "lots")
    with pytest.raises(actmap.MapError, match="ACTMAP_MAX_MAP_PIXELS='lots'"):
        actmap.load_map(image)


_LOAD_IN_A_CHILD = """import sys, actmap
try:
    actmap.load_map(sys.argv[1])
except actmap.MapError as e:
    print(e)
"""


@pytest.mark.parametrize("which", ["image", "yaml", "yaml's image"])
def test_a_fifo_map_is_refused_instead_of_blocking(tmp_path, which):
    import os

    fifo = tmp_path / ("map.yaml" if which == "yaml" else "map.pgm")
    os.mkfifo(fifo)
    target = fifo
    if which == "yaml's image":
        target = tmp_path / "ros.yaml"
        target.write_text("image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    # In a child: before the fix the open blocked forever.
    proc = subprocess.run(
        [sys.executable, "-c", _LOAD_IN_A_CHILD, str(target)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    assert "not a regular file" in proc.stdout


def test_a_waypoint_spacing_larger_than_the_map_is_refused(tmp_path):
    # It gave a valid run of one unreachable waypoint and 0 goals, without a word.
    path = write(tmp_path, GOOD.replace("waypoint_spacing: 15", "waypoint_spacing: 5000"))
    message = refused(path, "key 'waypoint_spacing' is 5000 px, larger than the map")
    assert "459 x 220 px" in message


@pytest.mark.parametrize("start", [{5: 0, 6: 0}, {5, 6}])
def test_a_start_that_is_not_an_ordered_pair_is_refused(start):
    # Unpacked, a dict gave its keys (5, 6) and a set its hash order: taken as a start.
    with pytest.raises(actmap.RobotError, match="start must be a \\(row, col\\) pair"):
        actmap.actuation_map(OCC, 2, start)
