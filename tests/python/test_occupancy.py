"""Contract tests of actmap.load_map / OccupancyMap."""

from __future__ import annotations

import shutil
from pathlib import Path

import actmap
import numpy as np
import pytest
from conftest import DATA, read_pgm, write_pgm, write_png
from hypothesis import given
from hypothesis import strategies as st

GREYS = np.array([[0, 100, 127, 128], [200, 254, 255, 60]], dtype=np.uint8)
# p = (255 - g) / 255 > 0.5  <=>  g < 127.5
EXPECTED = GREYS < 127.5


def test_paper_map_contract(paper_maps: dict) -> None:
    m = paper_maps["longCorridor"]
    assert isinstance(m, actmap.OccupancyMap)
    assert m.occupied.dtype == np.bool_ and m.occupied.ndim == 2
    assert m.shape == (200, 500) == m.occupied.shape
    assert m.resolution == pytest.approx(0.1)
    assert m.origin == (0.0, 0.0)
    assert m.source.endswith("longCorridor.png")
    assert 0 < m.occupied.sum() < m.occupied.size
    assert not m.occupied.flags.writeable


def test_default_resolution_and_threshold(tmp_path: Path) -> None:
    m = actmap.load_map(write_png(tmp_path / "g.png", GREYS))
    assert m.resolution == 1.0
    np.testing.assert_array_equal(m.occupied, EXPECTED)
    # A stricter threshold: obstacle only where p > 0.9, i.e. grey < 25.5.
    strict = actmap.load_map(tmp_path / "g.png", threshold=0.9)
    np.testing.assert_array_equal(strict.occupied, GREYS < 25.5)


@pytest.mark.parametrize(
    "kind",
    ["grey", "grey16", "grey_alpha", "rgb", "rgba", "rgba16", "pgm"],
)
def test_image_kinds(tmp_path: Path, kind: str) -> None:
    alpha = np.where(np.arange(GREYS.size).reshape(GREYS.shape) % 2 == 0, 255, 0).astype(np.uint8)
    if kind == "grey":
        path = write_png(tmp_path / "a.png", GREYS)
    elif kind == "grey16":
        path = write_png(tmp_path / "a.png", GREYS.astype(np.uint16) * 257)
    elif kind == "grey_alpha":
        path = write_png(tmp_path / "a.png", np.dstack([GREYS, alpha]))
    elif kind == "rgb":
        path = write_png(tmp_path / "a.png", np.dstack([GREYS, GREYS, GREYS]))
    elif kind == "rgba":
        path = write_png(tmp_path / "a.png", np.dstack([GREYS, GREYS, GREYS, alpha]))
    elif kind == "rgba16":
        g16 = GREYS.astype(np.uint16) * 257
        path = write_png(
            tmp_path / "a.png", np.dstack([g16, g16, g16, alpha.astype(np.uint16) * 257])
        )
    else:
        path = write_pgm(tmp_path / "a.pgm", GREYS)
    m = actmap.load_map(path)
    # Alpha is ignored for plain images; 16-bit scales by 65535.
    np.testing.assert_array_equal(m.occupied, EXPECTED)


def test_rgb_uses_the_channel_mean(tmp_path: Path) -> None:
    # Means: (255 + 0 + 0) / 3 = 85 -> p = 0.667 obstacle; (255 + 255 + 0) / 3 = 170 -> free.
    rgb = np.array([[[255, 0, 0], [255, 255, 0], [0, 0, 255], [0, 255, 255]]], dtype=np.uint8)
    m = actmap.load_map(write_png(tmp_path / "c.png", rgb))
    np.testing.assert_array_equal(m.occupied, [[True, False, True, False]])


def _count_ros(grey: np.ndarray, occ: float, free: float, negate: bool = False) -> int:
    g = grey.astype(np.float64)
    p = g / 255 if negate else (255 - g) / 255
    return int(np.count_nonzero(~(p < free)))  # occupied or unknown


def test_ros_turtlebot3_trinary() -> None:
    m = actmap.load_map(DATA / "maps" / "turtlebot3_world.yaml")
    grey = read_pgm(DATA / "maps" / "turtlebot3_world.pgm")
    assert m.shape == grey.shape
    assert m.resolution == pytest.approx(0.05)
    assert m.origin == (-10.0, -10.0)
    assert int(m.occupied.sum()) == _count_ros(grey, 0.65, 0.196)
    # Unknown (205) counts as obstacle, free (254) not.
    np.testing.assert_array_equal(m.occupied, grey != 254)


def test_ros_depot_thresholds() -> None:
    m = actmap.load_map(DATA / "maps" / "depot.yaml")
    grey = read_pgm(DATA / "maps" / "depot.pgm")
    assert m.shape == (307, 604)
    # free_thresh 0.25 makes grey 205 (p = 0.196) free.
    np.testing.assert_array_equal(m.occupied, grey == 0)
    assert int(m.occupied.sum()) == _count_ros(grey, 0.65, 0.25)


def test_ros_world_pixel_convention() -> None:
    m = actmap.load_map(DATA / "maps" / "turtlebot3_world.yaml")
    # The lower-left pixel holds the origin; its centre is half a pixel in.
    assert m.world_to_pixel(-10.0, -10.0) == (383, 0)
    assert m.pixel_to_world(383, 0) == pytest.approx((-9.975, -9.975))
    assert m.world_to_pixel(-10.0 + 0.05 * 384 - 1e-9, -10.0 + 0.05 * 384 - 1e-9) == (0, 383)


def _yaml(tmp_path: Path, body: str, name: str = "m.yaml") -> Path:
    path = tmp_path / name
    path.write_text(body)
    return path


def test_ros_negate_and_relative_subdir(tmp_path: Path) -> None:
    (tmp_path / "img").mkdir()
    write_pgm(tmp_path / "img" / "m.pgm", GREYS)
    path = _yaml(
        tmp_path,
        "image: img/m.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 1\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
    )
    m = actmap.load_map(path)
    p = GREYS / 255.0
    np.testing.assert_array_equal(m.occupied, ~(p < 0.196))
    assert m.origin == (1.0, 2.0) and m.resolution == 0.5


def test_ros_scale_mode_alpha_unknown(tmp_path: Path) -> None:
    grey = np.array([[0, 128, 128, 255]], dtype=np.uint8)
    alpha = np.array([[255, 255, 100, 100]], dtype=np.uint8)
    write_png(tmp_path / "s.png", np.dstack([grey, grey, grey, alpha]))
    body = "image: s.png\nresolution: 1\norigin: [0, 0, 0]\nmode: {}\n"
    scale = actmap.load_map(_yaml(tmp_path, body.format("scale"), "s.yaml"))
    # 0: occupied; 128 opaque: between thresholds, known -> free; 128 translucent: unknown;
    # 255 translucent: p = 0 < free_thresh -> free.
    np.testing.assert_array_equal(scale.occupied, [[True, False, True, False]])
    trinary = actmap.load_map(_yaml(tmp_path, body.format("trinary"), "t.yaml"))
    np.testing.assert_array_equal(trinary.occupied, [[True, True, True, False]])


def test_ros_raw_mode(tmp_path: Path) -> None:
    grey = np.array([[0, 50, 65, 66, 100, 101, 255]], dtype=np.uint8)
    write_pgm(tmp_path / "r.pgm", grey)
    m = actmap.load_map(
        _yaml(tmp_path, "image: r.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: raw\n")
    )
    # Raw values are percent occupancy: > 65 (occupied_thresh 0.65) or > 100 (unknown).
    np.testing.assert_array_equal(m.occupied, [[False, False, False, True, True, True, True]])


def test_moving_ai_room() -> None:
    path = DATA / "maps" / "room-64-64-8.map"
    m = actmap.load_map(path)
    lines = path.read_text().splitlines()
    assert lines[:4] == ["type octile", "height 64", "width 64", "map"]
    expected = np.array([[ch in "@OTW" for ch in line] for line in lines[4:68]])
    np.testing.assert_array_equal(m.occupied, expected)
    assert m.resolution == 1.0 and m.origin == (0.0, 0.0)
    assert actmap.load_map(path, resolution=0.25).resolution == 0.25


def test_moving_ai_maze_shape() -> None:
    m = actmap.load_map(DATA / "maps" / "maze-128-128-10.map")
    assert m.shape == (128, 128)
    assert 0 < m.occupied.mean() < 1


def test_from_array() -> None:
    a = np.zeros((3, 5), dtype=bool)
    a[1, 2] = True
    m = actmap.OccupancyMap.from_array(a, resolution=0.2, origin=(1.0, -1.0))
    np.testing.assert_array_equal(m.occupied, a)
    assert m.shape == (3, 5) and m.resolution == 0.2 and m.origin == (1.0, -1.0)
    assert m.source == "array"
    # The map holds its own copy.
    a[0, 0] = True
    assert not m.occupied[0, 0]
    # Non-contiguous input is accepted.
    t = actmap.OccupancyMap.from_array(np.ascontiguousarray(a.T).T)
    np.testing.assert_array_equal(t.occupied, a)


@given(
    rows=st.integers(1, 50),
    cols=st.integers(1, 50),
    res=st.sampled_from([0.05, 0.1, 0.25, 1.0, 3.0]),
    ox=st.floats(-100, 100),
    oy=st.floats(-100, 100),
    data=st.data(),
)
def test_world_pixel_round_trip(
    rows: int, cols: int, res: float, ox: float, oy: float, data: st.DataObject
) -> None:
    m = actmap.OccupancyMap.from_array(
        np.zeros((rows, cols), bool), resolution=res, origin=(ox, oy)
    )
    row = data.draw(st.integers(0, rows - 1))
    col = data.draw(st.integers(0, cols - 1))
    x, y = m.pixel_to_world(row, col)
    assert m.world_to_pixel(x, y) == (row, col)
    # Any point of the pixel's square maps back to it (pinned floor rule).
    fx = data.draw(st.floats(0.01, 0.99))
    fy = data.draw(st.floats(0.01, 0.99))
    px = ox + (col + fx) * res
    py = oy + (rows - 1 - row + fy) * res
    assert m.world_to_pixel(px, py) == (row, col)


# ---- errors -------------------------------------------------------------------------------


def _raises(exc: type[Exception], *parts: str):
    class _Ctx:
        def __enter__(self) -> None:
            self.cm = pytest.raises(exc)
            self.info = self.cm.__enter__()

        def __exit__(self, *args: object) -> bool:
            handled = self.cm.__exit__(*args)
            message = str(self.info.value)
            for part in parts:
                assert part in message, f"{message!r} does not mention {part!r}"
            return bool(handled)

    return _Ctx()


def test_errors_are_value_errors() -> None:
    assert issubclass(actmap.MapError, ValueError)
    assert issubclass(actmap.RobotError, ValueError)
    assert issubclass(actmap.GridError, ValueError)


def test_missing_file(tmp_path: Path) -> None:
    with _raises(actmap.MapError, "nope.png", "no such"):
        actmap.load_map(tmp_path / "nope.png")


def test_unknown_extension(tmp_path: Path) -> None:
    (tmp_path / "m.gif").write_bytes(b"GIF89a")
    with _raises(actmap.MapError, "m.gif", "unknown map format"):
        actmap.load_map(tmp_path / "m.gif")


def test_empty_and_corrupt_images(tmp_path: Path) -> None:
    (tmp_path / "e.png").write_bytes(b"")
    with _raises(actmap.MapError, "e.png", "empty"):
        actmap.load_map(tmp_path / "e.png")
    (tmp_path / "c.png").write_bytes(b"\x89PNG\r\n\x1a\nnot really")
    with _raises(actmap.MapError, "c.png", "cannot decode"):
        actmap.load_map(tmp_path / "c.png")
    with _raises(actmap.MapError, "is a directory"):
        (tmp_path / "d.png").mkdir()
        actmap.load_map(tmp_path / "d.png")


@pytest.mark.parametrize(
    ("body", "parts"),
    [
        ("image: m.pgm\nresolution: fast\norigin: [0, 0, 0]\n", ("m.yaml:2", "resolution")),
        ("image: m.pgm\nresolution: 1\norigin: 0\n", ("m.yaml:3", "origin", "flow list")),
        ("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 2\n", ("m.yaml:4", "negate")),
        ("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: fuzzy\n", ("m.yaml:4", "mode")),
        ("image: m.pgm\norigin: [0, 0, 0]\n", ("m.yaml", "missing required key 'resolution'")),
        ("image: m.pgm\nresolution: 1\norigin: [0, 0, 0, 1]\n", ("m.yaml:3", "3 numbers")),
        ("image: m.pgm\nresolution: 1\norigin: [0, 0, 0\n", ("m.yaml:", "not valid YAML")),
        ("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n", ("m.yaml:2", "> 0")),
        ("image: other.pgm\nresolution: 1\norigin: [0, 0, 0]\n", ("m.yaml", "other.pgm")),
        ("image: m.pgm\n  resolution: 1\n", ("m.yaml:2", "not valid YAML")),
        ("- image: m.pgm\n", ("m.yaml:1", "key: value")),
        ("image: m.pgm\nresolution: 1\nresolution: 2\n", ("m.yaml:3", "twice")),
        (
            "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n",
            ("m.yaml:4", "occupied_thresh"),
        ),
    ],
)
def test_malformed_yaml(tmp_path: Path, body: str, parts: tuple[str, ...]) -> None:
    write_pgm(tmp_path / "m.pgm", GREYS)
    with _raises(actmap.MapError, *parts):
        actmap.load_map(_yaml(tmp_path, body))


@pytest.mark.parametrize(
    ("body", "parts"),
    [
        ("type octile\nheight 2\nwidth 2\nmap\n..\n.?\n", ("m.map:6", "'?'")),
        ("type octile\nheight 2\nwidth 2\nmap\n..\n", ("m.map:6", "end of file")),
        ("type octile\nheight 1\nwidth 2\nmap\n...\n", ("m.map:5", "3 cells, expected 2")),
        ("type grid\nheight 1\nwidth 2\nmap\n..\n", ("m.map:1", "type octile")),
        ("type octile\nwidth 2\nheight 1\nmap\n..\n", ("m.map:2", "height")),
        ("type octile\nheight 1\nwidth 2\nmap\n..\n..\n", ("m.map:6", "after")),
    ],
)
def test_malformed_moving_ai(tmp_path: Path, body: str, parts: tuple[str, ...]) -> None:
    path = tmp_path / "m.map"
    path.write_text(body)
    with _raises(actmap.MapError, *parts):
        actmap.load_map(path)


def test_bad_arguments(tmp_path: Path) -> None:
    path = write_png(tmp_path / "g.png", GREYS)
    with _raises(actmap.MapError, "resolution"):
        actmap.load_map(path, resolution=0.0)
    with _raises(actmap.MapError, "threshold"):
        actmap.load_map(path, threshold=1.5)
    shutil.copy(DATA / "maps" / "room-64-64-8.map", tmp_path / "r.map")
    with _raises(actmap.MapError, "threshold"):
        actmap.load_map(tmp_path / "r.map", threshold=0.5)


@pytest.mark.parametrize(
    ("array", "part"),
    [
        (np.zeros((3, 3), dtype=np.uint8), "dtype bool"),
        (np.zeros((3, 3, 1), dtype=bool), "2-D"),
        (np.zeros((0, 3), dtype=bool), "empty"),
        ([[True, False]], "numpy"),
    ],
)
def test_from_array_rejects(array: object, part: str) -> None:
    with _raises(actmap.MapError, part):
        actmap.OccupancyMap.from_array(array)


def test_shipped_maps_exist() -> None:
    for name in ["longCorridor", "extremities", "mutually_exclusive"]:
        assert (DATA / "maps" / f"{name}.png").is_file()


def test_ros_yaml_as_map_server_reads_it(tmp_path: Path) -> None:
    """Block lists (as PyYAML writes them), any yaw, unknown keys ignored with a warning."""
    write_pgm(tmp_path / "m.pgm", GREYS)
    body = "image: m.pgm\nresolution: 0.5\norigin:\n- 1.0\n- 2.0\n- 0.5\nmap_id: x\n"
    with pytest.warns(UserWarning, match=r"m\.yaml:7.*unknown key 'map_id'"):
        m = actmap.load_map(_yaml(tmp_path, body))
    assert m.origin == (1.0, 2.0)
    assert m.yaw == 0.5
    rows = m.shape[0]
    x, y = m.pixel_to_world(rows - 1, 0)  # the lower-left pixel: 0.25 m from the corner
    c, s = np.cos(0.5), np.sin(0.5)
    assert (x, y) == pytest.approx((1.0 + 0.25 * (c - s), 2.0 + 0.25 * (s + c)), abs=1e-12)
    pixels = np.array([[0, 0], [rows - 1, 0], [1, 2]])
    world = m.pixels_to_world(pixels)
    assert world[1] == pytest.approx((x, y), abs=1e-12)
    assert np.array_equal(m.world_to_pixels(world), pixels)
