"""report.html in a real browser: headless Chromium (Debian's ``chromium`` and
``chromium-driver``, installed by scripts/bootstrap.sh) driven through Selenium. The page loads
without console messages, shows every robot, and its slider puts each robot where
schedule.json has it at that time (computed here from the file, independently of the page).
Without Chromium these tests fail: they never skip.
"""

from __future__ import annotations

import json
import math
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import actmap
import numpy as np
import pytest
import yaml
from actmap.render import blocks_any
from actmap.report_html import _runs, report_data, report_html
from conftest import DATA
from PIL import Image

CHROMIUM = "chromium"
CHROMEDRIVER = "chromedriver"


def _pocket_scenario(folder: Path) -> Path:
    """Two robots on a 40 x 60 px map: ``worker`` covers the room, ``idle`` stands in a closed
    pocket whose reach holds no goal centre, so it is assigned nothing (no schedule
    segments), the case that used to break the animation."""
    occ = np.zeros((40, 60), dtype=bool)
    occ[6, 6:15] = occ[14, 6:15] = occ[6:15, 6] = occ[6:15, 14] = True
    occ[20:34, 40] = True
    folder.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.where(occ, 0, 255).astype(np.uint8)).save(folder / "pocket.png")
    doc = {
        "name": "pocket",
        "map": "pocket.png",
        "resolution": 0.1,
        "waypoint_spacing": 10,
        "robots": [
            {"name": "worker", "radius": 0.2, "start": [3.05, 0.95]},
            {"name": "idle", "radius": 0.1, "start": [1.05, 2.95]},
        ],
    }
    path = folder / "pocket.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


RUNS = {
    "mutex-low": lambda tmp: DATA / "scenarios" / "mutex-low.yaml",
    "depot-los": lambda tmp: DATA / "scenarios" / "depot-los.yaml",
    "pocket": _pocket_scenario,
    "depot-zones": lambda tmp: DATA / "scenarios" / "depot-zones.yaml",
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    out = {}
    for name, scenario in RUNS.items():
        tmp = tmp_path_factory.mktemp(name)
        result = actmap.plan_scenario(scenario(tmp), out_dir=tmp / "out")
        assert result.valid, result.report["reason"]
        out[name] = result
    return out


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    binary, driver = shutil.which(CHROMIUM), shutil.which(CHROMEDRIVER)
    if binary is None or driver is None:
        pytest.fail(
            f"the report.html test needs Debian's chromium and chromium-driver ({CHROMIUM}: "
            f"{binary}, {CHROMEDRIVER}: {driver}): run scripts/bootstrap.sh"
        )
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    options = Options()
    options.binary_location = binary
    for arg in (
        "--headless=new",
        "--no-sandbox",  # root in CI
        "--disable-gpu",
        "--disable-dev-shm-usage",
        "--window-size=1400,1000",
    ):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    chrome = webdriver.Chrome(options=options, service=Service(driver))
    try:
        yield chrome
    finally:
        chrome.quit()


def _open(browser: Any, page: Path) -> dict[str, Any]:
    browser.get_log("browser")  # drop what an earlier page said
    browser.get(page.resolve().as_uri())
    ready = browser.execute_script("return !!(window.actmap && window.actmap.ready)")
    messages = browser.get_log("browser")
    assert not messages, f"console messages: {messages}"
    assert ready, "the page's script did not finish"
    return browser.execute_script("return window.actmap")


def _slide(browser: Any, t: float) -> dict[str, Any]:
    """Moves the slider as a user would (value + input event) and reads the drawn state."""
    return browser.execute_script(
        "const s = document.getElementById('time'); s.value = String(arguments[0]);"
        "s.dispatchEvent(new Event('input')); return window.actmap;",
        t,
    )


def _expected(segments: list[dict[str, Any]], t: float, rest: tuple[float, float]):
    """Where schedule.json puts a robot at ``t``: in the first segment ending at or after t,
    a navigate segment's path walked at constant speed, any other at its point; after the
    last segment, its last point; without segments, its start."""
    if not segments:
        return rest
    for seg in segments:
        if t <= seg["t1"]:
            path = [tuple(p) for p in seg["path"]]
            if seg["kind"] != "navigate" or len(path) < 2:
                return path[0]
            pieces = [math.dist(a, b) for a, b in zip(path, path[1:])]
            span = seg["t1"] - seg["t0"]
            along = sum(pieces) * (max(t, seg["t0"]) - seg["t0"]) / span if span > 0 else 1e300
            for (a, b), length in zip(zip(path, path[1:]), pieces):
                if along <= length:
                    f = along / length if length > 0 else 0.0
                    return (a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f)
                along -= length
            return path[-1]
    return tuple(segments[-1]["path"][-1])


@pytest.mark.parametrize("name", sorted(RUNS))
def test_page_loads_and_shows_every_robot(browser: Any, runs: dict[str, Any], name: str) -> None:
    result = runs[name]
    page = result.out_dir / "report.html"
    text = page.read_text()
    assert "http://" not in text and "https://" not in text and "<script src" not in text
    state = _open(browser, page)
    names = [r.name for r in result.robots]
    assert [r["name"] for r in state["robots"]] == names
    colours = browser.execute_script(
        "const c = document.getElementById('view').getContext('2d');"
        "return window.actmap.robots.map(r => Array.from("
        "c.getImageData(Math.round(r.cx), Math.round(r.cy), 1, 1).data).slice(0, 3));"
    )
    for i, got in enumerate(colours):  # each disk is drawn where the state says, in its colour
        want = np.array(actmap.render.robot_colour(i))
        assert np.abs(np.array(got) - want).max() < 40, (names[i], got, want.tolist())
    # The table has a row per robot.
    rows = browser.execute_script("return document.querySelectorAll('#robots tr').length")
    assert rows == len(names) + 1


@pytest.mark.parametrize("name", sorted(RUNS))
def test_slider_moves_robots_to_the_schedule(browser: Any, runs: dict[str, Any], name: str) -> None:
    result = runs[name]
    schedule = json.loads((result.out_dir / "schedule.json").read_text())
    occupancy = result.occupancy
    rest = {r.name: occupancy.pixel_to_world(*r.start) for r in result.robots}
    makespan = schedule["makespan_s"]
    bounds = sorted({s["t0"] for segs in schedule["robots"].values() for s in segs})
    rng = np.random.default_rng(3)
    times = [0.0, makespan, makespan * 0.37, *rng.uniform(0, makespan, 6).tolist()]
    times += [bounds[len(bounds) // 2], bounds[-1]]  # on segment boundaries
    _open(browser, result.out_dir / "report.html")
    for t in times:
        state = _slide(browser, t)
        assert state["t"] == pytest.approx(t, abs=1e-9)
        for robot in state["robots"]:
            want = _expected(schedule["robots"].get(robot["name"], []), t, rest[robot["name"]])
            got = (robot["x"], robot["y"])
            # The page has points at 1 mm and times at 1 ms (a pixel is 5 cm or more).
            assert got == pytest.approx(want, abs=2e-3), (name, robot["name"], t)
            # The drawn pixel is the one the map's transform gives for that point.
            row, col = occupancy.world_to_pixel(*got)
            assert (math.floor(robot["row"] + 0.5), math.floor(robot["col"] + 0.5)) == (row, col)
    # Goals take their robot's colour when actuated: all of them at the end, none at 0.
    actuated = {g for segs in schedule["robots"].values() for s in segs for g in s["goals"]}
    assert _slide(browser, makespan)["actuated"] == len(actuated)
    assert _slide(browser, 0.0)["actuated"] == 0


def test_page_without_a_schedule_still_loads(
    browser: Any, runs: dict[str, Any], tmp_path: Path
) -> None:
    result = runs["mutex-low"]
    report = dict(result.report, schedule_ok=False, schedule_reason="test: none found")
    page = tmp_path / "report.html"
    page.write_text(report_html(result.occupancy, result.robots, report, None))
    state = _open(browser, page)
    assert browser.execute_script("return document.getElementById('time').disabled")
    for robot, model in zip(state["robots"], result.robots):
        x, y = result.occupancy.pixel_to_world(*model.start)
        assert (robot["x"], robot["y"]) == pytest.approx((x, y))
    assert "test: none found" in browser.find_element("tag name", "body").text


def test_data_holds_the_run(runs: dict[str, Any]) -> None:
    """What the page is given: the cropped occupancy's run lengths decode to the map; every
    goal's owner is its robot in the assignment; unfeasible and hidden goals are the
    report's."""
    result = runs["depot-los"]
    report = result.report
    schedule = json.loads((result.out_dir / "schedule.json").read_text())
    data = report_data(result.occupancy, result.robots, report, schedule)
    r0, c0, r1, c1 = data["map"]["box"]
    crop = np.asarray(result.occupancy.occupied)[r0:r1, c0:c1]
    runs_ = data["map"]["runs"]
    assert data["map"]["step"] == 1 and data["map"]["image"] == list(crop.shape)
    decoded = np.repeat(np.arange(len(runs_)) % 2 == 1, runs_).reshape(crop.shape)
    np.testing.assert_array_equal(decoded, crop)
    big = np.zeros((5, 7), dtype=bool)
    big[1, 4] = True
    np.testing.assert_array_equal(blocks_any(big, 3), [[False, True, True], [True, True, True]])
    assert _runs(np.array([[True, True, False]])) == [0, 2, 1]
    names = list(report["waypoints"])
    robots = [r.name for r in result.robots]
    for robot, goals in report["assignment"].items():
        for g in goals:
            assert robots[data["goals"]["owner"][names.index(g)]] == robot
    unfeasible = {names[i] for i, u in enumerate(data["goals"]["unfeasible"]) if u}
    assert unfeasible == set(report["unfeasible_goals"])
    hidden = report["line_of_sight"]["hidden_goals"]
    assert sorted((robots[r], names[i]) for r, i in data["hidden"]) == sorted(
        (robot, g) for robot, goals in hidden.items() for g in goals
    )
    assert data["robots"][0]["metrics"]["eta_s"] == report["robots"][robots[0]]["eta_s"]
