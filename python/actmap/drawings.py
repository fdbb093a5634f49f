"""The run's pictures and page (``map.png``, ``animation.gif``, ``report.html``), each drawn
on its own: a picture that cannot be drawn (Pillow missing, no schedule to play back, a bug)
never loses the run. Its file is left out, the others are still written, and what was not
drawn and why goes to report.json's ``not_drawn`` (``{"animation.gif": "reason"}``), from
which ``actmap run`` takes its exit status (``cli.EXIT_NOT_DRAWN``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from .map_areas import MapAreas
from .render import RobotLayer, ZoneLayer, render_map, world_to_pixel_affine
from .report_html import write_report_html

__all__ = ["PICTURES", "draw_run_pictures", "drawn_or_reason", "driven_paths"]

PICTURES = ("map.png", "animation.gif", "report.html")


def drawn_or_reason(target: Path, draw: Callable[[Path], Any]) -> str | None:
    """Calls ``draw(target)``; None when it worked, else the reason (and no half file).
    Ctrl-C and other BaseExceptions are not a picture's failure: they propagate."""
    try:
        draw(target)
    except ImportError as err:
        target.unlink(missing_ok=True)
        if (err.name or "").split(".")[0] == "PIL":
            return f"needs Pillow, which is not installed ({err}): pip install 'Pillow>=10.1'"
        return f"ImportError: {err}"
    except Exception as err:  # any failure of drawing: the run's files matter more
        target.unlink(missing_ok=True)
        return f"{type(err).__name__}: {err}"
    return None


def driven_paths(
    occupancy: Any, schedule: Mapping[str, Any]
) -> dict[str, list[tuple[float, float]]]:
    """Each robot's driven path in schedule.json (its navigate segments' points, in order) as
    fractional map pixels: what map.png draws as the route when there is a schedule, the same
    line as report.html's."""
    m, origin = world_to_pixel_affine(occupancy)
    out: dict[str, list[tuple[float, float]]] = {}
    for name, segments in (schedule.get("robots") or {}).items():
        points: list[list[float]] = []
        for seg in segments:
            if seg["kind"] == "navigate" and seg["path"]:
                pts = seg["path"] if not points else seg["path"][1:]
                points.extend(pts)
        if points:
            rc = (np.asarray(points, dtype=np.float64) - origin) @ m.T
            out[name] = [(float(r), float(c)) for r, c in rc]
    return out


def draw_run_pictures(
    folder: Path,
    result: Any,
    layers: list[RobotLayer],
    unfeasible: list[tuple[int, int]],
    schedule: Mapping[str, Any] | None,
    *,
    animate: bool,
) -> dict[str, str]:
    """Draws map.png, animation.gif (when ``animate``) and report.html (last, so that it can
    say what was not drawn) into ``folder``; returns ``{file: reason}`` of those not drawn.

    ``result`` is the run's MapmResult, ``layers`` and ``unfeasible`` what map.png shows (map
    pixels; each layer's path is replaced by the robot's driven path when there is a
    schedule), ``schedule`` the content of schedule.json (None without one)."""
    not_drawn: dict[str, str] = {}
    if schedule is not None:
        driven = driven_paths(result.occupancy, schedule)
        layers = [
            replace(layer, path=driven.get(r.name, layer.path))
            for r, layer in zip(result.robots, layers)
        ]
    names = [r.name for r in result.robots]
    spacing = int(getattr(result.scenario, "waypoint_spacing", 1) or 1)

    zones = zone_layers(result.geometry.areas)
    # With capabilities (actmap.capabilities): the units nobody can serve, by capability.
    missing: dict[str, int] = {}
    for unit in result.report.get("unfeasible_units") or ():
        missing[unit["capability"]] = missing.get(unit["capability"], 0) + 1
    notes = (
        [
            "unserved (goal, capability) units: "
            + ", ".join(f"{n} {c}" for c, n in sorted(missing.items()))
        ]
        if missing
        else []
    )

    def map_png(path: Path) -> None:
        render_map(
            path,
            result.occupancy.occupied,
            layers,
            unfeasible,
            names,
            spacing=spacing,
            zones=zones,
            notes=notes,
        )

    def animation(path: Path) -> None:
        from .animation import write_animation

        write_animation(path, result)

    steps: list[tuple[str, Callable[[Path], Any]]] = [("map.png", map_png)]
    if animate:
        steps.append(("animation.gif", animation))
    for name, draw in steps:
        reason = drawn_or_reason(folder / name, draw)
        if reason is not None:
            not_drawn[name] = reason
    paths = {r.name: [tuple(p) for p in layer.path] for r, layer in zip(result.robots, layers)}

    def page(path: Path) -> None:
        report = dict(result.report)
        if not_drawn:
            report["not_drawn"] = dict(not_drawn)
        write_report_html(
            path,
            result.occupancy,
            result.robots,
            report,
            schedule,
            paths=paths,
            zones=[(z.kind, z.pixels) for z in zones],
        )

    reason = drawn_or_reason(folder / "report.html", page)
    if reason is not None:
        not_drawn["report.html"] = reason
    return not_drawn


def zone_layers(areas: MapAreas | None) -> list[ZoneLayer]:
    """What map.png draws of a run's areas: each zone, then the keepout mask's pixels."""
    if areas is None:
        return []
    out = [ZoneLayer(z.kind, m) for z, m in zip(areas.zones, areas.zone_masks)]
    if areas.mask_keepout is not None:
        out.append(ZoneLayer("keepout", areas.mask_keepout))
    return out
