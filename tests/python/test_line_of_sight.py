"""Line of sight (issue 10): the reach stops at walls.

Pinned rule: q is actuated when some navigable p has |q - p| <= actuation radius and no
obstacle pixel's closed unit square meets the segment between p's and q's centres (corners
count); the cost is 1 + the least BFS distance over such p.

Everything fast is checked against an independent, slow and obviously correct reference: for
every offset v of the disk, the pixels whose closed squares meet the segment 0 -> v are found
by clipping the segment against each square of the bounding box widened by one pixel, in exact
``Fraction`` arithmetic (Liang-Barsky; the C++ uses neither this test nor its octant sweeps);
then, for every pixel q at once, p = q + v sees q iff all of those pixels around q are free.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
from fractions import Fraction

import actmap
import numpy as np
import pytest
from actmap._errors import RobotError
from actmap.mapm import plan_scenario
from actmap.render import render_map, robot_colour
from actmap.run_folder import map_layers
from actmap.scenario import ScenarioError, load_scenario
from conftest import DATA
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

# ---- the reference -------------------------------------------------------------------------


def _clip_meets(ay: int, ax: int, by: int, bx: int, y0: int, y1: int, x0: int, x1: int) -> bool:
    """Does the closed segment (ay, ax)-(by, bx) meet the closed box [y0, y1] x [x0, x1]
    (all integers)? Liang-Barsky: the parameters t in [0, 1] inside every slab form one
    interval; its ends are exact fractions (Fraction), compared exactly."""
    lo, hi = Fraction(0), Fraction(1)
    for start, delta, a, b in ((ay, by - ay, y0, y1), (ax, bx - ax, x0, x1)):
        if delta == 0:
            if not a <= start <= b:
                return False
            continue
        t0, t1 = Fraction(a - start, delta), Fraction(b - start, delta)
        if t0 > t1:
            t0, t1 = t1, t0
        lo, hi = max(lo, t0), min(hi, t1)
        if lo > hi:
            return False
    return True


@functools.cache
def footprint(dy: int, dx: int) -> tuple[tuple[int, int], ...]:
    """Offsets w (relative to the segment's start) whose closed unit square meets the segment
    from (0, 0) to (dy, dx), both ends included: searched in the bounding box widened by one.
    Doubled coordinates keep everything integral: centres at even values, square sides at odd.
    A square far from the line (its centre more than a unit from it) cannot meet the segment,
    which skips most of a long segment's box before the exact test."""
    out = []
    norm = math.hypot(dy, dx)
    for wy in range(min(0, dy) - 1, max(0, dy) + 2):
        for wx in range(min(0, dx) - 1, max(0, dx) + 2):
            if norm and abs(wy * dx - wx * dy) > 1.0 * norm:
                continue  # distance from the line > 1 > half the square's diagonal
            if _clip_meets(0, 0, 2 * dy, 2 * dx, 2 * wy - 1, 2 * wy + 1, 2 * wx - 1, 2 * wx + 1):
                out.append((wy, wx))
    return tuple(out)


def disk_offsets(a: int) -> list[tuple[int, int]]:
    return [
        (dy, dx) for dy in range(-a, a + 1) for dx in range(-a, a + 1) if dy * dy + dx * dx <= a * a
    ]


def reference_cost(
    occ: np.ndarray, navigable: np.ndarray, distance: np.ndarray, a: int
) -> np.ndarray:
    """AM under line of sight, from L and its BFS distances: -1 where nothing seen."""
    h, w = occ.shape
    pad = a + 2
    blocked = np.pad(occ, pad, constant_values=False)  # outside the image never blocks
    nav = np.pad(navigable, pad, constant_values=False)
    big = np.iinfo(np.int64).max
    dist = np.pad(np.where(navigable, distance, big).astype(np.int64), pad, constant_values=big)
    best = np.full((h, w), big, dtype=np.int64)

    def at(array: np.ndarray, dy: int, dx: int) -> np.ndarray:
        return array[pad + dy : pad + dy + h, pad + dx : pad + dx + w]

    for dy, dx in disk_offsets(a):
        # p = q + (dy, dx) sees q iff no pixel of the segment's footprint around q is blocked.
        seen = at(nav, dy, dx).copy()
        for wy, wx in footprint(dy, dx):
            seen &= ~at(blocked, wy, wx)
        best = np.minimum(best, np.where(seen, at(dist, dy, dx), big))
    return np.where(best < big, best + 1, -1).astype(np.int32)


def reference_sees(occ: np.ndarray, p: tuple[int, int], q: tuple[int, int]) -> bool:
    h, w = occ.shape
    for wy, wx in footprint(q[0] - p[0], q[1] - p[1]):
        r, c = p[0] + wy, p[1] + wx
        if 0 <= r < h and 0 <= c < w and occ[r, c]:
            return False
    return True


def check_map(
    occ: np.ndarray, radius: int, start: tuple[int, int], a: int, connectivity: int = 8
) -> tuple[actmap.ActuationMap, actmap.ActuationMap]:
    """LOS map == reference; free, navigable, distance equal to the disk map's."""
    disk = actmap.actuation_map(occ, radius, start, actuation_radius=a, connectivity=connectivity)
    los = actmap.actuation_map(
        occ, radius, start, actuation_radius=a, connectivity=connectivity, line_of_sight=True
    )
    assert los.line_of_sight and not disk.line_of_sight
    for key in ("free", "navigable", "distance"):
        np.testing.assert_array_equal(getattr(los, key), getattr(disk, key), err_msg=key)
    expected = reference_cost(occ, np.asarray(disk.navigable), np.asarray(disk.distance), a)
    np.testing.assert_array_equal(np.asarray(los.cost), expected)
    np.testing.assert_array_equal(np.asarray(los.actuation), expected >= 0)
    return disk, los


# ---- the reference itself -------------------------------------------------------------------


def test_reference_footprints_by_hand() -> None:
    # Axis segments meet only their own pixels; a diagonal also meets the two corner-touching
    # pixels beside each step (corners count); (1, 2) passes through the corner-free middle.
    assert footprint(0, 3) == ((0, 0), (0, 1), (0, 2), (0, 3))
    assert set(footprint(1, 1)) == {(0, 0), (0, 1), (1, 0), (1, 1)}
    assert set(footprint(1, 2)) == {(0, 0), (0, 1), (1, 1), (1, 2)}
    assert set(footprint(2, 2)) == {(0, 0), (0, 1), (1, 0), (1, 1), (1, 2), (2, 1), (2, 2)}


# ---- the wall example ---------------------------------------------------------------


def wall_room() -> np.ndarray:
    """60 x 60 px room (1 px outer wall), split by a 2 px wall without a door (columns 29-30)."""
    occ = np.zeros((60, 60), dtype=bool)
    occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
    occ[:, 29:31] = True
    return occ


def test_wall_example_nothing_behind_the_wall() -> None:
    occ = wall_room()
    disk, los = check_map(occ, 3, (30, 10), 10)
    behind = np.zeros_like(occ)
    behind[:, 31:] = True
    # The measurement: the disk reaches 292 pixels on the far side of the wall.
    assert int(np.count_nonzero(np.asarray(disk.actuation) & behind)) == 292
    assert int(np.count_nonzero(np.asarray(los.actuation) & behind)) == 0
    # The free pixels of the robot's own side are unchanged (a convex half-room hides
    # nothing)...
    mine = np.zeros_like(occ)
    mine[:, :29] = True
    mine &= ~occ
    np.testing.assert_array_equal(np.asarray(los.cost)[mine], np.asarray(disk.cost)[mine])
    # ... and the wall itself is not actuated (its pixels' own squares block).
    assert not np.asarray(los.actuation)[occ].any()


def test_reach_within_the_body_is_the_disk() -> None:
    # Body lemma: with actuation radius <= radius line of sight changes nothing, even at walls.
    rng = np.random.default_rng(3)
    occ = rng.random((40, 40)) < 0.08
    occ[18:22, 18:22] = False
    for radius, a in ((2, 2), (2, 1), (1, 0)):
        disk, los = check_map(occ, radius, (20, 20), a)
        np.testing.assert_array_equal(np.asarray(los.cost), np.asarray(disk.cost))


def test_corner_graze_is_blocked_and_the_seer_need_not_be_on_the_boundary() -> None:
    # Two obstacles touching at a corner: the diagonal through the touching corner is closed.
    occ = np.zeros((9, 9), dtype=bool)
    occ[4, 3] = occ[3, 4] = True
    assert not reference_sees(occ, (2, 2), (5, 5))
    am = actmap.actuation_map(occ, 0, (0, 0), actuation_radius=8, line_of_sight=True)
    check_map(occ, 0, (0, 0), 8)
    assert np.asarray(am.actuation)[5, 5]  # seen from elsewhere, but not through the corner
    # In an open room with the start far left, the best seer of a pixel just right of L lies
    # on the rim of its disk, deep inside L (a pruning to L's boundary would be wrong): the cost
    # at (50, 105) is 1 + distance(50, 80).
    occ = np.zeros((101, 111), dtype=bool)
    occ[:, 106:] = True
    disk, los = check_map(occ, 5, (50, 5), 25)
    nav = np.asarray(los.navigable)
    assert not nav[50, 105] and nav[50, 80] and nav[50, 100]
    assert int(np.asarray(los.cost)[50, 105]) == int(np.asarray(los.distance)[50, 80]) + 1


# ---- random maps with thin walls ------------------------------------------------------------


@st.composite
def thin_wall_maps(draw: st.DrawFn) -> tuple[np.ndarray, int, tuple[int, int], int, int]:
    h = draw(st.integers(8, 26))
    w = draw(st.integers(8, 26))
    occ = np.zeros((h, w), dtype=bool)
    for _ in range(draw(st.integers(0, 6))):  # 1 px walls: rows, columns, diagonals
        kind = draw(st.sampled_from(["row", "col", "diag", "anti"]))
        r, c = draw(st.integers(0, h - 1)), draw(st.integers(0, w - 1))
        n = draw(st.integers(1, max(h, w)))
        for i in range(n):
            rr, cc = {
                "row": (r, c + i),
                "col": (r + i, c),
                "diag": (r + i, c + i),
                "anti": (r + i, c - i),
            }[kind]
            if 0 <= rr < h and 0 <= cc < w:
                occ[rr, cc] = True
    for _ in range(draw(st.integers(0, 8))):  # isolated pixels
        occ[draw(st.integers(0, h - 1)), draw(st.integers(0, w - 1))] = True
    radius = draw(st.integers(0, 2))
    a = draw(st.integers(0, 9))
    connectivity = draw(st.sampled_from([4, 8]))
    rows, cols = np.nonzero(~occ)
    index = draw(st.integers(0, max(0, len(rows) - 1)))
    start = (int(rows[index]), int(cols[index])) if len(rows) else (0, 0)
    return occ, radius, start, a, connectivity


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(thin_wall_maps())
def test_random_thin_wall_maps_match_reference(scene: tuple) -> None:
    occ, radius, start, a, connectivity = scene
    try:
        actmap.actuation_map(occ, radius, start, actuation_radius=a)
    except RobotError:
        return  # the start does not fit the body: no map (the disk version refuses it too)
    check_map(occ, radius, start, a, connectivity)


def _rooms_and_pillars(seed: int, h: int, w: int) -> np.ndarray:
    """Rooms (1-2 px walls, a door per wall segment), 2 x 2 pillars and many single-pixel
    obstacles: a long reach crosses several walls, hiding some quarters of a disk and not
    others, which is what the per-quarter certificates and sweeps of the C++ decide."""
    rng = np.random.default_rng(seed)
    occ = np.zeros((h, w), dtype=bool)
    step_r, step_c, t = int(rng.integers(9, 16)), int(rng.integers(9, 16)), int(rng.integers(1, 3))
    for r0 in range(step_r, h, step_r):
        occ[r0 : r0 + t, :] = True
        for c0 in range(0, w, step_c):
            d = c0 + int(rng.integers(0, step_c))
            occ[r0 : r0 + t, d : d + int(rng.integers(3, 7))] = False
    for c0 in range(step_c, w, step_c):
        occ[:, c0 : c0 + t] |= rng.random(h)[:, None] < 0.7
    for k in range(int(rng.integers(25, 60))):
        r, c = int(rng.integers(0, h)), int(rng.integers(0, w))
        occ[r : r + (2 if k % 6 == 0 else 1), c : c + (2 if k % 6 == 0 else 1)] = True
    return occ


@pytest.mark.parametrize(("seed", "a", "radius"), [(3, 50, 1), (8, 21, 0)])
def test_long_reach_over_rooms_and_single_pixels_match_reference(
    seed: int, a: int, radius: int
) -> None:
    occ = _rooms_and_pillars(seed, 44, 52)
    fits = np.argwhere(_fits(occ, radius))
    for start in fits[np.random.default_rng(seed).permutation(len(fits))]:
        disk = actmap.actuation_map(occ, radius, tuple(int(v) for v in start), actuation_radius=a)
        if disk.navigable_count >= occ.size // 4:  # a start with room to see
            break
    disk, los = check_map(occ, radius, tuple(int(v) for v in start), a)
    assert not np.array_equal(np.asarray(los.cost), np.asarray(disk.cost))


# ---- stress: long reach, single pixels, reach beyond the map, diagonal walls, corners ------
# Each against the Fraction reference. They drive the sweep through many shadows at once
# (several visible stretches per line, where a rim pixel's neighbours lie in different
# stretches), long shadows that end at the disk's rim, walls seen only through corners, and a
# reach that the image clips everywhere.


def _single_pixels(seed: int, h: int, w: int, density: float) -> np.ndarray:
    occ = np.random.default_rng(seed).random((h, w)) < density
    occ[h // 2 - 1 : h // 2 + 2, w // 2 - 1 : w // 2 + 2] = False  # room for the start
    return occ


def _diagonal_walls(seed: int, h: int, w: int) -> np.ndarray:
    """1 px diagonal and anti-diagonal walls (their pixels touch only at corners, which
    block), 2 px thick diagonals with gaps, and a few single pixels."""
    rng = np.random.default_rng(seed)
    occ = np.zeros((h, w), dtype=bool)
    for k in range(8):
        r, c, n = int(rng.integers(0, h)), int(rng.integers(0, w)), int(rng.integers(8, 30))
        step = 1 if k % 2 == 0 else -1
        thick = k % 4 == 3
        for i in range(n):
            if thick and i % 9 == 4:
                continue  # a gap one pixel wide
            for dr in (0, 1) if thick else (0,):
                rr, cc = r + i + dr, c + step * i
                if 0 <= rr < h and 0 <= cc < w:
                    occ[rr, cc] = True
    for _ in range(10):
        occ[int(rng.integers(0, h)), int(rng.integers(0, w))] = True
    occ[h // 2 - 1 : h // 2 + 2, w // 2 - 1 : w // 2 + 2] = False
    return occ


def _corner_pairs(h: int, w: int) -> np.ndarray:
    """Pairs of pixels touching only at a corner, both ways, on a lattice, and L-shaped
    rooms: segments through the touching corners (exact grazes) are blocked, the ones beside
    them are not."""
    occ = np.zeros((h, w), dtype=bool)
    for r in range(3, h - 3, 7):
        for c in range(3, w - 3, 7):
            if (r // 7 + c // 7) % 2 == 0:
                occ[r, c] = occ[r + 1, c + 1] = True
            else:
                occ[r, c + 1] = occ[r + 1, c] = True
    occ[h // 3, : w // 2] = True  # an L-shaped wall: its inner corner faces the start
    occ[h // 3 : 2 * h // 3, w // 2] = True
    occ[h // 2 - 1 : h // 2 + 2, w // 4 - 1 : w // 4 + 2] = False
    return occ


def _start_with_room(occ: np.ndarray, radius: int) -> tuple[int, int]:
    """The pixel nearest the centre where the body fits."""
    cells = np.argwhere(_fits(occ, radius))
    centre = np.array(occ.shape) // 2
    return tuple(int(v) for v in cells[np.argmin(np.abs(cells - centre).sum(axis=1))])


@pytest.mark.parametrize(
    ("kind", "seed", "radius", "a", "connectivity"),
    [
        ("single", 1, 0, 30, 8),
        ("single", 2, 1, 24, 4),
        ("diagonal", 3, 0, 30, 8),
        ("diagonal", 4, 1, 22, 8),
        ("corners", 0, 0, 28, 8),
        ("corners", 0, 1, 17, 4),
    ],
)
def test_stress_maps_match_reference(
    kind: str, seed: int, radius: int, a: int, connectivity: int
) -> None:
    occ = {
        "single": lambda: _single_pixels(seed, 38, 42, 0.05),
        "diagonal": lambda: _diagonal_walls(seed, 40, 44),
        "corners": lambda: _corner_pairs(40, 46),
    }[kind]()
    disk, los = check_map(occ, radius, _start_with_room(occ, radius), a, connectivity)
    # Walls do hide something here (the check is not vacuous).
    assert not np.array_equal(np.asarray(los.cost), np.asarray(disk.cost))


@pytest.mark.parametrize(
    ("shape", "start", "a"), [((9, 80), (0, 0), 20), ((80, 9), (79, 8), 24), ((5, 60), (4, 30), 26)]
)
def test_strips_with_the_robot_at_the_edge_match_reference(
    shape: tuple[int, int], start: tuple[int, int], a: int
) -> None:
    # Maps lower or narrower than the reach (the quarter minima then come from a ring of
    # every row, not of 2a + 1), single-pixel obstacles, the robot on the image's border.
    occ = np.random.default_rng(sum(shape) + a).random(shape) < 0.04
    occ[start] = False
    disk, los = check_map(occ, 0, start, a)
    assert not np.array_equal(np.asarray(los.cost), np.asarray(disk.cost))


def test_reach_beyond_the_map_is_the_whole_image() -> None:
    # No two pixels of a 16 x 20 image lie 26 px apart (its diagonal is 25.6 px), so every
    # reach from 26 on is the same rule: a reach of 10^6 (clipped inside the C++) must give
    # exactly the reference at 26, and so must the image's rows + cols.
    occ = np.zeros((16, 20), dtype=bool)
    occ[5, 2:15] = True
    occ[5:12, 14] = True
    occ[10, 4] = occ[11, 5] = True  # a corner-touching pair
    occ[2, 17] = True
    start = (13, 3)
    disk, los = check_map(occ, 0, start, 26)
    for a in (16 + 20, 10**6):
        far = actmap.actuation_map(occ, 0, start, actuation_radius=a, line_of_sight=True)
        np.testing.assert_array_equal(np.asarray(far.cost), np.asarray(los.cost))
    # Behind the wall's far side something stays hidden even with an unlimited reach.
    assert int(np.count_nonzero(los.actuation)) < int(np.count_nonzero(disk.actuation))


# ---- the shipped real maps ------------------------------------------------------------------

REAL_MAPS = [
    "depot.yaml",
    "turtlebot3_world.yaml",
    "lab.png",
    "longCorridor.png",
    "extremities.png",
    "mutually_exclusive.png",
    "maze.png",
    "maze-128-128-10.map",
    "room-64-64-8.map",
]


@pytest.mark.parametrize("name", REAL_MAPS)
def test_real_maps_match_reference(name: str) -> None:
    # Whole maps, no crop: body radius 2 px, actuation radius 8 px (0.4 m at 0.05 m/px), a
    # long reach over 1-3 px walls; the start is the free pixel nearest the map's centre where
    # the body fits.
    occ = np.asarray(actmap.load_map(DATA / "maps" / name, resolution=0.05).occupied)
    cells = np.argwhere(_fits(occ, 2))
    centre = np.array(occ.shape) // 2
    start = tuple(int(v) for v in cells[np.argmin(np.abs(cells - centre).sum(axis=1))])
    disk, los = check_map(occ, 2, start, 8)
    # Walls do hide something on every shipped map.
    assert int(np.count_nonzero(los.actuation)) < int(np.count_nonzero(disk.actuation))


def _fits(occ: np.ndarray, radius: int) -> np.ndarray:
    """Pixels whose disk of ``radius`` holds no obstacle and stays in the image."""
    h, w = occ.shape
    pad = np.pad(occ, radius, constant_values=True)
    fits = np.ones((h, w), dtype=bool)
    for dy, dx in disk_offsets(radius):
        fits &= ~pad[radius + dy : radius + dy + h, radius + dx : radius + dx + w]
    return fits


# ---- API --------------------------------------------------------------------------------------


def test_api_flag_and_errors() -> None:
    occ = wall_room()
    robots = [
        actmap.RobotModel("near", 3, (30, 10), 10, line_of_sight=True),
        {
            "name": "far",
            "radius": 3,
            "start": (30, 40),
            "actuation_radius": 10,
            "line_of_sight": True,
        },
        ("disk", 3, (30, 10), 10, False),
    ]
    maps = actmap.actuation_maps(occ, robots)
    assert [m.line_of_sight for m in maps] == [True, True, False]
    single = actmap.actuation_map(occ, 3, (30, 10), actuation_radius=10, line_of_sight=True)
    np.testing.assert_array_equal(np.asarray(maps[0].cost), np.asarray(single.cost))
    assert not np.asarray(maps[0].actuation)[:, 31:].any()
    assert not np.asarray(maps[1].actuation)[:, :29].any()
    assert np.asarray(maps[2].actuation)[:, 31:].any()
    with pytest.raises(RobotError, match="robot 'x': line_of_sight must be True or False"):
        actmap.actuation_map(occ, 3, (30, 10), name="x", line_of_sight="yes")
    with pytest.raises(RobotError, match="line_of_sight"):
        actmap.actuation_maps(occ, [("x", 3, (30, 10), 10, 1)])


# ---- scenario files, report and picture -----------------------------------------------------


def test_scenario_key(tmp_path) -> None:
    text = (
        (DATA / "scenarios" / "depot-los.yaml")
        .read_text()
        .replace("../maps/depot.yaml", str(DATA / "maps" / "depot.yaml"))
    )
    path = tmp_path / "s.yaml"
    path.write_text(text)
    scenario = load_scenario(path)
    assert [r.line_of_sight for r in scenario.robots] == [False, False, True]
    path.write_text(text.replace("line_of_sight: true", "line_of_sight: yes please"))
    with pytest.raises(
        ScenarioError,
        match=r"s\.yaml: robot 'scanner': key 'robots\[2\]\.line_of_sight' "
        r"must be true or false, got 'yes please'",
    ):
        load_scenario(path)
    # Every shipped scenario but depot-los and the mixed fleets of depot-fleet (issue 20) and
    # depot-zones (its zoned twin, issue 24) keeps the paper's disk (its results unchanged).
    for shipped in sorted((DATA / "scenarios").glob("*.yaml")):
        robots = load_scenario(shipped).robots
        seeing = shipped.stem in ("depot-los", "depot-fleet", "depot-zones")
        assert any(r.line_of_sight for r in robots) == seeing, shipped


def test_depot_planned_with_and_without_line_of_sight(tmp_path) -> None:
    scenario = load_scenario(DATA / "scenarios" / "depot-los.yaml")
    disk_scenario = dataclasses.replace(
        scenario, robots=tuple(dataclasses.replace(r, line_of_sight=False) for r in scenario.robots)
    )
    los = plan_scenario(scenario, out_dir=tmp_path / "los")
    disk = plan_scenario(disk_scenario, out_dir=tmp_path / "disk")
    assert los.valid and disk.valid
    # The disk reaches every goal (through the racks); its report has no line-of-sight section
    # and no line_of_sight key per robot (reports of disk-only teams are as before).
    assert disk.report["unfeasible_goals"] == []
    assert "line_of_sight" not in disk.report
    assert all("line_of_sight" not in r for r in disk.report["config"]["robots"])
    section = json.loads((tmp_path / "los" / "report.json").read_text())["line_of_sight"]
    assert section["robots"] == ["scanner"]
    hidden = section["hidden_goals"]["scanner"]
    assert hidden, "the racks hide some goals from the scanner"
    # Each hidden goal is either handed to another robot or feasible for nobody.
    assert set(hidden) == set(section["unfeasible"]) | set(section["handed_over"])
    assert section["unfeasible"] and section["handed_over"]
    assert set(section["unfeasible"]) == set(los.report["unfeasible_goals"])
    assert not set(hidden) & set(los.report["assignment"]["scanner"])
    for goal, robot in section["handed_over"].items():
        assert goal in los.report["assignment"][robot] and robot != "scanner"
    # The disk run gave the scanner some of the goals it cannot see.
    assert set(hidden) & set(disk.report["assignment"]["scanner"])
    # Independent check of a few hidden goals: no navigable pixel of the scanner within its
    # reach sees the goal's centre (the Fraction reference).
    index = [r.name for r in los.robots].index("scanner")
    amap, robot = los.masks[index], los.robots[index]
    occ = np.asarray(los.occupancy.occupied)
    nav = np.asarray(amap.navigable)
    for goal in hidden[:4]:
        g = tuple(los.report["waypoints"][goal])
        for dy, dx in disk_offsets(robot.actuation_radius):
            p = (g[0] + dy, g[1] + dx)
            if 0 <= p[0] < occ.shape[0] and 0 <= p[1] < occ.shape[1] and nav[p]:
                assert not reference_sees(occ, p, g), (goal, p)
    # map.png: the hidden goals are hollow squares in the scanner's colour, darkened.
    drawn = render_map(None, occ, map_layers(los), spacing=los.scenario.waypoint_spacing)
    colour = (np.array(robot_colour(index)) * 0.5).astype(np.uint8)
    for goal in hidden:
        y, x = (int(round(v)) for v in drawn.at(*los.report["waypoints"][goal]))
        cell = los.scenario.waypoint_spacing * drawn.scale // 2  # within the goal's cell
        around = drawn.image[y - cell : y + cell + 1, x - 1 : x + 2]
        assert (around == colour).all(axis=2).any(), goal
    pictures = [(tmp_path / run / "map.png").read_bytes() for run in ("los", "disk")]
    assert pictures[0] != pictures[1]


def test_segments_clear_is_the_rule_for_given_pairs() -> None:
    """The routes' visibility test (``_core.segments_clear``) agrees with the reference on
    random thin-wall maps, pixels outside the image seeing nothing."""
    from actmap import _core

    rng = np.random.default_rng(7)
    for _ in range(4):
        occ = rng.random((30, 40)) < 0.08
        occ[:, 19] = True
        occ[10:13, 19] = False  # a door in a 1 px wall
        a = np.stack([rng.integers(0, 30, 300), rng.integers(0, 40, 300)], axis=1)
        b = np.stack([rng.integers(0, 30, 300), rng.integers(0, 40, 300)], axis=1)
        got = _core.segments_clear(occ, a, b)
        want = [reference_sees(occ, tuple(p), tuple(q)) for p, q in zip(a.tolist(), b.tolist())]
        assert got.tolist() == want
    assert _core.segments_clear(occ, [[0, 0], [-1, 0]], [[0, 40], [0, 0]]).tolist() == [
        False,
        False,
    ]
    with pytest.raises(actmap.InputError):
        _core.segments_clear(occ, [[0, 0]], [[1, 1], [2, 2]])


def test_stands_of_a_line_of_sight_robot_see_their_goals() -> None:
    """A stand within the reach of a goal but behind a wall would not actuate it: the routes of
    a robot with line of sight stand where they see each goal (the reference), and need the
    map's occupied grid to do so."""
    from actmap.routes import plan_route

    result = plan_scenario(DATA / "scenarios" / "depot-los.yaml", strategy="lb")
    occ = np.asarray(result.occupancy.occupied)
    index = [r.name for r in result.robots].index("scanner")
    robot = result.robots[index]
    route = next(r for r in result.routes if r.robot == "scanner")
    pairs = [
        (stop.pixel, tuple(int(v) for v in result.grid.centre_pixel(g)))
        for stop in route.stops
        for g in stop.goals
    ]
    assert len(pairs) > 100
    assert all(reference_sees(occ, p, q) for p, q in pairs)
    with pytest.raises(actmap.InputError, match="line_of_sight"):
        plan_route(result.grid, robot, result.masks[index].navigable, result.robot_plans["scanner"])
