"""The pinned verbs of issue 25 on the command line: ``actmap replan OUT_DIR --out NEW_DIR``
(--at, --done + --poses, --without, --add, --full) and ``actmap progress OUT_DIR --at T``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from actmap import plan_scenario
from actmap.cli import main

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("cli") / "corridor"
    assert plan_scenario(REPO / "data" / "scenarios" / "corridor-high.yaml", out_dir=folder).valid
    return folder


def test_replan_at_t_without_a_robot(run, tmp_path, capsys):
    t = 0.4 * json.loads((run / "schedule.json").read_text())["makespan_s"]
    new = tmp_path / "new"
    code = main(["replan", str(run), "--out", str(new), "--at", str(t), "--without", "robot2"])
    assert code == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["valid"] is True and summary["out"] == str(new)
    report = json.loads((new / "report.json").read_text())
    assert report["continues"]["at_s"] == t
    assert "robot2" not in json.loads((new / "schedule.json").read_text())["robots"]


def test_replan_repairs_by_default_and_full_plans_afresh(run, tmp_path, capsys):
    t = 0.4 * json.loads((run / "schedule.json").read_text())["makespan_s"]
    modes = {}
    for flag in ([], ["--full"]):
        new = tmp_path / ("full" if flag else "repair")
        args = ["replan", str(run), "--out", str(new), "--at", str(t), "--without", "robot2"]
        assert main([*args, *flag]) == 0
        summary = json.loads(capsys.readouterr().out)
        continues = json.loads((new / "report.json").read_text())["continues"]
        assert summary["mode"] == continues["mode"]
        modes[bool(flag)] = continues["mode"]
    assert modes == {False: "repair", True: "full"}


def test_replan_from_done_and_poses_files(run, tmp_path, capsys):
    schedule = json.loads((run / "schedule.json").read_text())
    stops = [s for s in schedule["robots"]["robot1"] if s["kind"] == "actuate"]
    done = tmp_path / "done.json"
    done.write_text(json.dumps({"robot1": 3}))
    poses = tmp_path / "poses.yaml"
    x, y = stops[2]["path"][0]
    poses.write_text(f"robot1: [{x}, {y}]\n")
    new = tmp_path / "new"
    code = main(["replan", str(run), "--out", str(new), "--done", str(done), "--poses", str(poses)])
    assert code == 0
    report = json.loads((new / "report.json").read_text())
    assert report["continues"]["done_goals"] == sorted(g for s in stops[:3] for g in s["goals"])


def test_bad_input_exits_2_and_writes_nothing(run, tmp_path, capsys):
    done = tmp_path / "done.json"
    done.write_text('["wp_0_0", "not-a-goal"]')
    new = tmp_path / "new"
    assert main(["replan", str(run), "--out", str(new), "--done", str(done)]) == 2
    assert main(["replan", str(run), "--out", str(new), "--at", "nan"]) == 2
    assert main(["progress", str(run), "--at", "-3"]) == 2
    assert not new.exists()
    assert "error" in capsys.readouterr().err


def test_progress_prints_and_writes(run, capsys):
    assert main(["progress", str(run), "--at", "10"]) == 0
    out = capsys.readouterr().out
    assert "robot1" in out and "team" in out
    assert json.loads((run / "progress.json").read_text())["at_s"] == 10.0
