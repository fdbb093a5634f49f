"""actmap progress (issue 25): what a run has done by T and what remains, per robot.

Judged from the run's own files: the goal counts from schedule.json's actuate segments
(ended by T or not), the areas against report.json's ``area_m2`` (computed by the run from its
routes), the ETA against each robot's last segment."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from actmap import ReplanError, plan_scenario
from actmap.progress_report import progress_table, write_progress

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("progress") / "depot"
    assert plan_scenario(REPO / "data" / "scenarios" / "depot-fleet.yaml", out_dir=folder).valid
    return folder


@pytest.mark.parametrize("fraction", [0.0, 0.25, 0.5, 1.0, 1.5])
def test_progress_counts_the_schedule(run, fraction):
    schedule = json.loads((run / "schedule.json").read_text())
    report = json.loads((run / "report.json").read_text())
    t = fraction * schedule["makespan_s"]
    progress = write_progress(run, t)
    assert json.loads((run / "progress.json").read_text()) == progress
    assert progress["at_s"] == t
    for robot, segs in schedule["robots"].items():
        acts = [s for s in segs if s["kind"] == "actuate"]
        done = {g for s in acts if s["t1"] <= t for g in s["goals"]}
        left = {g for s in acts if s["t1"] > t for g in s["goals"]} - done
        done, left = len(done), len(left)
        entry = progress["robots"][robot]
        assert (entry["goals_done"], entry["goals_remaining"]) == (done, left)
        assert entry["eta_s"] == segs[-1]["t1"]
        assert entry["remaining_s"] == pytest.approx(max(0.0, segs[-1]["t1"] - t))
    total = progress["total"]
    area = total["area_done_m2"] + total["area_remaining_m2"]
    assert area == pytest.approx(report["area_m2"])
    if fraction == 0.0:
        assert total["goals_done"] == 0 and total["area_done_m2"] == 0
    if fraction >= 1.0:
        assert total["goals_remaining"] == 0
        assert all(r["state"] == "done" for r in progress["robots"].values())
    assert math.isclose(progress["eta_s"], max(0.0, schedule["makespan_s"] - t))
    table = progress_table(progress)
    assert all(robot in table for robot in schedule["robots"])


def test_progress_with_capabilities_counts_goals_once_and_units(tmp_path):
    # The depot-zones fleet with a mop that also doses UV: it serves a kitchen goal's two units
    # at one stop, which schedule.json lists as the goal twice.
    spec = (REPO / "data" / "scenarios" / "depot-zones.yaml").read_text()
    spec = spec.replace("capabilities: [mop]", "capabilities: [mop, uv]")
    spec = spec.replace("../", str(REPO / "data") + "/")
    (tmp_path / "s.yaml").write_text(spec)
    folder = tmp_path / "run"
    assert plan_scenario(tmp_path / "s.yaml", out_dir=folder).valid
    schedule = json.loads((folder / "schedule.json").read_text())
    plan = (folder / "plan.txt").read_text().splitlines()
    units = {r: [ln for ln in plan if ln.startswith(f"(actuate {r} ")] for r in schedule["robots"]}
    assert any(" cap-uv)" in ln for ln in units["mop"]), "the mop doses no goal: no case"
    t = 0.5 * schedule["makespan_s"]
    progress = write_progress(folder, t)
    for robot, segs in schedule["robots"].items():
        acts = [s for s in segs if s["kind"] == "actuate"]
        entry = progress["robots"][robot]
        assert entry["goals_done"] == len({g for s in acts if s["t1"] <= t for g in s["goals"]})
        served = sum(len(s["goals"]) for s in acts if s["t1"] <= t)
        assert entry["units_done"] == served
        assert entry["units_done"] + entry["units_remaining"] == len(units[robot])
    total = progress["total"]
    assert total["units_done"] == sum(r["units_done"] for r in progress["robots"].values())


@pytest.mark.parametrize("at", [-1.0, float("nan"), float("inf"), "noon"])
def test_a_bad_time_is_a_typed_error(run, at):
    with pytest.raises(ReplanError):
        write_progress(run, at)


def test_not_an_output_folder(tmp_path):
    with pytest.raises(ReplanError):
        write_progress(tmp_path, 0.0)


def test_the_folder_stays_an_actmap_output(run):
    """progress.json is recorded in the folder's marker: a later run may still replace it."""
    from actmap.output_dir import is_actmap_output

    write_progress(run, 1.0)
    assert is_actmap_output(run)
