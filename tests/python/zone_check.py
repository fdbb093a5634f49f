"""An independent checker of zones and keepout in a run's outputs (report.json, schedule.json).

Its own geometry, none of actmap's zone code: the zone file read with ``json``; a pixel is in a
zone when its centre (this checker's own map -> world rule, ``schedule_check.Frame``) is inside
by an even-odd ray cast over every ring's edges (numpy; holes are rings, so they fall out of the
parity), unioned over a MultiPolygon's parts; the keepout mask's image read with Pillow, its
occupancy computed by map_server's rules written again here, and sampled under each map pixel's
centre. It asserts what the issue pins: no schedule path enters a keepout pixel (every segment
sampled at a quarter-pixel step, at points off the pixel corners a diagonal step passes through),
goals only inside cover zones (when there is one) and never in a skip zone, and every free cell
centre that is inside the goal area is a goal (nothing dropped); each zone's report entry lists
exactly its goals, and in a valid run every goal of a zone is covered by some robot.

Capabilities (:func:`check_capabilities`), from the scenario file, the zone file and plan.txt
alone: what each goal needs (the union of the ``require`` of the zones holding it, by this
checker's pixels, else ``default_require``; names compared in lower case), what each robot has
(``capabilities``, default ``[any]``; every robot has ``any``), and the plan's actuations
``(actuate r at wp cap-c)``. It asserts that every actuation is made by a robot having its
capability, that in a valid run every needed (goal, capability) is actuated for that capability
by such a robot unless the report lists it as unfeasible, that a capability nobody has makes
every goal needing it unfeasible with that capability named, and that without capabilities the
plan is the paper's (three arguments, domain ``coverage``).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from PIL import Image
from schedule_check import Frame


def inside_rings(rings: list[list[list[float]]], x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Even-odd ray cast of points (x, y) against all ``rings`` (outer boundary and holes)."""
    hit = np.zeros(x.shape, dtype=bool)
    for ring in rings:
        pts = np.asarray(ring, dtype=np.float64)[:, :2]
        for (x0, y0), (x1, y1) in zip(pts[:-1], pts[1:]):
            crosses = (y0 > y) != (y1 > y)
            with np.errstate(divide="ignore", invalid="ignore"):
                xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
            hit ^= crosses & (x < xc)
    return hit


def centres(frame: Frame, shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """World x, y of every pixel centre (Frame.world's formula, on arrays)."""
    rows, cols = shape
    rr, cc = np.mgrid[0:rows, 0:cols]
    u, v = (cc + 0.5) * frame.res, (frame.h - 1 - rr + 0.5) * frame.res
    return frame.ox + frame.c * u - frame.s * v, frame.oy + frame.s * u + frame.c * v


def zone_pixels(geometry: dict[str, Any], frame: Frame, shape: tuple[int, int]) -> np.ndarray:
    """Pixels of the map whose centres lie inside a GeoJSON Polygon / MultiPolygon."""
    x, y = centres(frame, shape)
    parts = (
        [geometry["coordinates"]]
        if geometry["type"] == "Polygon"
        else list(geometry["coordinates"])
    )
    out = np.zeros(shape, dtype=bool)
    for rings in parts:
        out |= inside_rings(rings, x, y)
    return out


def mask_keepout(mask_yaml: Path, frame: Frame, shape: tuple[int, int]) -> np.ndarray:
    """The Nav2 keepout mask sampled under each map pixel's centre: keepout where the mask's
    occupancy exceeds occupied_thresh (unknown never), beyond the mask nothing."""
    spec = yaml.safe_load(mask_yaml.read_text())
    img = np.asarray(Image.open(mask_yaml.parent / spec["image"]).convert("L"), dtype=np.float64)
    if spec.get("negate", 0):
        img = 255.0 - img
    mode = spec.get("mode", "trinary")
    occ_t = float(spec["occupied_thresh"])
    if mode == "raw":
        set_px = (img > occ_t * 100.0) & (img <= 100.0)
    else:
        set_px = (255.0 - img) / 255.0 > occ_t
    res = float(spec["resolution"])
    ox, oy, yaw = (float(v) for v in spec["origin"])
    mh, mw = set_px.shape
    x, y = centres(frame, shape)
    # The mask pixel holding each centre: its own frame's inverse rotation, then floor.
    dx, dy = x - ox, y - oy
    c, s = np.cos(yaw), np.sin(yaw)
    u, v = c * dx + s * dy, -s * dx + c * dy
    mc = np.floor(u / res).astype(np.int64)
    mr = mh - 1 - np.floor(v / res).astype(np.int64)
    ok = (mr >= 0) & (mr < mh) & (mc >= 0) & (mc < mw)
    out = np.zeros(shape, dtype=bool)
    out[ok] = set_px[mr[ok], mc[ok]]
    return out


def scenario_areas(scenario_file: Path, frame: Frame, shape: tuple[int, int]) -> dict[str, Any]:
    """From the scenario file alone: each zone's pixels, the keepout union and the goal area."""
    spec = yaml.safe_load(scenario_file.read_text())
    zones: dict[str, tuple[str, np.ndarray]] = {}
    if spec.get("zones"):
        data = json.loads((scenario_file.parent / spec["zones"]).read_text())
        for feature in data["features"]:
            props = feature["properties"]
            zones[props["name"]] = (props["kind"], zone_pixels(feature["geometry"], frame, shape))
    keepout = np.zeros(shape, dtype=bool)
    for kind, px in zones.values():
        if kind == "keepout":
            keepout |= px
    if spec.get("keepout_mask"):
        keepout |= mask_keepout(scenario_file.parent / spec["keepout_mask"], frame, shape)
    covers = [px for kind, px in zones.values() if kind == "cover"]
    area = np.any(covers, axis=0) if covers else np.ones(shape, dtype=bool)
    for kind, px in zones.values():
        if kind == "skip":
            area &= ~px
    return {"zones": zones, "keepout": keepout, "goal_area": area}


def check_zone_run(folder: Path, scenario_file: Path, occ: Any, spacing: int) -> dict[str, int]:
    """Asserts the zone rules on a run folder; returns counts of what was checked."""
    frame = Frame(occ)
    occupied = np.asarray(occ.occupied, dtype=bool)
    shape = occupied.shape
    areas = scenario_areas(scenario_file, frame, shape)
    report = json.loads((folder / "report.json").read_text())
    goals = {name: tuple(px) for name, px in report["waypoints"].items()}
    # Goals only in the goal area, and every free cell centre in it is a goal.
    for name, (r, c) in goals.items():
        assert areas["goal_area"][r, c], f"goal {name} at {(r, c)} lies outside the goal area"
    rows, cols = shape
    expected = set()
    for i in range(math.ceil(rows / spacing)):
        r0, r1 = i * spacing, min((i + 1) * spacing, rows)
        for j in range(math.ceil(cols / spacing)):
            c0, c1 = j * spacing, min((j + 1) * spacing, cols)
            cr, cc = (r0 + r1 - 1) // 2, (c0 + c1 - 1) // 2
            if not occupied[cr, cc] and areas["goal_area"][cr, cc]:
                expected.add((cr, cc))
    assert set(goals.values()) == expected, "goals differ from the free cells of the goal area"
    # Each zone's report entry: exactly its goals; covered when the run is valid.
    zones = report.get("zones", {})
    assert set(zones) == set(areas["zones"])
    unfeasible = set(report["unfeasible_goals"])
    # With capabilities a goal with a unit nobody can serve (check_capabilities judges the rest).
    unfeasible |= {u["goal"] for u in report.get("unfeasible_units", [])}
    for name, (kind, px) in areas["zones"].items():
        mine = sorted(g for g, (r, c) in goals.items() if px[r, c])
        assert sorted(zones[name]["goals"]) == mine, f"zone {name}: goals differ"
        assert zones[name]["kind"] == kind
        if kind == "skip":
            assert mine == []
        if report["valid"]:
            for g in mine:
                if g not in unfeasible:
                    assert zones[name]["covered_by"].get(g), f"zone {name}: goal {g} uncovered"
    samples = check_keepout_paths(folder, areas["keepout"], frame)
    return {"goals": len(goals), "samples": samples, "keepout_px": int(areas["keepout"].sum())}


def check_keepout_paths(folder: Path, keepout: np.ndarray, frame: Frame) -> int:
    """Asserts that no path of the folder's schedule.json enters a ``keepout`` pixel; returns
    the number of points sampled."""
    samples = 0
    schedule_file = folder / "schedule.json"
    if not schedule_file.exists():
        return 0
    schedule = json.loads(schedule_file.read_text())
    for robot, segments in schedule["robots"].items():
        for seg in segments:
            pts = np.asarray([frame.image(x, y) for x, y in seg["path"]], dtype=np.float64)
            for a, b in zip(pts, pts[1:] if len(pts) > 1 else pts):
                n = max(2, int(math.ceil(np.abs(b - a).max() * 4)) + 1)
                # Off the exact midpoints: a diagonal step's midpoint is a pixel corner.
                t = np.concatenate([[0.0, 1.0], (np.arange(n) + 0.37) / n])
                p = a + t[:, None] * (b - a)
                r = np.floor(p[:, 0] + 0.5).astype(np.int64)
                c = np.floor(p[:, 1] + 0.5).astype(np.int64)
                bad = keepout[r, c]
                assert not bad.any(), (
                    f"robot {robot} enters keepout pixel {(int(r[bad][0]), int(c[bad][0]))}"
                )
                samples += len(t)
    return samples


def _lower(names: Any) -> set[str]:
    return {str(n).lower() for n in names}


def check_capabilities(
    folder: Path, scenario_file: Path, frame: Frame, shape: tuple[int, int]
) -> int:
    """Asserts the capability rules (module docstring) on a run folder; returns the number of
    (goal, capability) pairs checked as covered."""
    spec = yaml.safe_load(scenario_file.read_text())
    robots = {
        r["name"].lower(): _lower(r.get("capabilities", ["any"])) | {"any"} for r in spec["robots"]
    }
    default = _lower(spec.get("default_require", ["any"]))
    report = json.loads((folder / "report.json").read_text())
    goals = {name: tuple(px) for name, px in report["waypoints"].items()}
    needs = {g: set() for g in goals}
    if spec.get("zones"):
        data = json.loads((scenario_file.parent / spec["zones"]).read_text())
        for feature in data["features"]:
            require = feature["properties"].get("require")
            if not require:
                continue
            px = zone_pixels(feature["geometry"], frame, shape)
            for g, (r, c) in goals.items():
                if px[r, c]:
                    needs[g] |= _lower(require)
    needs = {g: n or set(default) for g, n in needs.items()}
    uses = any(n != {"any"} for n in needs.values())
    domain = (folder / "domain.pddl").read_text()
    assert ("(domain coverage-capabilities)" in domain) == uses
    assert ("unfeasible_units" in report) == uses
    if not uses:
        if report["valid"]:
            for line in (folder / "plan.txt").read_text().splitlines():
                if line.startswith("(actuate"):
                    assert len(line.strip("()").split()) == 4, line
        return 0
    listed = {(u["goal"], u["capability"]) for u in report["unfeasible_units"]}
    for u in report["unfeasible_units"]:
        assert u["capability"] in needs[u["goal"]], f"unfeasible unit {u} is not needed"
        if not any(u["capability"] in caps for caps in robots.values()):
            assert u["capability"] in u["missing"], u
    # A capability nobody has: every goal needing it is unfeasible for it.
    for g, need in needs.items():
        for c in need:
            if not any(c in caps for caps in robots.values()):
                assert (g, c) in listed, f"goal {g} needs '{c}', which no robot has"
    if not report["valid"]:
        return 0
    served: dict[str, set[str]] = {g: set() for g in goals}
    for line in (folder / "plan.txt").read_text().splitlines():
        if not line.startswith("(actuate"):
            continue
        _, robot, _, goal, cap = line.strip("()").split()
        assert cap.startswith("cap-"), line
        cap = cap[4:]
        assert cap in robots[robot], f"{line}: robot {robot} has no capability '{cap}'"
        if goal in served:
            served[goal].add(cap)
    checked = 0
    for g, need in needs.items():
        for c in need:
            if (g, c) in listed:
                assert c not in served[g], f"unfeasible unit ({g}, {c}) is actuated"
                continue
            assert c in served[g], f"goal {g} needs '{c}': no robot having it actuated it for it"
            checked += 1
    for name, zone in report.get("zones", {}).items():
        for g, by in zone["covered_by"].items():
            for c, rs in by.items():
                assert c in served[g] and all(c in robots[r.lower()] for r in rs), (name, g, c)
    return checked
