"""map.png: the map cropped to its known area and upscaled, the legend beside it (never on a
map pixel), goals in the colour of the robot assigned them, routes with their order, starts,
hidden and unfeasible goals; text in Pillow's TrueType font."""

from __future__ import annotations

import numpy as np
import pytest
from actmap.render import (
    OBSTACLE,
    UNFEASIBLE,
    RobotLayer,
    _shade,
    draw_map,
    known_box,
    render_map,
    robot_colour,
    text_font,
)
from PIL import Image, ImageDraw, ImageFont


def _room(h: int = 60, w: int = 80, border: int = 0) -> np.ndarray:
    """A room with a wall down its middle; ``border`` rows/cols of obstacle around it (a ROS
    map's unknown frame)."""
    occ = np.ones((h + 2 * border, w + 2 * border), dtype=bool)
    occ[border : border + h, border : border + w] = False
    occ[border + 10 : border + h - 10, border + w // 2] = True
    return occ


def _upscaled(occ: np.ndarray, box: tuple[int, int, int, int], k: int) -> np.ndarray:
    r0, c0, r1, c1 = box
    grey = np.where(occ[r0:r1, c0:c1], OBSTACLE, 255).astype(np.uint8)
    return np.repeat(np.repeat(grey, k, axis=0), k, axis=1)


@pytest.mark.parametrize(("h", "w"), [(60, 80), (80, 60), (30, 200), (400, 60), (5, 5)])
def test_legend_covers_no_map_pixel(h: int, w: int) -> None:
    """The map part of the picture is exactly the cropped, upscaled map (nothing drawn on it
    here but the legend, which must not reach it), and the legend has ink."""
    occ = _room(h, w)
    names = ["scrubber", "inspector", "mop", "a-very-long-robot-name_2"]
    layers = [RobotLayer(None, (h // 2, 2 + i)) for i in range(len(names))]
    plain = draw_map(occ, layers, names=[], starts=False)
    drawn = draw_map(occ, layers, names=names, starts=False)
    y0, x0, y1, x1 = drawn.map_area
    ly0, lx0, ly1, lx1 = drawn.legend_area
    assert ly1 <= y0 or ly0 >= y1 or lx1 <= x0 or lx0 >= x1, "legend and map overlap"
    expected = _upscaled(occ, drawn.box, drawn.scale)
    map_part = drawn.image[y0:y1, x0:x1]
    np.testing.assert_array_equal(map_part, np.repeat(expected[..., None], 3, axis=2))
    np.testing.assert_array_equal(plain.image[y0:y1, x0:x1], map_part)
    legend = drawn.image[ly0:ly1, lx0:lx1]
    for i in range(len(names)):
        assert (legend == robot_colour(i)).all(axis=2).any(), f"robot {i}'s swatch missing"
    assert (legend.max(axis=2) < 60).sum() > 50  # the names' ink


def test_small_maps_are_upscaled_and_cropped_to_the_known_area() -> None:
    occ = _room(60, 80, border=40)
    drawn = draw_map(occ, [])
    r0, c0, r1, c1 = drawn.box
    assert (r0, c0, r1, c1) == known_box(occ, (), 2) == (38, 38, 102, 122)
    assert drawn.scale >= 8  # an 80 x 60 px map becomes several hundred px wide
    assert drawn.map_area[2:] == ((r1 - r0) * drawn.scale, (c1 - c0) * drawn.scale)
    big = draw_map(np.zeros((1500, 900), dtype=bool), [])
    assert big.scale == 1 and big.map_area[2:] == (1500, 900)
    # Nothing free: the whole map is drawn.
    assert known_box(np.ones((7, 9), dtype=bool)) == (0, 0, 7, 9)


def test_assignment_routes_starts_hidden_and_unfeasible_are_drawn(tmp_path) -> None:
    occ = _room(60, 80)
    goals0, goals1 = [(5, 5), (5, 15), (15, 5)], [(45, 65), (55, 75)]
    layers = [
        RobotLayer(None, (30, 10), [(30, 10), (30, 30), (5, 30)], goals=goals0),
        RobotLayer(None, (30, 60), [(30, 60), (50, 60)], [(25, 75)], goals=goals1),
    ]
    drawn = render_map(tmp_path / "m.png", occ, layers, [(55, 5)], ["a", "b"], spacing=10)
    with Image.open(tmp_path / "m.png") as png:
        assert png.format == "PNG" and png.size == drawn.image.shape[1::-1]
        np.testing.assert_array_equal(np.asarray(png.convert("RGB")), drawn.image)
    image = drawn.image

    def at(p: tuple[float, float]) -> np.ndarray:
        y, x = (int(round(v)) for v in drawn.at(*p))
        return image[y, x]

    for i, goals in enumerate((goals0, goals1)):
        for g in goals:
            assert tuple(at(g)) == robot_colour(i), (i, g)
        assert tuple(at(layers[i].start)) == robot_colour(i)  # the start disk
    # The routes: darker towards their end (light-to-dark order), robot 0's colours.
    first, last = at((30, 13)), at((8, 30))
    assert first.sum() > last.sum() and tuple(first) != (255, 255, 255)
    assert tuple(last) == _shade(robot_colour(0), 0.65)
    # A hidden goal's hollow square (darkened colour) and an unfeasible goal's cross.
    y, x = (int(round(v)) for v in drawn.at(25, 75))
    ring = image[y - 30 : y + 31, x - 30 : x + 31]
    assert (ring == _shade(robot_colour(1), 0.5)).all(axis=2).any()
    assert tuple(at((55, 5))) == UNFEASIBLE


def test_actuation_spaces_are_blended_when_given() -> None:
    occ = np.zeros((50, 60), dtype=bool)
    act = np.zeros_like(occ)
    act[:, :10] = True
    drawn = draw_map(occ, [RobotLayer(act, (40, 45))], scale=1, starts=False)
    y, x = (int(v) for v in drawn.at(30, 5))
    blend = tuple(int(v) for v in 0.55 * 255 + 0.45 * np.array(robot_colour(0)))
    assert tuple(drawn.image[y, x]) == blend
    y, x = (int(v) for v in drawn.at(30, 30))
    assert tuple(drawn.image[y, x]) == (255, 255, 255)


def test_text_is_drawn_with_a_truetype_font() -> None:
    """The 3x5 glyphs drew E as S and M as H; a TrueType font tells them apart."""
    font = text_font(16)
    assert isinstance(font, ImageFont.FreeTypeFont)
    masks = {}
    for ch in "ESMH":
        img = Image.new("L", (20, 24), 0)
        ImageDraw.Draw(img).text((2, 2), ch, fill=255, font=font)
        masks[ch] = np.asarray(img) > 128
    assert (masks["E"] != masks["S"]).sum() > 10 and (masks["M"] != masks["H"]).sum() > 10


def test_a_goal_of_two_robots_shows_both_colours() -> None:
    """A goal in two robots' lists (two (goal, capability) units, actmap.capabilities): the
    first robot's square, the second's colour inside it; a goal of one robot is one square."""
    occ = _room(60, 80)
    shared, alone = (30, 40), (30, 20)
    layers = [
        RobotLayer(None, (10, 10), goals=[shared, alone]),
        RobotLayer(None, (50, 70), goals=[shared]),
    ]
    drawn = draw_map(occ, layers, spacing=10, scale=4, routes=False, starts=False)
    y0, x0, _, _ = drawn.map_area
    r0, c0 = drawn.box[:2]

    def at(row: int, col: int, dy: int = 0) -> tuple[int, ...]:
        y = y0 + (row - r0) * drawn.scale + drawn.scale // 2 + dy
        x = x0 + (col - c0) * drawn.scale + drawn.scale // 2
        return tuple(int(v) for v in drawn.image[y, x])

    half = int(round(10 * 4 * 0.22))
    assert at(*shared) == robot_colour(1)  # the inner square
    assert at(*shared, dy=half) == robot_colour(0)  # the outer square's edge
    assert at(*alone) == robot_colour(0) == at(*alone, dy=half)
