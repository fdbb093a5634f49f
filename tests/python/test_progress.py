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
        done = sum(len(s["goals"]) for s in acts if s["t1"] <= t)
        left = sum(len(s["goals"]) for s in acts if s["t1"] > t)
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
