"""replan --at T: the robots whose remaining routes the repair did not change keep their timed
paths of the run (actmap.replan_timelines, the schedule planner's fixed reservations), and only
the others are timed around them.

Judged from the files: the new folder by the independent schedule checker
(schedule_check.check_run: no overlap, speeds, stops, navigable paths), and each kept robot's
stops against the original schedule.json: the same goals at the same stands, at the run's times
less T (one delay for the whole path: the part of a stop under way at T that is made again, or
less than a step of a drive).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from actmap import load_scenario, plan_scenario, replan
from schedule_check import check_run

REPO = Path(__file__).resolve().parents[2]
CORRIDOR = REPO / "data" / "scenarios" / "corridor-low.yaml"


@pytest.fixture(scope="module")
def corridor(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("orig") / "corridor"
    assert plan_scenario(CORRIDOR, out_dir=folder).valid
    return folder


def _schedule(folder: Path) -> dict:
    return json.loads((folder / "schedule.json").read_text())


def _busiest(schedule: dict, t: float) -> str:
    ahead = {
        r: sum(len(s["goals"]) for s in segs if s["kind"] == "actuate" and s["t1"] > t)
        for r, segs in schedule["robots"].items()
    }
    return max(ahead, key=lambda r: (ahead[r], r))


def _check_kept(orig: dict, new: dict, robot: str, t: float) -> None:
    """The kept robot's stops are the run's after T, at the run's times less T plus one delay
    (0 <= delay <= the stop under way at T, or a diagonal step's time)."""
    before = [s for s in orig["robots"][robot] if s["kind"] == "actuate" and s["t1"] > t]
    after = [s for s in new["robots"][robot] if s["kind"] == "actuate"]
    assert [sorted(s["goals"]) for s in after] == [sorted(s["goals"]) for s in before]
    for a, b in zip(after, before):
        assert a["path"] == b["path"], f"{robot}: another stand"
    if not before:
        return
    delay = after[0]["t0"] - (before[0]["t0"] - t)
    robot_spec = next(r for r in load_scenario(CORRIDOR).robots if r.name == robot)
    step = math.sqrt(2) * load_scenario(CORRIDOR).load_map().resolution / robot_spec.speed
    under_way = before[0]["t1"] - before[0]["t0"] if before[0]["t0"] < t else 0.0
    assert -step - 1e-6 <= delay <= max(under_way, step) + 1e-6, (robot, delay)
    for a, b in zip(after, before):
        assert a["t0"] == pytest.approx(b["t0"] - t + delay, abs=1e-6)
        assert a["t1"] == pytest.approx(b["t1"] - t + delay, abs=1e-6)


def test_a_failure_keeps_the_unchanged_robots_timed_paths(corridor, tmp_path):
    orig = _schedule(corridor)
    t = 0.4 * orig["makespan_s"]
    failed = _busiest(orig, t)
    result = replan(corridor, tmp_path / "new", at=t, without=[failed])
    assert result.valid and result.report["schedule_ok"]
    assert result.report["continues"]["mode"] == "repair"
    kept = result.report["continues"]["kept_timed_paths"]
    assert kept, "no robot kept its timed path"
    assert failed not in kept
    check_run(tmp_path / "new", result.scenario, result.scenario.load_map())
    new = _schedule(tmp_path / "new")
    for robot in kept:
        _check_kept(orig, new, robot, t)
    # The makespan stays within the 1.1 x of timing every robot again.
    full = replan(corridor, tmp_path / "full", at=t, without=[failed], repair=False)
    assert result.report["makespan_s"] <= 1.1 * full.report["makespan_s"]


def test_a_pure_resume_keeps_every_timed_path(corridor, tmp_path):
    orig = _schedule(corridor)
    t = 0.4 * orig["makespan_s"]
    result = replan(corridor, tmp_path / "new", at=t)
    assert result.valid and result.report["schedule_ok"]
    kept = result.report["continues"]["kept_timed_paths"]
    assert kept, "no robot kept its timed path"
    check_run(tmp_path / "new", result.scenario, result.scenario.load_map())
    new = _schedule(tmp_path / "new")
    for robot in kept:
        _check_kept(orig, new, robot, t)


def test_without_a_schedule_time_nothing_is_kept(corridor, tmp_path):
    # --done/--poses say nothing of when: every robot is timed by the search.
    orig = _schedule(corridor)
    robot = next(iter(orig["robots"]))
    done = [g for s in orig["robots"][robot][:3] for g in s["goals"]]
    result = replan(corridor, tmp_path / "new", done=done)
    assert result.valid and result.report["schedule_ok"]
    assert result.report["continues"]["kept_timed_paths"] == []
    check_run(tmp_path / "new", result.scenario, result.scenario.load_map())
