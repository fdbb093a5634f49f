"""The files of a run stay byte-identical: problem.pddl and every agents/*.pddl of three
shipped scenarios hash to the SHA-256 recorded in tests/fixtures/outputs/pddl_sha256.json, and
the files written from the plans (plan.txt, parallel_plan.txt, routes/*.yaml, schedule.json,
map.png, geometry.npz; animation.gif on two) and report.json's plan-derived keys of five runs (three
scenarios, the makespan strategy, the centralized search) hash to those in
tests/fixtures/outputs/plan_sha256.json.

Each robot's search now runs on a copy of its task pruned to the cells that can matter to it
(``actmap.robot_plans.PRUNE_MARGIN``), while the files stay the robots' whole tasks: the bytes are
checked in the default run and with pruning turned off.

The PDDL fixture was recorded from the run's files before the text moved from Python strings
to the native writer, the plan fixture before plans stopped being text inside a run (issue 8:
they are now structured from the search to the file writers); ``python
tests/python/test_output_bytes.py --record`` writes both again from whatever the code now
writes: use it only when a change of the text is intended and said so.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FIXTURE = ROOT / "tests" / "fixtures" / "outputs" / "pddl_sha256.json"
PLAN_FIXTURE = ROOT / "tests" / "fixtures" / "outputs" / "plan_sha256.json"
SCENARIOS = ("corridor-high", "depot", "depot-los")
# Runs whose plan-derived outputs are pinned: name -> (scenario, plan_scenario keywords).
PLAN_RUNS = {
    "corridor-high": ("corridor-high", {"animate": True}),
    "depot": ("depot", {"animate": True}),
    "depot-los": ("depot-los", {}),
    "mutex-low-makespan": ("mutex-low", {"strategy": "makespan", "objective": "steps"}),
    "mutex-low-centralized": ("mutex-low", {"centralized": True}),
    "depot-bc": ("depot", {"strategy": "bc"}),
    "depot-los-bc": ("depot-los", {"strategy": "bc"}),
}
# report.json keys that depend on the plans (the rest are times, versions and the config).
REPORT_KEYS = (
    "valid",
    "reason",
    "plan_length",
    "makespan",
    "gap",
    "goals",
    "waypoints",
    "unfeasible_goals",
    "assignment",
    "failures",
    "routing",
    "robots",
    "line_of_sight",
    "schedule_ok",
    "schedule_reason",
    "makespan_s",
    "schedule_priority",
)
# Per-key values that are measurements, not results (times, memory).
UNSTABLE = {"seconds", "search_time", "grounding_time", "parse_time", "peak_memory_kb"}
# Top-level report.json values that are measurements or depend on the machine: the structure
# check keeps their keys (sorted: stages may be timed in another order) but not their values.
MEASURED = {"times", "versions"}
# Per-robot keys report.json gained after the recording (issue 20: finish_s, dwell_s, drive_s,
# clearance_min_m): left out here so that the hash keeps proving the earlier keys unchanged;
# tests/python/schedule_check.py checks their values against the schedule.
# territory_moves, split_pairs_before, split_pairs: the routing's territory pass (issue 23).
ADDED = {
    "finish_s",
    "dwell_s",
    "drive_s",
    "clearance_min_m",
    "territory_moves",
    "split_pairs_before",
    "split_pairs",
}
# Top-level keys added after the recording (issue 20: the map-frame waypoints, the area covered,
# the gap in seconds): left out of the structure check for the same reason.
# continues: a replan (issue 25); schedule_repairs: the schedule repair (issue 20); zones: issue 24.
# territories, interleave: issue 23.
ADDED_TOP = {
    "waypoints_xy",
    "area_m2",
    "gap_s",
    "schedule_repairs",
    "continues",
    "zones",
    "territories",
    "interleave",
}
ADDED_CONFIG = {"objective"}  # the routing's objective (issue 20), in report.json's config


def _hashes(folder: Path) -> dict[str, str]:
    files = [folder / "problem.pddl", *sorted((folder / "agents").glob("*.pddl"))]
    return {str(f.relative_to(folder)): hashlib.sha256(f.read_bytes()).hexdigest() for f in files}


def _run(name: str, out: Path) -> dict[str, str]:
    import actmap

    result = actmap.plan_scenario(ROOT / "data" / "scenarios" / f"{name}.yaml", out_dir=out)
    assert result.valid, result.report["reason"]
    return _hashes(out)


@pytest.fixture
def unpruned(monkeypatch: pytest.MonkeyPatch) -> None:
    import actmap.robot_plans

    monkeypatch.setattr(actmap.robot_plans, "PRUNE_MARGIN", None)


@pytest.mark.parametrize("name", SCENARIOS)
def test_pddl_files_are_byte_identical(name: str, tmp_path: Path, unpruned: None) -> None:
    expected = json.loads(FIXTURE.read_text())[name]
    got = _run(name, tmp_path / name)
    assert sorted(got) == sorted(expected)
    changed = [f for f in expected if got[f] != expected[f]]
    assert not changed, f"{name}: these files differ from the recorded bytes: {changed}"


@pytest.mark.parametrize("name", SCENARIOS)
def test_pddl_files_are_byte_identical_with_pruning(name: str, tmp_path: Path) -> None:
    import actmap.robot_plans

    assert actmap.robot_plans.PRUNE_MARGIN is not None
    assert _run(name, tmp_path / name) == json.loads(FIXTURE.read_text())[name]


def _stable(value: object) -> object:
    if isinstance(value, dict):
        return {k: _stable(v) for k, v in value.items() if k not in UNSTABLE | ADDED}
    if isinstance(value, list):
        return [_stable(v) for v in value]
    return value


def _plan_hashes(name: str, out: Path) -> dict[str, str]:
    """SHA-256 of every file written from the plans, and of report.json's plan-derived keys
    (canonical JSON, measurements left out)."""
    import actmap

    scenario, kwargs = PLAN_RUNS[name]
    result = actmap.plan_scenario(
        ROOT / "data" / "scenarios" / f"{scenario}.yaml", out_dir=out, **kwargs
    )
    assert result.valid, result.report["reason"]
    files = [
        out / "plan.txt",
        out / "parallel_plan.txt",
        out / "schedule.json",
        out / "map.png",
        out / "geometry.npz",  # the robots' masks for replan (actmap.geometry_cache)
        *sorted((out / "routes").glob("*.yaml")),
    ]
    if kwargs.get("animate"):
        files.append(out / "animation.gif")
    hashes = {str(f.relative_to(out)): hashlib.sha256(f.read_bytes()).hexdigest() for f in files}
    report = json.loads((out / "report.json").read_text())
    assert "line_of_sight" in report or name != "depot-los"
    keys = {k: _stable(report[k]) for k in REPORT_KEYS if k in report}
    hashes["report.json (plan-derived keys)"] = hashlib.sha256(
        json.dumps(keys, sort_keys=True).encode()
    ).hexdigest()
    hashes["report.json (every key in order, values but measurements)"] = hashlib.sha256(
        json.dumps(_structure(report)).encode()
    ).hexdigest()
    return hashes


def _structure(report: dict[str, object]) -> object:
    """The report with its keys in their written order and every value that is a result (the
    measured sections keep only their keys; paths of the run's files are made relative)."""
    out: dict[str, object] = {}
    for key, value in report.items():
        if key in ADDED_TOP:
            continue
        if key in MEASURED:
            out[key] = sorted(value) if isinstance(value, dict) else None
        elif key == "bounds":
            # The bound in seconds is computed by default now (the seconds objective).
            assert isinstance(value, dict)
            out[key] = {k: v for k, v in value.items() if k != "makespan_s"}
        elif key == "config":
            assert isinstance(value, dict)
            out[key] = {
                k: (Path(v).name if k in ("scenario", "map") else v)
                for k, v in value.items()
                if k not in ADDED_CONFIG
            }
        else:
            out[key] = _stable(value)
    return out


@pytest.mark.parametrize("name", sorted(PLAN_RUNS))
def test_plan_outputs_are_byte_identical(name: str, tmp_path: Path) -> None:
    expected = json.loads(PLAN_FIXTURE.read_text())[name]
    got = _plan_hashes(name, tmp_path / name)
    assert sorted(got) == sorted(expected)
    changed = [f for f in expected if got[f] != expected[f]]
    assert not changed, f"{name}: these outputs differ from the recorded bytes: {changed}"


if __name__ == "__main__" and sys.argv[1:] == ["--record"]:
    import tempfile

    import actmap.robot_plans

    default_margin = actmap.robot_plans.PRUNE_MARGIN
    actmap.robot_plans.PRUNE_MARGIN = None

    with tempfile.TemporaryDirectory() as tmp:
        record = {name: _run(name, Path(tmp) / name) for name in SCENARIOS}
        actmap.robot_plans.PRUNE_MARGIN = default_margin  # the plans of a default run
        plans = {name: _plan_hashes(name, Path(tmp) / f"plan-{name}") for name in PLAN_RUNS}
    FIXTURE.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    PLAN_FIXTURE.write_text(json.dumps(plans, indent=2, sort_keys=True) + "\n")
    print(f"wrote {FIXTURE} and {PLAN_FIXTURE}")
