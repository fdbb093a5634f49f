"""examples/nav2/follow_routes.py without ROS: what it releases when from a run's
schedule.json (each robot's next pose at its navigate segment's t0, the tool on and off
around each actuation, idle robots skipped), and its scheduler loop on a fake clock."""

from __future__ import annotations

import importlib.util
import json
import math

import actmap
import pytest
from conftest import REPO
from test_report_html import _pocket_scenario

EXAMPLE = REPO / "examples" / "nav2" / "follow_routes.py"


def _example():
    spec = importlib.util.spec_from_file_location("follow_routes", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def example():
    return _example()


def _yaw(pose) -> float:
    return 2 * math.atan2(pose[6], pose[3])


@pytest.fixture(scope="module")
def pocket(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("pocket")
    assert actmap.plan_scenario(_pocket_scenario(tmp), out_dir=tmp / "run").valid
    return tmp / "run"


def test_releases_follow_the_schedule(example, pocket) -> None:
    report = json.loads((pocket / "report.json").read_text())
    schedule = example.read_schedule(pocket)
    assert schedule == json.loads((pocket / "schedule.json").read_text())["robots"]
    plan = example.releases(schedule)
    assert list(plan) == ["worker"]  # "idle" has no segment: nothing is sent to it
    assert schedule["idle"] == []
    todo = plan["worker"]
    segments = schedule["worker"]
    navigate = [s for s in segments if s["kind"] == "navigate"]
    actuate = [s for s in segments if s["kind"] == "actuate"]
    gotos = [r for r in todo if r.kind == "goto"]
    assert [r.t for r in gotos] == [s["t0"] for s in navigate]
    for release, seg in zip(gotos, navigate):
        (xa, ya), (xb, yb) = seg["path"][-2], seg["path"][-1]
        assert release.pose[:3] == (xb, yb, 0.0)
        if (xa, ya) != (xb, yb):
            assert _yaw(release.pose) == pytest.approx(math.atan2(yb - ya, xb - xa))
    on = [r for r in todo if r.kind == "tool_on"]
    off = [r for r in todo if r.kind == "tool_off"]
    assert [(r.t, r.goals) for r in on] == [(s["t0"], tuple(s["goals"])) for s in actuate]
    assert [(r.t, r.goals) for r in off] == [(s["t1"], tuple(s["goals"])) for s in actuate]
    assert sorted(g for r in on for g in r.goals) == sorted(report["assignment"]["worker"])


def test_scheduler_loop_releases_on_time_and_holds_a_late_robot(example) -> None:
    R = example.Release
    plan = {
        "a": [R(0.0, "a", "goto", (1, 0, 0, 1, 0, 0, 0)), R(2.0, "a", "tool_on", goals=("g",))],
        "b": [
            R(1.0, "b", "goto", (2, 0, 0, 1, 0, 0, 0)),
            R(1.5, "b", "goto", (3, 0, 0, 1, 0, 0, 0)),
        ],
    }
    now = [0.0]
    arrive = {"a": 5.0, "b": 0.0}  # "a" reaches its first pose only at t = 5 s
    sent: list[tuple[float, str, str]] = []

    def act(release, t):
        sent.append((round(t, 1), release.robot, release.kind))

    def busy(robot):
        return any(r == robot and k == "goto" for _, r, k in sent) and now[0] < arrive[robot]

    def sleep(dt):
        now[0] += dt

    example.run(plan, act, busy, clock=lambda: now[0], sleep=sleep, tick=0.5)
    assert sent == [
        (0.0, "a", "goto"),
        (1.0, "b", "goto"),
        (1.5, "b", "goto"),
        (5.0, "a", "tool_on"),  # due at 2 s, held until "a" got there
    ]


def test_whole_routes_skip_idle_robots(example, pocket) -> None:
    """The whole-route mode reads routes/*.yaml (tests/python/test_routes.py checks the
    format) without waypoint0; the idle robot's route is its start alone: left out."""
    routes = example.read_routes(pocket)
    assert sorted(routes) == ["idle", "worker"] and len(routes["idle"]) == 1
    whole = example.whole_routes(pocket)
    assert list(whole) == ["worker"] and whole["worker"] == routes["worker"][1:]


def test_resume_from_drops_what_was_done_and_shifts_the_rest(example, pocket) -> None:
    plan = example.releases(example.read_schedule(pocket))
    for robot, todo in plan.items():
        at = todo[len(todo) // 2].t + 1e-3  # just after a release
        resumed = example.resume_from({robot: todo}, at)[robot]
        assert all(r.t >= 0 for r in resumed)
        # Everything due at or after `at` is still there, `at` earlier.
        later = [r for r in todo if r.t >= at]
        assert resumed[-len(later) :] == [r._replace(t=r.t - at) for r in later]
        # At most the release under way at `at` is kept from before (at time 0), never a tool_off.
        earlier = resumed[: len(resumed) - len(later)]
        assert len(earlier) <= 1 and all(r.t == 0 and r.kind != "tool_off" for r in earlier)
    assert example.resume_from(plan, 0.0) == plan
    assert example.resume_from(plan, 1e9) == {}


def test_a_replanned_folder_says_what_it_continues(example, pocket, tmp_path) -> None:
    assert example.continuation(pocket) is None
    t = json.loads((pocket / "schedule.json").read_text())["makespan_s"] / 2
    actmap.replan(pocket, tmp_path / "resumed", at=t)
    continues = example.continuation(tmp_path / "resumed")
    assert continues["at_s"] == t and continues["out"] == str(pocket.resolve())
    # The replanned schedule is followed as any run's is.
    assert example.releases(example.read_schedule(tmp_path / "resumed"))
