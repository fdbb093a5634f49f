"""Zones (cover / skip / keepout, GeoJSON) and Nav2 keepout masks, end to end.

Every shipped zone scenario and random zone files on the Nav2 depot are run and judged by the
independent checker ``zone_check`` (its own point-in-polygon, mask reading and map frame) and
by the execution checker ``schedule_check``; hostile zone files are typed errors naming the
zone; the keepout mask follows map_server's rules in every mode.
"""

from __future__ import annotations

import json
import random
import shutil
from pathlib import Path
from typing import Any

import actmap
import numpy as np
import pytest
import yaml
from actmap.keepout_mask import load_keepout_mask
from actmap.scenario import load_scenario
from PIL import Image
from schedule_check import Frame, check_run
from test_coverage_pddl import achievable, parse
from zone_check import (
    check_keepout_paths,
    check_zone_run,
    mask_keepout,
    scenario_areas,
    zone_pixels,
)

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = REPO / "data" / "scenarios"
ZONE_SCENARIOS = sorted(
    p
    for p in SCENARIOS.glob("*.yaml")
    if {"zones", "keepout_mask"} & set(yaml.safe_load(p.read_text()))
)
DEPOT = REPO / "data" / "maps" / "depot.yaml"


def test_zone_scenarios_ship() -> None:
    assert len(ZONE_SCENARIOS) >= 1, "no shipped scenario uses zones"


@pytest.mark.parametrize("path", ZONE_SCENARIOS, ids=lambda p: p.stem)
def test_shipped_zone_scenario(path: Path, tmp_path: Path) -> None:
    result = actmap.plan_scenario(path, out_dir=tmp_path / "run")
    assert result.valid
    scenario = load_scenario(path)
    counts = check_zone_run(tmp_path / "run", path, result.occupancy, scenario.waypoint_spacing)
    assert counts["goals"] > 0 and counts["samples"] > 0
    has_keepout = scenario.keepout_mask is not None or any(
        z.kind == "keepout" for z in scenario.zones
    )
    assert (counts["keepout_px"] > 0) == has_keepout
    check_run(tmp_path / "run", scenario, result.occupancy)
    report = json.loads((tmp_path / "run" / "report.json").read_text())
    assert set(report["zones"]) == {z.name for z in scenario.zones}


def _depot_team(spacing: int = 20) -> dict[str, Any]:
    return {
        "map": str(DEPOT),
        "waypoint_spacing": spacing,
        "robots": [
            {"name": "mop", "radius": 0.25, "start": [1.025, 1.325]},
            {
                "name": "uv",
                "radius": 0.3,
                "actuation_radius": 1.5,
                "line_of_sight": True,
                "start": [15.025, 7.825],
            },
        ],
    }


def _write(
    tmp: Path, features: list[dict[str, Any]], extra: dict[str, Any] | None = None, **scenario: Any
) -> Path:
    (tmp / "zones.geojson").write_text(
        json.dumps({"type": "FeatureCollection", "features": features, **(extra or {})})
    )
    spec = _depot_team() | {"name": "zoned", "zones": "zones.geojson"} | scenario
    (tmp / "s.yaml").write_text(yaml.safe_dump(spec))
    return tmp / "s.yaml"


def _feature(
    name: Any, kind: Any, coordinates: Any, kind_of: str = "Polygon", **props: Any
) -> dict:
    properties = {"kind": kind, **props}
    if name is not None:
        properties["name"] = name
    return {
        "type": "Feature",
        "properties": properties,
        "geometry": {"type": kind_of, "coordinates": coordinates},
    }


def _box(x0: float, y0: float, x1: float, y1: float) -> list[list[float]]:
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]]


def _star(rng: random.Random, cx: float, cy: float, r: float, n: int) -> list[list[float]]:
    """A simple (star-shaped) polygon ring around (cx, cy): ``n >= 4`` vertices at jittered,
    evenly spread angles (every gap below pi, so no edge crosses another), random radii."""
    assert n >= 4
    angles = [(k + rng.uniform(0.0, 0.8)) * 2 * np.pi / n for k in range(n)]
    ring = [
        [cx + rng.uniform(0.3, 1.0) * r * np.cos(a), cy + rng.uniform(0.3, 1.0) * r * np.sin(a)]
        for a in angles
    ]
    return ring + [ring[0]]


def _random_features(rng: random.Random) -> list[dict[str, Any]]:
    out = []
    for k in range(rng.randint(1, 5)):
        kind = "keepout" if k == 0 else rng.choice(["cover", "cover", "skip", "keepout"])
        cx, cy = rng.uniform(3, 27), rng.uniform(3, 12)
        r = rng.uniform(1.0, 4.0)
        if rng.random() < 0.5:
            rings = [_star(rng, cx, cy, r, rng.randint(4, 12))]
        else:  # a box with a box hole
            rings = [
                _box(cx - r, cy - r, cx + r, cy + r),
                _box(cx - r / 3, cy - r / 3, cx + r / 4, cy + r / 4)[::-1],
            ]
        out.append(_feature(f"z{k}", kind, rings))
    return out


@pytest.mark.parametrize("seed", range(6))
def test_random_zone_files(seed: int, tmp_path: Path) -> None:
    rng = random.Random(seed)
    occ = actmap.load_map(DEPOT)
    frame = Frame(occ)
    starts = [occ.world_to_pixel(1.025, 1.325), occ.world_to_pixel(15.025, 7.825)]
    for _ in range(50):  # a file whose keepout covers no start's disk
        features = _random_features(rng)
        keep = np.zeros(occ.occupied.shape, dtype=bool)
        for f in features:
            if f["properties"]["kind"] == "keepout":
                keep |= zone_pixels(f["geometry"], frame, keep.shape)
        if not any(keep[r - 8 : r + 9, c - 8 : c + 9].any() for r, c in starts):
            break
    else:
        pytest.fail("no random zone file leaves the starts out of keepout")
    path = _write(tmp_path, features)
    result = actmap.plan_scenario(path, out_dir=tmp_path / "run")
    counts = check_zone_run(tmp_path / "run", path, result.occupancy, 20)
    # A random file may leave no goal (a cover zone over a rack) and so no plan to check.
    assert result.valid or counts["goals"] == 0
    if counts["goals"]:
        assert counts["samples"] > 0
        check_run(tmp_path / "run", load_scenario(path), result.occupancy)


def test_keepout_is_covered_by_reach_and_not_driven(tmp_path: Path) -> None:
    # A keepout zone over the whole west floor's middle: its goals stay feasible (reach), the
    # robots never drive there, and it blocks no line of sight.
    features = [_feature("hall", "keepout", [_box(4.01, 3.01, 8.01, 9.01)])]
    path = _write(tmp_path, features)
    result = actmap.plan_scenario(path, out_dir=tmp_path / "run")
    assert result.valid
    counts = check_zone_run(tmp_path / "run", path, result.occupancy, 20)
    report = json.loads((tmp_path / "run" / "report.json").read_text())
    hall = report["zones"]["hall"]
    assert hall["goals"] and counts["keepout_px"] > 0
    # Goals on the rim are reached from outside; deep inside, none is within reach.
    assert set(hall["goals"]) - set(hall["unfeasible"])
    # Without the zone, the same team reaches all of them: keepout only took L away.
    plain = actmap.plan_scenario(
        _write(tmp_path, [_feature("hall", "cover", [_box(4.01, 3.01, 8.01, 9.01)])])
    )
    assert plain.report["unfeasible_goals"] == []


def test_no_zones_no_change(tmp_path: Path) -> None:
    spec = _depot_team() | {"name": "plain"}
    (tmp_path / "a.yaml").write_text(yaml.safe_dump(spec))
    (tmp_path / "zones.geojson").write_text(
        json.dumps({"type": "FeatureCollection", "features": []})
    )
    (tmp_path / "b.yaml").write_text(yaml.safe_dump(spec | {"zones": "zones.geojson"}))
    a = actmap.plan_scenario(tmp_path / "a.yaml")
    b = actmap.plan_scenario(tmp_path / "b.yaml")
    assert a.report["assignment"] == b.report["assignment"]
    assert a.report["plan_length"] == b.report["plan_length"]
    assert "zones" not in a.report


def test_start_in_keepout_is_refused(tmp_path: Path) -> None:
    path = _write(tmp_path, [_feature("dock", "keepout", [_box(0.5, 0.5, 2.0, 2.0)])])
    with pytest.raises(actmap.RobotError, match="mop.*keepout"):
        actmap.plan_scenario(path)


def test_finish_in_keepout_is_refused(tmp_path: Path) -> None:
    path = _write(tmp_path, [_feature("bay", "keepout", [_box(2.5, 0.8, 3.5, 1.8)])])
    spec = yaml.safe_load(path.read_text())
    spec["robots"][0]["finish"] = [3.025, 1.325]
    path.write_text(yaml.safe_dump(spec))
    with pytest.raises(actmap.ScenarioError, match="mop.*finish.*keepout"):
        actmap.plan_scenario(path)


HOSTILE = {
    "bowtie": (
        [_feature("bow", "cover", [[[1, 1], [5, 5], [5, 1], [1, 5], [1, 1]]])],
        "bow.*invalid|bow.*Self",
    ),
    "hole-outside": ([_feature("holey", "skip", [_box(1, 1, 3, 3), _box(5, 5, 6, 6)])], "holey"),
    "empty-coordinates": ([_feature("nothing", "cover", [])], "nothing.*empty"),
    "no-geometry": (
        [{"type": "Feature", "properties": {"name": "ghost", "kind": "cover"}, "geometry": None}],
        "ghost.*empty",
    ),
    "zero-area": ([_feature("flat", "cover", [[[1, 1], [2, 1], [3, 1], [1, 1]]])], "flat"),
    "point": ([_feature("dot", "cover", [1, 1], kind_of="Point")], "dot.*Point"),
    "open-ring": ([_feature("open", "cover", [[[1, 1], [2, 1], [2, 2], [1, 2]]])], "open.*closed"),
    "nan": ([_feature("nan", "cover", [[[1, 1], [2, 1], [2, float("nan")], [1, 1]]])], "nan"),
    "unknown-kind": ([_feature("what", "mow", [_box(1, 1, 2, 2)])], "what.*kind"),
    "missing-name": ([_feature(None, "cover", [_box(1, 1, 2, 2)])], "feature 0.*name"),
    "duplicate-name": (
        [_feature("a", "cover", [_box(1, 1, 2, 2)]), _feature("a", "skip", [_box(3, 3, 4, 4)])],
        "'a'.*duplicate",
    ),
    "require-string": (
        [_feature("kitchen", "cover", [_box(1, 1, 2, 2)], require="mop")],
        "kitchen.*'require'.*list",
    ),
    "require-empty": (
        [_feature("kitchen", "cover", [_box(1, 1, 2, 2)], require=[])],
        "kitchen.*'require'.*non-empty",
    ),
    "require-number": (
        [_feature("kitchen", "cover", [_box(1, 1, 2, 2)], require=["mop", 3])],
        "kitchen.*'require'.*3.*not a capability name",
    ),
    "require-twice": (
        [_feature("kitchen", "cover", [_box(1, 1, 2, 2)], require=["mop", "MOP"])],
        "kitchen.*'mop' is listed twice",
    ),
    "outside-map": ([_feature("far", "cover", [_box(500, 500, 510, 510)])], "far.*outside"),
    "frame": ([_feature("odom", "cover", [_box(1, 1, 2, 2)], frame_id="odom")], "odom.*frame"),
}


@pytest.mark.parametrize("case", sorted(HOSTILE))
def test_hostile_zone_files(case: str, tmp_path: Path) -> None:
    features, message = HOSTILE[case]
    path = _write(tmp_path, features)
    with pytest.raises(actmap.ZoneError, match=message):
        actmap.plan_scenario(path)


def test_hostile_crs_and_size(tmp_path: Path) -> None:
    crs = {"crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}}}
    path = _write(tmp_path, [_feature("geo", "cover", [_box(1, 1, 2, 2)])], crs)
    with pytest.raises(actmap.ZoneError, match="crs"):
        load_scenario(path)
    ring = [[1 + 1e-6 * k, 1 + (k % 2) * 1e-3] for k in range(10**6)] + [[1, 3], [1, 1]]
    path = _write(tmp_path, [_feature("huge", "cover", [ring])])
    with pytest.raises(actmap.ZoneError, match="huge.*vertices"):
        load_scenario(path)
    (tmp_path / "zones.geojson").write_text("{not json")
    with pytest.raises(actmap.ZoneError, match="GeoJSON"):
        load_scenario(path)


# Nav2 keepout masks: every mode and negate, resampled from another grid.
@pytest.mark.parametrize("mode,negate", [("trinary", 0), ("trinary", 1), ("scale", 0), ("raw", 0)])
def test_keepout_mask_rules_and_resampling(mode: str, negate: int, tmp_path: Path) -> None:
    rng = np.random.default_rng(7)
    grey = rng.integers(0, 256, size=(40, 70)).astype(np.uint8)
    Image.fromarray(grey).save(tmp_path / "mask.pgm")
    (tmp_path / "mask.yaml").write_text(
        f"image: mask.pgm\nmode: {mode}\nresolution: 0.13\norigin: [2.3, 1.1, 0.0]\n"
        f"negate: {negate}\noccupied_thresh: 0.65\nfree_thresh: 0.25\n"
    )
    occ = actmap.load_map(DEPOT)
    got = load_keepout_mask(tmp_path / "mask.yaml", occ, "test")
    want = mask_keepout(tmp_path / "mask.yaml", Frame(occ), occ.occupied.shape)
    assert got.any() and (~got).any()
    # Pixel centres on a mask pixel's edge may fall either way by rounding: at most a few.
    assert int((got != want).sum()) <= 0.001 * got.size


def test_keepout_mask_unknown_is_not_keepout(tmp_path: Path) -> None:
    # 205 is map_server's unknown grey (p = 0.196..): an obstacle in a map, no keepout in a mask.
    grey = np.full((20, 20), 205, dtype=np.uint8)
    grey[5:10, 5:10] = 0
    Image.fromarray(grey).save(tmp_path / "mask.pgm")
    (tmp_path / "mask.yaml").write_text(
        "image: mask.pgm\nmode: trinary\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.1\n"
    )
    occ = actmap.load_map(DEPOT)
    got = load_keepout_mask(tmp_path / "mask.yaml", occ, "test")
    assert int(got.sum()) == 25
    rows = occ.occupied.shape[0]
    assert got[rows - 15 : rows - 10, 5:10].all()
    assert actmap.load_map(tmp_path / "mask.yaml").occupied.all()  # as a map: all blocked


def test_keepout_mask_must_be_ros_yaml(tmp_path: Path) -> None:
    shutil.copy(REPO / "data" / "maps" / "lab.png", tmp_path / "mask.png")
    spec = _depot_team() | {"name": "m", "keepout_mask": "mask.png"}
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(spec))
    with pytest.raises(actmap.ZoneError, match="keepout mask"):
        actmap.plan_scenario(tmp_path / "s.yaml")
    spec["keepout_mask"] = "missing.yaml"
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(spec))
    with pytest.raises(actmap.ScenarioError, match="keepout_mask"):
        load_scenario(tmp_path / "s.yaml")


def test_task_feasibility_matches_ec_with_areas(tmp_path: Path) -> None:
    # EC feasible <=> the goal is reachable in the generated problem.pddl's facts (parsed and
    # searched by test_coverage_pddl's own BFS), with keepout, cover and skip zones and a line of
    # sight robot; and the keepout does make a robot lose goals, so the check is not vacuous.
    path = _write(
        tmp_path,
        [
            _feature("west", "cover", [_box(0.3, 0.3, 16.0, 15.0)]),
            _feature("lane", "keepout", [_box(3.5, 0.2, 4.5, 15.2)]),
            _feature("pillar", "skip", [_box(6.5, 10.5, 9.0, 12.5)]),
        ],
    )
    result = actmap.plan_scenario(path)
    facts = parse(result.problem)
    grid = result.geometry.grid
    names = result.geometry.goal_names
    assert set(facts["goals"]) == set(np.asarray(names)[~result.geometry.unfeasible])
    lost = 0
    for robot in grid.robots:
        ec = {names[g] for g in np.flatnonzero(np.asarray(robot.estimated_cost) >= 0)}
        assert achievable(facts, robot.pddl_name) == ec
        assert ec == {names[g] for g in np.flatnonzero(np.asarray(robot.task_cost) >= 0)}
        lost += len(names) - len(ec)
    assert lost > 0


def test_checker_catches_a_path_through_keepout(tmp_path: Path) -> None:
    # The checker has teeth: the same team planned without the keepout (same goals: keepout
    # removes none) crosses the lane, and the checker, given the zone file, says so.
    zoned = _write(tmp_path, [_feature("lane", "keepout", [_box(3.5, 0.2, 4.5, 15.2)])])
    spec = yaml.safe_load(zoned.read_text())
    del spec["zones"]
    (tmp_path / "plain.yaml").write_text(yaml.safe_dump(spec))
    result = actmap.plan_scenario(tmp_path / "plain.yaml", out_dir=tmp_path / "plain")
    assert result.valid
    frame = Frame(result.occupancy)
    keepout = scenario_areas(zoned, frame, result.occupancy.occupied.shape)["keepout"]
    assert keepout.any()
    with pytest.raises(AssertionError, match="enters keepout"):
        check_keepout_paths(tmp_path / "plain", keepout, frame)


def test_report_html_tints_the_zones(tmp_path: Path) -> None:
    from actmap.report_html import report_data

    result = actmap.plan_scenario(SCENARIOS / "depot-zones.yaml", out_dir=tmp_path / "run")
    areas = result.geometry.areas
    zones = [(z.kind, m) for z, m in zip(areas.zones, areas.zone_masks)]
    data = report_data(result.occupancy, result.robots, result.report, zones=zones)
    assert [z["kind"] for z in data["zones"]] == [z.kind for z in areas.zones]
    height, width = data["map"]["image"]
    r0, c0, r1, c1 = data["map"]["box"]
    assert data["map"]["step"] == 1  # the depot fits the page: one page pixel per map pixel
    for (_, mask), drawn in zip(zones, data["zones"]):
        runs = drawn["runs"]
        assert sum(runs) == height * width
        assert sum(runs[1::2]) == int(mask[r0:r1, c0:c1].sum()) > 0
    page = (tmp_path / "run" / "report.html").read_text()
    assert '"zones":[{"kind":"cover"' in page and "keepout: no driving" in page
    plain = report_data(result.occupancy, result.robots, result.report)
    assert "zones" not in plain


def test_zones_and_mask_on_rotated_maps(tmp_path: Path) -> None:
    # The map's transform (origin x, y and yaw) decides which pixels a zone holds, and the mask
    # is resampled through both maps' yaws: the library and the checker agree on each pixel.
    from actmap.zones import load_zones
    from actmap.zones import zone_pixels as library_pixels

    rng = random.Random(3)
    occ = actmap.OccupancyMap.from_array(np.zeros((90, 120), dtype=bool), 0.05, (1.3, -0.7), 0.4)
    frame = Frame(occ)
    features = [_feature(f"z{k}", "cover", [_star(rng, 3.0, 2.0, 1.5, 9)]) for k in range(4)]
    features.append(
        _feature("holey", "skip", [_box(2.0, 1.0, 4.0, 3.0), _box(2.5, 1.5, 3.0, 2.0)[::-1]])
    )
    (tmp_path / "z.geojson").write_text(
        json.dumps({"type": "FeatureCollection", "features": features})
    )
    for zone, feature in zip(load_zones(tmp_path / "z.geojson", "test"), features):
        got = library_pixels(zone, occ, "test")
        want = zone_pixels(feature["geometry"], frame, occ.occupied.shape)
        assert got.any() and (got == want).all(), zone.name
    grey = np.random.default_rng(5).integers(0, 256, size=(50, 40)).astype(np.uint8)
    Image.fromarray(grey).save(tmp_path / "mask.pgm")
    (tmp_path / "mask.yaml").write_text(
        "image: mask.pgm\nmode: trinary\nresolution: 0.07\norigin: [0.4, -1.9, -0.3]\n"
        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n"
    )
    got = load_keepout_mask(tmp_path / "mask.yaml", occ, "test")
    want = mask_keepout(tmp_path / "mask.yaml", frame, occ.occupied.shape)
    assert got.any() and int((got != want).sum()) <= 0.002 * got.size


def test_python_api_takes_keepout() -> None:
    # actuation_map(s) and waypoint_grid_of_robots take the same keepout and agree; a mask of
    # another shape or dtype is a MapError naming the argument.
    occ = np.zeros((30, 40), dtype=bool)
    occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
    keepout = np.zeros_like(occ)
    keepout[:, 20:23] = True
    robots = [actmap.RobotModel("a", 1, (15, 5), 2), actmap.RobotModel("b", 1, (15, 35), 2)]
    one = actmap.actuation_map(occ, 1, (15, 5), actuation_radius=2, keepout=keepout)
    many = actmap.actuation_maps(occ, robots, keepout=keepout)
    built = actmap.waypoint_grid_of_robots(occ, robots, 5, keepout=keepout)
    assert (np.asarray(one.navigable) == np.asarray(many[0].navigable)).all()
    for m, masks in zip(many, built.masks):
        assert (np.asarray(m.navigable) == masks.navigable).all()
        assert not (masks.navigable & keepout).any()
    assert (
        np.asarray(one.navigable)[:, :20].sum() > 0 and not np.asarray(one.navigable)[:, 23:].any()
    )
    assert np.asarray(one.actuation)[15, 21]  # reached over the keepout edge
    with pytest.raises(actmap.MapError, match="keepout"):
        actmap.actuation_map(occ, 1, (15, 5), keepout=keepout[:, :10])
    with pytest.raises(actmap.MapError, match="goal_area"):
        actmap.waypoint_grid_of_robots(occ, robots, 5, goal_area=np.zeros((3, 3), dtype=bool))
    with pytest.raises(actmap.MapError, match="keepout"):
        actmap.actuation_maps(occ, robots, keepout=keepout.astype(np.uint8))
