"""The report picture ``map.png``: who covers what, and in which order.

The map is cropped to its known area (the free pixels' bounding box and a margin: a ROS map's
unknown border is loaded as obstacle and says nothing) and upscaled by a whole factor, so that an
80 x 60 px map is as readable as a warehouse. On it, per robot in its colour: the goals it was
assigned (filled squares), its route (thick, light at the start to dark at the end, with arrow
heads), its start (a disk with a black rim); the goals nobody reaches are dark-red crosses and
those a robot's line of sight hides from it (``RobotLayer.hidden``) hollow squares in its colour,
darkened. The legend (each robot's colour, name and goal count, then the symbols used) sits in
a panel beside the map, never on it. Zones (``ZoneLayer``) are outlined in their kind's colour
(cover green, skip grey, keepout red, keepout also tinted red). ``actmap actuation`` draws the
actuation spaces instead (``RobotLayer.actuation``), blended in the robots' colours.

Pillow draws the lines and the text (its bundled TrueType font, ``ImageFont.load_default``) and
writes the PNG; it is imported when a picture is drawn, so that a run without it still writes
every other file (``actmap.drawings``).
"""

from __future__ import annotations

import colorsys
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "RobotLayer",
    "ZoneLayer",
    "MapPicture",
    "draw_map",
    "render_map",
    "robot_colour",
    "known_box",
    "world_to_pixel_affine",
    "text_font",
    "blocks_any",
]

# Distinguishable colours (Tableau 10), cycled for larger teams.
_PALETTE = np.array(
    [
        (31, 119, 180),
        (255, 127, 14),
        (44, 160, 44),
        (214, 39, 40),
        (148, 103, 189),
        (140, 86, 75),
        (227, 119, 194),
        (127, 127, 127),
        (188, 189, 34),
        (23, 190, 207),
    ],
    dtype=np.float64,
)
OBSTACLE = 70  # grey level of an obstacle pixel
UNFEASIBLE = (150, 0, 0)
PENDING = (200, 200, 200)  # a goal nobody was assigned (a failed run), or not yet actuated
ZONE_INK = {"cover": (30, 130, 60), "skip": (110, 110, 110), "keepout": (200, 30, 30)}
_TARGET_SIDE = 900  # small maps are upscaled until their longer side reaches about this
_MAX_SCALE = 12


def robot_colour(index: int) -> tuple[int, int, int]:
    """The colour of the ``index``-th robot: Tableau 10, then hues a golden angle apart (a
    fleet of 40 gets 40 colours, not 10 repeated four times)."""
    if index < len(_PALETTE):
        c = _PALETTE[index]
        return int(c[0]), int(c[1]), int(c[2])
    h = (0.13 + index * 0.61803398875) % 1.0
    v = 0.62 + 0.18 * ((index * 7) % 3) / 2
    r, g, b = colorsys.hsv_to_rgb(h, 0.75, v)
    return int(r * 255), int(g * 255), int(b * 255)


def _shade(colour: Sequence[float], f: float) -> tuple[int, int, int]:
    """``colour`` towards white (f < 0: -f of the way) or darkened (f > 0: times 1 - f)."""
    c = np.asarray(colour, dtype=np.float64)
    out = c + (255 - c) * -f if f < 0 else c * (1 - f)
    r, g, b = np.clip(out, 0, 255).astype(int).tolist()
    return r, g, b


@dataclass
class RobotLayer:
    """What to draw of one robot: its actuation space (bool mask; None in a run's picture,
    which shows the assignment), start pixel, path (``(row, col)`` pixels visited in order),
    the goal centres its line of sight hides (reached by its disk, not by what it sees) and the
    centres of the goals it was assigned."""

    actuation: np.ndarray | None
    start: tuple[int, int]
    path: Sequence[tuple[int, int]] = field(default_factory=list)
    hidden: Sequence[tuple[int, int]] = field(default_factory=list)
    goals: Sequence[tuple[int, int]] = field(default_factory=list)


def known_box(occupied: np.ndarray, points: Sequence[tuple[int, int]] = (), margin: int = 2):
    """``(r0, c0, r1, c1)``, the part of the map worth drawing: the bounding box of its free
    pixels and of ``points``, grown by ``margin`` and clipped (the whole map when nothing is
    free)."""
    occ = np.asarray(occupied, dtype=bool)
    h, w = occ.shape
    rows = np.flatnonzero(~occ.all(axis=1))
    cols = np.flatnonzero(~occ.all(axis=0))
    if not len(rows):
        return 0, 0, h, w
    r0, r1, c0, c1 = int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1
    if len(points):
        pts = np.asarray(points, dtype=np.int64).reshape(-1, 2)
        r0, r1 = min(r0, int(pts[:, 0].min())), max(r1, int(pts[:, 0].max()) + 1)
        c0, c1 = min(c0, int(pts[:, 1].min())), max(c1, int(pts[:, 1].max()) + 1)
    return max(0, r0 - margin), max(0, c0 - margin), min(h, r1 + margin), min(w, c1 + margin)


def blocks_any(mask: np.ndarray, step: int) -> np.ndarray:
    """``mask`` at every ``step``-th pixel, a block True when any of its pixels is (a thin
    wall stays a wall); the last blocks are padded with True."""
    m = np.asarray(mask, dtype=bool)
    if step <= 1:
        return m
    h, w = m.shape
    pad = np.ones((-(-h // step) * step, -(-w // step) * step), dtype=bool)
    pad[:h, :w] = m
    return pad.reshape(pad.shape[0] // step, step, pad.shape[1] // step, step).any(axis=(1, 3))


def world_to_pixel_affine(occupancy: Any) -> tuple[np.ndarray, np.ndarray]:
    """``(m, origin)`` with fractional pixel ``(row, col) = m @ ((x, y) - origin)``, integers
    at pixel centres: the inverse of ``pixels_to_world``, which any yaw of the map keeps
    affine (unlike ``world_to_pixel``, which floors to the pixel holding the point)."""
    p = np.asarray(occupancy.pixels_to_world(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])))
    a = np.stack([p[1] - p[0], p[2] - p[0]], axis=1)  # world = p0 + a @ (row, col)
    return np.linalg.inv(a), p[0].copy()


@dataclass
class MapPicture:
    """A drawn picture and where the map lies in it: map pixel ``(row, col)`` of the crop
    ``box`` = ``(r0, c0, r1, c1)`` covers picture rows ``y0 + (row - r0) * scale`` onwards
    (``scale`` picture px per map px), ``map_area`` = ``(y0, x0, y1, x1)``; the legend lies in
    ``legend_area`` (same form), disjoint from it; ``free_y`` is the first row of the panel
    below the legend (the animation writes its clock there)."""

    image: np.ndarray
    scale: int
    box: tuple[int, int, int, int]
    map_area: tuple[int, int, int, int]
    legend_area: tuple[int, int, int, int]
    free_y: int
    font_size: int

    def at(self, row: float, col: float) -> tuple[float, float]:
        """Picture ``(y, x)`` of the centre of map pixel ``(row, col)`` (fractions allowed)."""
        y0, x0 = self.map_area[:2]
        return (
            y0 + (row - self.box[0] + 0.5) * self.scale,
            x0 + (col - self.box[1] + 0.5) * self.scale,
        )


def text_font(size: int) -> Any:
    """Pillow's bundled TrueType font at ``size`` px (the pictures' one font)."""
    from PIL import ImageFont

    return ImageFont.load_default(size=size)  # a TrueType font at any size since Pillow 10.1


def _base(occ: np.ndarray, masks: Sequence[np.ndarray]) -> np.ndarray:
    """The cropped map as uint8 RGB: obstacles grey, free white, actuation spaces blended in
    (``0.55 * pixel + 0.45 * colour`` per robot holding the pixel, in order)."""
    image = np.where(occ[..., None], float(OBSTACLE), 255.0) * np.ones(3)
    for i, mask in enumerate(masks):
        m = np.asarray(mask, dtype=bool)
        image[m] = 0.55 * image[m] + 0.45 * np.asarray(robot_colour(i), dtype=np.float64)
    return np.clip(image, 0, 255).astype(np.uint8)


@dataclass(frozen=True)
class ZoneLayer:
    """A zone as map.png draws it: its kind (``cover``, ``skip`` or ``keepout``) and its pixels
    (an (H, W) bool mask of the map)."""

    kind: str
    pixels: np.ndarray


def _draw_zones(
    image: np.ndarray, zones: Sequence[ZoneLayer], box: tuple[int, ...], k: int
) -> None:
    """Keepout tinted red, then every zone's edge pixels (in the zone, a 4-neighbour not) in its
    kind's colour, on the upscaled picture ``image`` of the crop ``box`` (r0, c0, r1, c1)."""
    r0, c0, r1, c1 = box
    for zone in zones:
        m = np.asarray(zone.pixels, dtype=bool)[r0:r1, c0:c1]
        ink = np.asarray(ZONE_INK.get(zone.kind, (0, 0, 0)), dtype=np.float64)
        if zone.kind == "keepout":
            big = np.repeat(np.repeat(m, k, axis=0), k, axis=1)
            image[big] = (0.7 * image[big] + 0.3 * ink).astype(np.uint8)
        padded = np.pad(m, 1, constant_values=False)
        inner = padded[:-2, 1:-1] & padded[2:, 1:-1] & padded[1:-1, :-2] & padded[1:-1, 2:]
        edge = np.repeat(np.repeat(m & ~inner, k, axis=0), k, axis=1)
        image[edge] = ink.astype(np.uint8)


def _squares(image: np.ndarray, centres: np.ndarray, half: int, colour: Sequence[int]) -> None:
    """Filled squares of side ``2 * half + 1`` around picture points ``centres`` (N x 2 y, x),
    clipped to the image; numpy for all at once (50,000 goals take milliseconds)."""
    if not len(centres):
        return
    h, w = image.shape[:2]
    d = np.arange(-half, half + 1)
    dy, dx = np.meshgrid(d, d, indexing="ij")
    ys = (centres[:, 0:1] + dy.reshape(1, -1)).ravel()
    xs = (centres[:, 1:2] + dx.reshape(1, -1)).ravel()
    keep = (ys >= 0) & (ys < h) & (xs >= 0) & (xs < w)
    image[ys[keep], xs[keep]] = colour


def _legend_rows(names: Sequence[str], layers: Sequence[RobotLayer]) -> list[tuple[str, str, int]]:
    """One legend row per robot: its name, and its goal count when goals are drawn."""
    counts = any(len(layer.goals) for layer in layers)
    rows = []
    for i, name in enumerate(names):
        n = len(layers[i].goals) if i < len(layers) else 0
        rows.append(("robot", f"{name}: {n} goal{'' if n == 1 else 's'}" if counts else name, i))
    return rows


def draw_map(
    occupied: np.ndarray,
    robots: Sequence[RobotLayer],
    unfeasible: Sequence[tuple[int, int]] = (),
    names: Sequence[str] = (),
    *,
    spacing: int | None = None,
    scale: int | None = None,
    goal_colours: bool = True,
    routes: bool = True,
    starts: bool = True,
    pending: Sequence[tuple[int, int]] = (),
    notes: Sequence[str] = (),
    zones: Sequence[ZoneLayer] = (),
) -> MapPicture:
    """Draws the picture (see the module docstring) and returns it with its geometry.

    ``spacing`` (the waypoint spacing, px) sizes the goal squares; ``scale`` (picture px per
    map px) defaults to a whole factor that brings the longer side of the crop near 900 px
    (1 for maps larger than that). ``goal_colours`` False draws every goal in the pending grey
    (the animation's first frame); ``routes`` and ``starts`` False leave the routes and the
    start disks out; ``pending`` are goals nobody was assigned (light grey); ``notes`` are
    extra lines at the end of the legend; ``zones`` are drawn under the goals."""
    from PIL import Image, ImageDraw

    occ = np.asarray(occupied, dtype=bool)
    points: list[tuple[int, int]] = [tuple(map(int, layer.start)) for layer in robots]
    margin = max(2, int(spacing or 0) // 2 + 1)
    r0, c0, r1, c1 = known_box(occ, points, margin)
    ch, cw = r1 - r0, c1 - c0
    k = int(scale) if scale else max(1, min(_MAX_SCALE, _TARGET_SIDE // max(ch, cw)))
    masks = [layer.actuation[r0:r1, c0:c1] for layer in robots if layer.actuation is not None]
    base = _base(occ[r0:r1, c0:c1], masks if len(masks) == len(robots) else [])
    mapimg = np.repeat(np.repeat(base, k, axis=0), k, axis=1)
    _draw_zones(mapimg, zones, (r0, c0, r1, c1), k)
    mh, mw = mapimg.shape[:2]
    sp = max(1, int(spacing or 1))
    half = max(1, int(round(sp * k * 0.22)))
    line = max(2, min(8, int(round(k * 0.6)) + 1))

    def picture(pts: Sequence[Sequence[float]]) -> np.ndarray:
        a = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        return np.rint((a - (r0, c0) + 0.5) * k - 0.5).astype(np.int64)

    # Goals: assigned ones in their robot's colour, over the map.
    if len(pending):
        _squares(mapimg, picture(pending), half, PENDING)
    # A goal in two robots' lists (a (goal, capability) unit each: actmap.capabilities) keeps
    # the first robot's square, the later robot's colour inside it, so both show.
    drawn: set[tuple[float, ...]] = set()
    for i, layer in enumerate(robots):
        if len(layer.goals):
            ink = robot_colour(i) if goal_colours else PENDING
            keys = [tuple(float(v) for v in g) for g in layer.goals]
            seen = np.asarray([key in drawn for key in keys], dtype=bool)
            goals = np.asarray(layer.goals, dtype=np.float64).reshape(-1, 2)
            _squares(mapimg, picture(goals[~seen]), half, ink)
            _squares(mapimg, picture(goals[seen]), half // 2, ink)
            drawn.update(keys)
    img = Image.fromarray(mapimg)
    draw = ImageDraw.Draw(img)
    # Routes: light (start) to dark (end) in a few dozen runs of one colour each (a driven
    # path has thousands of points), arrow heads spaced along the way.
    for i, layer in enumerate(robots if routes else ()):
        pts = _picture_points(layer.path, (r0, c0), k)
        if len(pts) < 2:
            continue
        light, dark = _shade(robot_colour(i), -0.2), _shade(robot_colour(i), 0.65)
        n = len(pts) - 1
        runs = min(n, 48)
        cut = np.rint(np.linspace(0, n, runs + 1)).astype(int)
        for c in range(runs):
            a, b = int(cut[c]), int(cut[c + 1])
            if b > a:
                ink = _ramp(light, dark, c / max(1, runs - 1))
                xy = [(float(x), float(y)) for y, x in pts[a : b + 1]]
                draw.line(xy, fill=ink, width=line, joint="curve")
        cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
        total = float(cum[-1])
        gap = max(12.0 * line, total / 12)
        for d in np.arange(gap / 2, total - gap / 3, gap):
            ahead, behind = _along(pts, cum, d + line), _along(pts, cum, d - line)
            ink = _ramp(light, dark, d / total)
            (y, x), (dy, dx) = _along(pts, cum, d), ahead - behind
            _arrow(draw, x, y, dx, dy, 2.2 * line + 2, _shade(ink, 0.3))
    # Hidden goals (hollow, darkened) and unfeasible ones (crosses), on top.
    ring = max(1, k // 4)
    for i, layer in enumerate(robots):
        ink = _shade(robot_colour(i), 0.5)
        for y, x in picture(layer.hidden).tolist():
            h2 = half + 2
            draw.rectangle([x - h2, y - h2, x + h2, y + h2], outline=ink, width=ring)
    for y, x in picture(unfeasible).tolist():
        h2 = half + 2
        draw.line([(x - h2, y - h2), (x + h2, y + h2)], fill=UNFEASIBLE, width=ring + 1)
        draw.line([(x - h2, y + h2), (x + h2, y - h2)], fill=UNFEASIBLE, width=ring + 1)
    # Starts, last so that nothing hides them.
    disk = max(6, 2 * line, int(round(k * 0.8)))
    for i, layer in enumerate(robots if starts else ()):
        y, x = picture([layer.start])[0].tolist()
        draw.ellipse([x - disk, y - disk, x + disk, y + disk], fill=robot_colour(i), outline=0)
    mapimg = np.asarray(img)

    # The legend panel: beside the map when the map is tall, below it when it is wide.
    fsize = max(12, min(22, int(round(max(mh, mw) / 45))))
    font = text_font(fsize)
    rows = _legend_rows(names, robots)
    keys = []
    if routes and any(len(layer.path) > 1 for layer in robots):
        keys.append(("route", "route: light = first, dark = last"))
    if robots and starts:
        keys.append(("start", "start"))
    if len(unfeasible):
        keys.append(("cross", f"unfeasible: {len(unfeasible)} goals nobody reaches"))
    if any(len(layer.hidden) for layer in robots):
        keys.append(("square", "hidden from its line of sight"))
    for kind, text in (
        ("cover", "cover zone: goals only inside"),
        ("skip", "skip zone: no goals"),
        ("keepout", "keepout: no driving"),
    ):
        if any(z.kind == kind for z in zones):
            keys.append((kind, text))
    lines = [text for _, text, _ in rows] + [text for _, text in keys] + list(notes)
    pad, step = fsize // 2 + 2, int(fsize * 1.45)
    sw = fsize  # swatch side
    text_w = max((int(font.getlength(t)) for t in lines), default=0)
    panel_w = pad * 3 + sw + text_w
    panel_h = pad * 2 + step * len(lines) + step * 2  # two spare lines (the animation's clock)
    beside = mw <= 1.6 * mh
    if beside:
        size = (max(mh, panel_h), mw + panel_w)
        legend_area = (0, mw, panel_h, mw + panel_w)
    else:
        size = (mh + panel_h, max(mw, panel_w))
        legend_area = (mh, 0, mh + panel_h, panel_w)
    canvas = Image.new("RGB", (size[1], size[0]), (255, 255, 255))
    canvas.paste(Image.fromarray(mapimg), (0, 0))
    draw = ImageDraw.Draw(canvas)
    ly, lx = legend_area[0] + pad, legend_area[1] + pad
    for _, text, index in rows:
        colour = robot_colour(index)
        draw.rectangle([lx, ly, lx + sw, ly + sw], fill=colour, outline=0)
        draw.text((lx + sw + pad, ly + sw // 2), text, fill=0, font=font, anchor="lm")
        ly += step
    for kind, text in keys:
        cx, cy, r = lx + sw // 2, ly + sw // 2, sw // 2
        if kind == "route":
            draw.line([(lx, cy), (lx + sw, cy)], fill=(150, 150, 150), width=max(2, line))
            _arrow(draw, lx + sw * 0.6, cy, 1, 0, sw * 0.5, (60, 60, 60))
        elif kind == "start":
            draw.ellipse([cx - r, cy - r, cx + r, cy + r], fill=(200, 200, 200), outline=0)
        elif kind == "cross":
            draw.line([(lx, ly), (lx + sw, ly + sw)], fill=UNFEASIBLE, width=2)
            draw.line([(lx, ly + sw), (lx + sw, ly)], fill=UNFEASIBLE, width=2)
        elif kind in ZONE_INK:
            draw.rectangle([lx, ly, lx + sw, ly + sw], outline=ZONE_INK[kind], width=3)
        else:
            draw.rectangle([lx, ly, lx + sw, ly + sw], outline=(60, 60, 60), width=2)
        draw.text((lx + sw + pad, cy), text, fill=0, font=font, anchor="lm")
        ly += step
    for text in notes:
        draw.text((lx, ly + sw // 2), text, fill=0, font=font, anchor="lm")
        ly += step
    return MapPicture(
        np.asarray(canvas),
        k,
        (r0, c0, r1, c1),
        (0, 0, mh, mw),
        legend_area,
        ly,
        fsize,
    )


def _picture_points(path: Sequence[Sequence[float]], corner: tuple[int, int], k: int) -> np.ndarray:
    """Map pixels (fractions allowed) as picture (y, x) floats: pixel centres at the centres
    of their k x k blocks."""
    a = np.asarray(path, dtype=np.float64).reshape(-1, 2)
    return (a - corner + 0.5) * k - 0.5


def _ramp(light: Sequence[int], dark: Sequence[int], f: float) -> tuple[int, int, int]:
    r, g, b = (int(round(a + (z - a) * f)) for a, z in zip(light, dark))
    return r, g, b


def _along(pts: np.ndarray, cum: np.ndarray, d: float) -> np.ndarray:
    """The point at distance ``d`` along the polyline ``pts`` (clamped to its ends)."""
    d = min(max(d, 0.0), float(cum[-1]))
    i = int(np.clip(np.searchsorted(cum, d, side="right") - 1, 0, len(pts) - 2))
    span = cum[i + 1] - cum[i]
    f = (d - cum[i]) / span if span > 0 else 0.0
    return pts[i] + (pts[i + 1] - pts[i]) * f


def _arrow(draw: Any, x: float, y: float, dx: float, dy: float, size: float, fill: Any) -> None:
    """A filled arrow head at ``(x, y)`` pointing along ``(dx, dy)``."""
    n = math.hypot(dx, dy)
    if n == 0:
        return
    ux, uy = dx / n, dy / n
    tip = (x + ux * size * 0.6, y + uy * size * 0.6)
    back = (x - ux * size * 0.4, y - uy * size * 0.4)
    left = (back[0] - uy * size * 0.45, back[1] + ux * size * 0.45)
    right = (back[0] + uy * size * 0.45, back[1] - ux * size * 0.45)
    draw.polygon([tip, left, right], fill=fill)


def render_map(
    path: str | Path | None,
    occupied: np.ndarray,
    robots: Sequence[RobotLayer],
    unfeasible: Sequence[tuple[int, int]] = (),
    names: Sequence[str] = (),
    **options: Any,
) -> MapPicture:
    """Draws the picture (``draw_map``; ``options`` are its keywords), writes it to ``path``
    as PNG (unless None) and returns it."""
    drawn = draw_map(occupied, robots, unfeasible, names, **options)
    if path is not None:
        from PIL import Image

        Image.fromarray(drawn.image).save(Path(path), format="PNG")
    return drawn
