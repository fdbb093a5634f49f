"""``report.html``: the run in one self-contained page (no network: data, script and style
are inline).

It shows the map (cropped to its known area), each robot's assigned goals in its colour, its
route with arrow heads and its start, the unfeasible goals (red crosses) and the goals a
robot's line of sight hides (hollow squares); a time slider and a play button replay
``schedule.json`` with a clock: robots are disks of their true radius, goals turn to the full
colour of their robot when their actuation ends. Below: the run's key figures (validity,
makespan, bound, gap, seconds) and a table per robot (goals, distance, dwell, wait, finish).

Everything is drawn on canvases (the static map and goals once, the actuated goals
incrementally, the robots per frame), never one DOM node per goal, so that 40 robots and
50,000 goals stay responsive. The occupancy travels as run lengths, so that the page needs no
imaging package. ``window.actmap`` in the page holds what is drawn (time, robot positions in
world metres and pixels): the browser test reads it (tests/python/test_report_html.py).
"""

from __future__ import annotations

import html
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .render import blocks_any, known_box, robot_colour, world_to_pixel_affine

__all__ = ["report_data", "report_html", "write_report_html"]

_SCRIPT = Path(__file__).with_name("report_viewer.js")
_VIEW_SIDE = 1100  # canvas px of the longer side (upscaled up to 8x, downscaled as needed)


def _hex(rgb: Sequence[int]) -> str:
    return "#" + "".join(f"{int(v):02x}" for v in rgb)


def _mix(rgb: Sequence[int], f: float) -> tuple[int, int, int]:
    """Towards white by ``-f`` (f < 0) or darker by ``f``."""
    c = np.asarray(rgb, dtype=np.float64)
    out = c + (255 - c) * -f if f < 0 else c * (1 - f)
    r, g, b = np.clip(out, 0, 255).astype(int).tolist()
    return r, g, b


def _runs(occupied: np.ndarray) -> list[int]:
    """Run lengths of the row-major pixels, free first (a leading 0 when the first is an
    obstacle)."""
    flat = np.asarray(occupied, dtype=bool).ravel()
    if not len(flat):
        return []
    change = np.flatnonzero(flat[1:] != flat[:-1]) + 1
    bounds = np.concatenate([[0], change, [len(flat)]])
    runs = np.diff(bounds).tolist()
    return [0, *runs] if flat[0] else runs


def _world_to_pixel(occupancy: Any) -> dict[str, Any]:
    m, origin = world_to_pixel_affine(occupancy)
    return {"origin": origin.tolist(), "m": m.tolist()}


_KINDS = {"navigate": "n", "actuate": "a", "wait": "w"}


def _compact(segments: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """A robot's schedule.json segments as the page reads them, at about a third of their
    text (a 43,825-goal run's schedule is 10 MB, which the page would parse before drawing):

    - ``t1`` (1 ms) and ``t0``: each segment's start, or only the first one when every
      segment starts where the one before ended (``contiguous``);
    - ``kind``: one letter per segment (n, a, w);
    - ``xy``: the points (x, y pairs at 1 mm) one after the other, a segment that starts at
      the point where the last one ended sharing it (``shared``: one 0/1 letter each);
      segment i's points run from index ``b[i - 1]`` (shared) or ``b[i - 1] + 1`` to
      ``b[i]``."""
    xy: list[float] = []
    b: list[int] = []
    shared = []
    last: list[float] | None = None
    for seg in segments:
        pts = np.round(np.asarray(seg["path"], dtype=np.float64).reshape(-1, 2), 3).tolist()
        share = bool(pts) and last is not None and pts[0] == last
        for x, y in pts[1:] if share else pts:
            xy += [x, y]
        shared.append("1" if share else "0")
        b.append(len(xy) // 2 - 1)
        last = xy[-2:] if xy else None
    t0 = [round(float(s["t0"]), 3) for s in segments]
    t1 = [round(float(s["t1"]), 3) for s in segments]
    contiguous = all(t0[i] == t1[i - 1] for i in range(1, len(t0)))
    return {
        "t0": t0[:1] if contiguous else t0,
        "contiguous": contiguous,
        "t1": t1,
        "kind": "".join(_KINDS.get(s["kind"], "w") for s in segments),
        "shared": "".join(shared),
        "b": b,
        "xy": xy,
    }


def _number(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value) if math.isfinite(value) else None


def report_data(
    occupancy: Any,
    robots: Sequence[Any],
    report: Mapping[str, Any],
    schedule: Mapping[str, Any] | None = None,
    *,
    paths: Mapping[str, Sequence[tuple[int, int]]] | None = None,
    zones: Sequence[tuple[str, np.ndarray]] = (),
) -> dict[str, Any]:
    """What the page draws, as plain JSON values (see ``write_report_html``)."""
    occ = np.asarray(occupancy.occupied, dtype=bool)
    res = float(occupancy.resolution)
    waypoints: Mapping[str, Sequence[int]] = report.get("waypoints") or {}
    names = list(waypoints)
    index = {n: i for i, n in enumerate(names)}
    pixels = np.asarray([waypoints[n] for n in names], dtype=np.int64).reshape(-1, 2)
    starts = [tuple(int(v) for v in r.start) for r in robots]
    r0, c0, r1, c1 = known_box(occ, starts, 2)
    to_pixel = _world_to_pixel(occupancy)
    robot_index = {r.name: i for i, r in enumerate(robots)}
    owner = np.full(len(names), -1, dtype=np.int64)
    for name, goals in (report.get("assignment") or {}).items():
        if name in robot_index:
            for g in goals:
                if g in index:
                    owner[index[g]] = robot_index[name]
    unfeasible = np.zeros(len(names), dtype=bool)
    for g in report.get("unfeasible_goals") or []:
        if g in index:
            unfeasible[index[g]] = True
    hidden = [
        [robot_index[name], index[g]]
        for name, goals in ((report.get("line_of_sight") or {}).get("hidden_goals") or {}).items()
        if name in robot_index
        for g in goals
        if g in index
    ]
    done = np.full(len(names), -1.0)
    actuator = owner.copy()
    segments: dict[str, dict[str, Any]] = {}
    sched_robots = (schedule or {}).get("robots") or {}
    for name, segs in sched_robots.items():
        k = robot_index.get(name)
        if k is None:
            continue
        segments[name] = _compact(segs)
        for seg in segs:
            if seg["kind"] == "actuate":
                for g in seg.get("goals") or []:
                    i = index.get(g)
                    if i is not None and done[i] < 0:
                        done[i], actuator[i] = float(seg["t1"]), k
    metrics = report.get("robots") or {}
    team = []
    for k, robot in enumerate(robots):
        colour = robot_colour(k)
        start_world = occupancy.pixel_to_world(*starts[k])
        route = []  # with a schedule, the page draws the route from its navigate segments
        if robot.name not in segments and paths and robot.name in paths:
            route = [[float(r), float(c)] for r, c in paths[robot.name]]
        radius_m = robot.radius_m if robot.radius_m is not None else robot.radius * res
        entry = metrics.get(robot.name) or {}
        team.append(
            {
                "name": robot.name,
                "colour": _hex(colour),
                "light": _hex(_mix(colour, -0.6)),
                "dark": _hex(_mix(colour, 0.4)),
                "radius_m": float(radius_m),
                "start": list(starts[k]),
                "start_world": [float(start_world[0]), float(start_world[1])],
                "goals": int((owner == k).sum()),
                "route": route,
                "segments": segments.get(robot.name, _compact([])),
                "metrics": {
                    key: _number(entry.get(key))
                    for key in ("eta_s", "finish_s", "distance_m", "dwell_s", "wait_s")
                    if key in entry
                },
                "plan_length": _number(entry.get("plan_length")),
            }
        )
    bounds = report.get("bounds") or {}
    makespan_s = _number((schedule or {}).get("makespan_s"))
    figures = {
        "valid": bool(report.get("valid")),
        "reason": str(report.get("reason") or ""),
        "makespan": _number(report.get("makespan")),
        "bound": _number(bounds.get("makespan")),
        "gap": _number(report.get("gap")),
        "plan_length": _number(report.get("plan_length")),
        "length_bound": _number(bounds.get("length")),
        "makespan_s": _number(report.get("makespan_s")),
        "bound_s": _number(bounds.get("makespan_s")),
        "gap_s": _number(report.get("gap_s")),
        "schedule_ok": report.get("schedule_ok"),
        "schedule_reason": str(report.get("schedule_reason") or ""),
        "goals": _number(report.get("goals")),
        "unfeasible": int(unfeasible.sum()),
        "hidden": len(hidden),
        "not_drawn": dict(report.get("not_drawn") or {}),
    }
    # A map larger than the canvas travels at every step-th pixel (an obstacle anywhere in a
    # block keeps it): the canvas could not show more, and a 3000 x 3000 px map would cost
    # the page 9 M pixels to decode and scale.
    step = max(1, math.ceil(max(r1 - r0, c1 - c0) / _VIEW_SIDE))
    image = blocks_any(occ[r0:r1, c0:c1], step)
    config = report.get("config") or {}
    spacing = _number(config.get("waypoint_spacing")) or 1.0
    scale = _VIEW_SIDE / max(1, r1 - r0, c1 - c0)
    out = {
        "name": str(report.get("name") or ""),
        "strategy": str(config.get("strategy") or ""),
        "costs": str(config.get("costs") or ""),
        "resolution": res,
        "spacing": spacing,
        "view_scale": float(min(8.0, scale)),
        "makespan_s": makespan_s or 0.0,
        "map": {
            "box": [r0, c0, r1, c1],
            "width": c1 - c0,
            "height": r1 - r0,
            "step": step,
            "image": list(image.shape),
            "runs": _runs(image),
        },
        "world_to_pixel": to_pixel,
        "robots": team,
        "goals": {
            "rows": pixels[:, 0].tolist(),
            "cols": pixels[:, 1].tolist(),
            "owner": owner.tolist(),
            "actuator": actuator.tolist(),
            # Never later than the schedule's time (a goal shows actuated at most 1 ms early).
            "done": np.where(done < 0, -1.0, np.floor(done * 1000) / 1000).tolist(),
            "unfeasible": unfeasible.astype(int).tolist(),
        },
        "hidden": hidden,
        "figures": figures,
    }
    if zones:  # tinted under the goals, at the map's step (absent without zones)
        out["zones"] = [
            {"kind": kind, "runs": _runs(blocks_any(np.asarray(mask)[r0:r1, c0:c1], step))}
            for kind, mask in zones
        ]
    return out


_STYLE = """
body{font:14px/1.4 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:0;color:#222;
background:#f6f6f4}
header{padding:10px 18px;background:#24323f;color:#fff}
header h1{font-size:19px;margin:0}
header .sub{opacity:.8;font-size:13px}
main{padding:12px 18px;display:grid;grid-template-columns:minmax(0,1fr) 440px;gap:16px}
@media (max-width:1100px){main{grid-template-columns:1fr}}
.card{background:#fff;border:1px solid #ddd;border-radius:6px;padding:10px 12px}
#view{max-width:100%;max-height:calc(100vh - 150px);width:auto;height:auto;
image-rendering:pixelated;border:1px solid #ccc;
background:#fff;display:block}
.controls{display:flex;gap:10px;align-items:center;flex-wrap:wrap;margin:8px 0}
#time{flex:1;min-width:200px}
#clock{font-variant-numeric:tabular-nums;min-width:22em}
button{font:inherit;padding:3px 10px}
.figs{display:grid;grid-template-columns:auto auto;gap:2px 12px}
.figs dt{color:#555}.figs dd{margin:0;font-variant-numeric:tabular-nums;text-align:right}
.figs dd.wide{grid-column:1 / span 2;text-align:left;overflow-wrap:anywhere;margin-bottom:4px}
.bad{color:#a00;font-weight:600}.ok{color:#070;font-weight:600}
table{border-collapse:collapse;width:100%;font-variant-numeric:tabular-nums}
th,td{padding:3px 6px;border-bottom:1px solid #eee;text-align:right;white-space:nowrap}
th:first-child,td:first-child{text-align:left}
.sw{display:inline-block;width:11px;height:11px;border:1px solid #000;margin-right:6px;
vertical-align:-1px}
.key span{margin-right:14px;white-space:nowrap}
"""


def _fmt(value: float | None, digits: int = 1, unit: str = "") -> str:
    if value is None:
        return "–"
    text = f"{value:,.{digits}f}"
    return text + (f" {unit}" if unit else "")


def _figures_html(f: Mapping[str, Any]) -> str:
    rows = [
        (
            "valid",
            f'<span class="{"ok" if f["valid"] else "bad"}">{"yes" if f["valid"] else "no"}</span>',
        ),
    ]
    if f["reason"]:
        rows.append(("reason", html.escape(f["reason"])))
    rows += [
        ("makespan (steps)", _fmt(f["makespan"], 0)),
        ("lower bound (steps)", _fmt(f["bound"], 0)),
        ("gap (steps)", _fmt(f["gap"], 2)),
        ("plan length", _fmt(f["plan_length"], 0)),
        ("makespan (schedule)", _fmt(f["makespan_s"], 1, "s")),
    ]
    if f["bound_s"] is not None:
        rows.append(("lower bound (s)", _fmt(f["bound_s"], 1, "s")))
    if f["gap_s"] is not None:
        rows.append(("gap (s)", _fmt(f["gap_s"], 2)))
    ok = f["schedule_ok"]
    rows.append(
        (
            "schedule",
            '<span class="ok">collision-free</span>'
            if ok
            else f'<span class="bad">none</span> {html.escape(f["schedule_reason"])}',
        )
    )
    rows += [
        ("goals", _fmt(f["goals"], 0)),
        ("unfeasible goals", _fmt(float(f["unfeasible"]), 0)),
    ]
    if f["hidden"]:
        rows.append(("hidden by line of sight", _fmt(float(f["hidden"]), 0)))
    for name, why in f["not_drawn"].items():
        rows.append(
            (f"not drawn: {html.escape(name)}", f'<span class="bad">{html.escape(why)}</span>')
        )
    # Long texts (the reason, what was not drawn) take a line of their own under their name.
    items = [
        f'<dt>{k}</dt><dd></dd><dd class="wide">{v}</dd>'
        if k == "reason" or k.startswith("not drawn") or len(v) > 60
        else f"<dt>{k}</dt><dd>{v}</dd>"
        for k, v in rows
    ]
    return '<dl class="figs">' + "".join(items) + "</dl>"


def _table_html(team: Sequence[Mapping[str, Any]]) -> str:
    present = {k for r in team for k in r["metrics"]}
    cols = [("goals", None, 0, "")]
    cols += [
        (label, key, d, u)
        for label, key, d, u in (
            ("distance", "distance_m", 1, "m"),
            ("dwell", "dwell_s", 1, "s"),
            ("wait", "wait_s", 1, "s"),
            ("finish", "finish_s" if "finish_s" in present else "eta_s", 1, "s"),
        )
        if key in present or (label == "finish" and "eta_s" in present)
    ]
    head = "<tr><th>robot</th>" + "".join(f"<th>{c[0]}</th>" for c in cols) + "</tr>"
    body = []
    for r in team:
        swatch = f'<span class="sw" style="background:{r["colour"]}"></span>'
        cells = [f"<td>{swatch}{html.escape(r['name'])}</td>"]
        for _, key, d, u in cols:
            value = float(r["goals"]) if key is None else r["metrics"].get(key)
            cells.append(f"<td>{_fmt(value, d, u)}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    return f'<table id="robots">{head}{"".join(body)}</table>'


def report_html(
    occupancy: Any,
    robots: Sequence[Any],
    report: Mapping[str, Any],
    schedule: Mapping[str, Any] | None = None,
    *,
    paths: Mapping[str, Sequence[tuple[int, int]]] | None = None,
    zones: Sequence[tuple[str, np.ndarray]] = (),
) -> str:
    """The page's text (see ``write_report_html``)."""
    data = report_data(occupancy, robots, report, schedule, paths=paths, zones=zones)
    payload = json.dumps(data, separators=(",", ":"), allow_nan=False)
    # Inside <script>, "</" would end the element early: JSON allows the escaped slash.
    payload = payload.replace("</", "<\\/")
    script = _SCRIPT.read_text(encoding="utf-8").replace("</", "<\\/")
    title = html.escape(data["name"] or "actmap run")
    sub = html.escape(
        f"{len(robots)} robots · {data['figures']['goals'] or 0:,.0f} goals · strategy "
        f"{data['strategy'] or '?'}, costs {data['costs'] or '?'}"
    )
    no_schedule = (
        ""
        if data["makespan_s"]
        else (
            '<p class="bad">No schedule to replay: '
            + html.escape(data["figures"]["schedule_reason"] or "the run has none")
            + "</p>"
        )
    )
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}: actmap report</title><style>{_STYLE}</style></head>
<body><header><h1>{title}</h1><div class="sub">{sub}</div></header>
<main><section class="card">
<div class="controls"><button id="play" type="button">▶ play</button>
<input id="time" type="range" min="0" max="0" value="0" aria-label="time">
<span id="clock"></span>
<label>speed <select id="speed"><option value="fit">whole plan in 30 s</option>
<option value="1">1x</option><option value="10">10x</option><option value="60">60x</option>
<option value="300">300x</option></select></label>
<label><input id="show-routes" type="checkbox" checked> routes</label></div>
{no_schedule}<canvas id="view" width="1" height="1"></canvas>
<p class="key"><span>■ light: assigned, full colour: actuated</span><span>● start</span>
<span>line + arrows: route and its direction</span><span style="color:#960000">✕ unfeasible
</span><span>□ hidden from the robot's line of sight</span>{_zone_key(data)}</p></section>
<aside><div class="card"><h2 style="font-size:16px;margin:0 0 6px">Key figures</h2>
{_figures_html(data["figures"])}</div>
<div class="card" style="margin-top:12px"><h2 style="font-size:16px;margin:0 0 6px">Robots</h2>
{_table_html(data["robots"])}</div></aside></main>
<script id="actmap-data" type="application/json">{payload}</script>
<script>{script}</script></body></html>
"""


def _zone_key(data: Mapping[str, Any]) -> str:
    """The key's entries of the zone kinds the page tints (none without zones)."""
    kinds = {z["kind"] for z in data.get("zones", ())}
    tints = (
        ("cover", "#d8efd8", "cover zone"),
        ("skip", "#e0e0e0", "skip zone"),
        ("keepout", "#f0b4b4", "keepout: no driving"),
    )
    return "".join(
        f'<span><i class="sw" style="background:{colour}"></i>{text}</span>'
        for kind, colour, text in tints
        if kind in kinds
    )


def write_report_html(
    path: str | Path,
    occupancy: Any,
    robots: Sequence[Any],
    report: Mapping[str, Any],
    schedule: Mapping[str, Any] | None = None,
    *,
    paths: Mapping[str, Sequence[tuple[int, int]]] | None = None,
    zones: Sequence[tuple[str, np.ndarray]] = (),
) -> Path:
    """Writes ``report.html`` for a run and returns its path.

    ``occupancy`` is the run's :class:`actmap.OccupancyMap`, ``robots`` its
    :class:`actmap.RobotModel` list, ``report`` the content of report.json (``waypoints``,
    ``assignment``, ``unfeasible_goals``, ``line_of_sight``, ``robots``, ``bounds``, ...),
    ``schedule`` the content of schedule.json (None: nothing to replay) and ``paths`` each
    robot's route as map pixels, drawn when the schedule has none; ``zones`` (kind, (H, W)
    bool mask) are tinted on the map (cover green, skip grey, keepout red)."""
    out = Path(path)
    out.write_text(
        report_html(occupancy, robots, report, schedule, paths=paths, zones=zones),
        encoding="utf-8",
    )
    return out
